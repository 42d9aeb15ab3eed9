#pragma once
// cv::Mat → QImage for display. Runs in the capture worker, so the GUI thread only paints.

#include <opencv2/core/mat.hpp>

#include <QImage>

namespace vigil::widgets {

// A deep copy of `image` as a QImage that owns its pixels (the Mat may be released or
// reused afterwards).
//  - CV_8UC3 (BGR, the project's colour frames) → QImage::Format_RGB32, same pixel values;
//  - CV_8UC4 (BGRA) → QImage::Format_ARGB32;
//  - CV_8UC1 (grey) → QImage::Format_Grayscale8.
// Any row stride is accepted (a Mat that is a region of a larger one included).
// @return a null QImage when `image` is empty.
// @throws vigil::InputError naming the type for any other depth or channel count.
QImage toQImage(const cv::Mat& image);

}  // namespace vigil::widgets
