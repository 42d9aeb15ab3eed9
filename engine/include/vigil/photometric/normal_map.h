#pragma once
// The result of photometric stereo: per-pixel normals, albedo and a validity mask.

#include <opencv2/core.hpp>

namespace vigil {

struct NormalMap {
  // CV_32F, same size as the input. Unit normal (x right, y up, z towards the camera) where
  // mask is set, 0 elsewhere. With two lights the normal lies in the x–z plane: ny is empty
  // and (nx, nz) is unit. With three or more lights ny is set and (nx, ny, nz) is unit.
  cv::Mat nx, ny, nz;
  // CV_32F albedo (relative to the lights' intensities), 0 where invalid.
  cv::Mat albedo;
  // CV_8U: 255 valid, 0 invalid (shadow, saturation, dark, ill-conditioned, facing away).
  cv::Mat mask;
  // CV_8U, set when shadow completion is on (PhotometricOptions::completeShadows, two lights):
  // 255 where the pixel is not measured (mask 0) but lies in one light's attached shadow
  // while the other light reaches it: nx/nz hold the shadow's terminator normal (a bound,
  // exact at the shadow's edge) and albedo the matching value. Empty otherwise.
  cv::Mat completed;

  bool full3d() const { return !ny.empty(); }
  int width() const { return mask.cols; }
  int height() const { return mask.rows; }
  // Share of valid pixels in [0, 1] (0 for an empty map).
  double validFraction() const;
  // Share of valid pixels inside a region (clipped to the map).
  double validFraction(const cv::Rect& region) const;
  // Share of pixels completed in an attached shadow (0 when completion was off).
  double completedFraction() const;

  // An 8-bit BGR picture of the normals: R = (nx + 1)/2, G = (ny + 1)/2, B = (nz + 1)/2
  // (G = 128 for two lights), black where there is no normal (neither valid nor completed).
  cv::Mat toColour() const;
};

}  // namespace vigil
