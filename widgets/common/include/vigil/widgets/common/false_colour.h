#pragma once
// False colour for showing float maps (normals, albedo): a display concern only. Values
// are mapped linearly from [low, high] onto a colour scale; pixels outside the mask are
// drawn in kInvalidColour.

#include <opencv2/core.hpp>

#include <QColor>
#include <QImage>

namespace vigil::widgets {

enum class ColourScale {
  Diverging,   // blue – white – red (signed quantities such as N_x)
  Sequential,  // dark blue – green – yellow, viridis-like (N_z, 0 … 1)
  Grey,        // black – white (albedo)
};

inline const QColor kInvalidColour(0x30, 0x30, 0x34);

// The colour at t in [0, 1] (clamped).
QColor scaleColour(ColourScale scale, double t);

// `values`: CV_32F; `mask`: CV_8U of the same size (non-zero = valid) or empty (all valid).
// Returns an RGB32 image of the same size (null for empty or wrongly typed input).
QImage falseColour(const cv::Mat& values, const cv::Mat& mask, ColourScale scale, double low,
                   double high);

// A horizontal legend bar `width` × `height` going from low to high.
QImage legendBar(ColourScale scale, int width, int height);

}  // namespace vigil::widgets
