#pragma once
// The DiLiGenT photometric-stereo benchmark (Shi et al., CVPR 2016) as cropped 8-bit copies:
// images/NNN.png, filenames.txt, light_directions.txt, light_intensities.txt, mask.png,
// normals_gt_16bit.png (RGB = (n + 1)/2 · 65535). Used to measure Vigil on real photographs.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vigil/photometric/photometric_stereo.h"

namespace vigil {

struct DiligentObject {
  std::string name;
  std::string folder;
  std::vector<std::string> imageFiles;       // absolute or folder-relative paths, per light
  std::vector<Eigen::Vector3d> directions;   // unit, surface to light, Vigil frame
  std::vector<Eigen::Vector3d> intensities;  // (r, g, b) per light
  cv::Mat mask;                              // CV_8U, 255 on the object
  cv::Mat normals;                           // CV_32FC3 (x, y, z) ground truth
};

// True when folder holds one DiLiGenT object (light_directions.txt is there).
bool isDiligentObject(const std::string& folder);

// Loads the light tables, mask and ground truth (not the images). Throws InputError naming
// the file on anything missing or malformed.
DiligentObject loadDiligentObject(const std::string& folder);

struct PsEvaluation {
  std::string name;
  std::vector<int> lights;       // 1-based light numbers used
  bool full3d = false;           // false: two lights, errors in the x–z plane
  // Over the mask pixels with a normal (measured, or completed in an attached shadow when
  // options.completeShadows): the pixels where a plain solve gives one.
  double meanErrorDeg = 0.0;
  double medianErrorDeg = 0.0;
  // Over every mask pixel, with the guess "facing the camera" (0, 0, 1) where there is no
  // normal (dark under every light, saturated): the strictest figure.
  double meanErrorMaskDeg = 0.0;
  double meanErrorMeasuredDeg = 0.0;  // over mask pixels with a measured (valid) normal only
  double validFraction = 0.0;    // share of mask pixels with a measured normal
  double coveredFraction = 0.0;  // share with a measured or completed normal
  int maskPixels = 0;
  double ms = 0.0;               // the solve alone
};

// Runs photometric stereo on the chosen lights (1-based) of one object: each image's channels
// divided by its light's intensity, grey luminance, the engine's solver with `options`, and
// the mean angular error against the ground truth over the mask (two lights: between the
// normalised (n_x, n_z) and the normalised x–z projection of the truth). Throws InputError on
// a light number out of range or an unreadable image.
PsEvaluation evaluateDiligent(const DiligentObject& object, const std::vector<int>& lights,
                              const PhotometricOptions& options);

// Angle in degrees between the estimate and the truth at every pixel of `mask`, CV_32F, -1
// elsewhere. Pixels the estimate does not cover (mask 0 and not completed) are compared with
// the guess (0, 0, 1) when `uncoveredAsFrontal`, else left at -1. Two-light maps are compared
// in the x–z plane (both projections normalised).
cv::Mat angularErrorDeg(const NormalMap& estimate, const cv::Mat& truthXyz, const cv::Mat& mask,
                        bool uncoveredAsFrontal = false);

}  // namespace vigil
