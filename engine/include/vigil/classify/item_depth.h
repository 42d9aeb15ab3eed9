#pragma once
// The item's distance from a depth camera registered to the colour camera (issue 16, depth
// for the operator): the depth camera's readings are carried into the colour camera (its
// intrinsics and its pose relative to the colour camera), and the median of the readings
// that land on the operator's region, or on the item found in it, is the distance the near
// lights' directions and the item's metric size are computed at. Every way this can fail
// has a code, so that the analysis can go on without depth and say why.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace vigil {

// One depth camera frame as the analysis takes it (hw::DepthFrame without the device).
struct DepthImage {
  cv::Mat depthMm;                     // CV_16UC1 millimetres, 0 = no reading; empty for a cloud
  std::vector<Eigen::Vector3f> cloud;  // or points (m) in the depth camera's Vigil frame
  double fx = 0, fy = 0, cx = 0, cy = 0;  // depthMm's intrinsics (pixels)
  // Vigil frames (x right, y up, z towards the viewer): p_colour = colourFromDepth · p_depth.
  Eigen::Isometry3d colourFromDepth = Eigen::Isometry3d::Identity();
};

// Why the analysis did not take the item's distance from depth.
enum class DepthFallback {
  None,           // depth was used, or the camera has no depth sensor
  NoFrame,        // the sensor gave no frame (unplugged, stopped, timed out)
  BadFrame,       // not a 16-bit single-channel depth image (or a cloud with no valid point)
  BadIntrinsics,  // the depth camera's intrinsics are missing or absurd, or the pose is not finite
  NoValidDepth,   // no (or too few) valid readings land on the region
  NotCalibrated,  // the colour camera has no calibrated focal length to register depth with
};
// "none", "no-frame", "bad-frame", "bad-intrinsics", "no-valid-depth", "not-calibrated".
const char* toString(DepthFallback fallback);
// Throws InputError for an unknown name.
DepthFallback depthFallbackFromString(const std::string& name);

// A refusal of depth with its code (thrown by the functions below; analyseRegion catches it
// and goes on without depth).
class DepthRefused : public std::runtime_error {
 public:
  DepthRefused(DepthFallback code, const std::string& message) : std::runtime_error(message), code_(code) {}
  DepthFallback code() const { return code_; }

 private:
  DepthFallback code_;
};

// Throws DepthRefused (BadFrame, BadIntrinsics) unless the frame is usable: a CV_16UC1 image
// at least 16 × 16 with focal lengths in [0.2, 20] × its width and the principal point inside
// it, or a non-empty cloud; a finite pose.
void checkDepthImage(const DepthImage& depth);

// The colour camera the depth is registered to: its calibrated focal length and principal
// point (pixels of the analysed frames).
struct ColourPinhole {
  double focalPx = 0;
  cv::Point2d principal;
};

// The depth readings carried into the colour camera over `area` (colour pixels): CV_32F,
// area-sized, the distance along the colour camera's axis in metres, 0 where no reading
// lands; the nearest reading wins where several land on one pixel. A depth camera coarser
// than the colour frames leaves gaps between its readings (they stay 0). Throws DepthRefused
// as checkDepthImage does, and InputError for a focal length <= 0.
cv::Mat registerDepth(const DepthImage& depth, const ColourPinhole& colour, const cv::Rect& area);

// The median distance (m) of the registered readings (> 0) where `mask` is set (mask: CV_8U
// of registered's size; empty = everywhere), with *count the readings used. Throws
// DepthRefused(NoValidDepth) with fewer than `minReadings`.
double medianDepth(const cv::Mat& registered, const cv::Mat& mask, int minReadings, int* count = nullptr);

}  // namespace vigil
