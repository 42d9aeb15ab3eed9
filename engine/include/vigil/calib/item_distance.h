#pragma once
// How far away the item in an operator's rectangle is, from the commissioned calibration
// (issue 14): the person holding it stands on the floor, so the floor point under their feet
// gives the depth, and the item in their hand is at about that depth. The near-light model
// needs this distance for the light directions at the item.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace vigil {

struct FloorCamera {
  double focalPx = 0;
  double cx = 0, cy = 0;
  Eigen::Vector3d upCv = Eigen::Vector3d(0, -1, 0);  // the floor's normal, OpenCV camera frame
  double heightM = 0;                                 // the camera above the floor
};

// Depth (m, along the optical axis) of the floor point seen at pixel (x, y); empty when the
// pixel looks at or above the horizon or the camera has no height.
std::optional<double> floorDepth(const FloorCamera& camera, double x, double y);

// The foot point of the person holding the item in `region`: among the people seen (their
// boxes and foot points, image pixels), the one whose box holds the region's centre and whose
// foot lies below the region; with several, the one whose box overlaps the region most.
// Empty when nobody qualifies (a person standing still is part of the background).
std::optional<cv::Point2d> holderFoot(const std::vector<cv::Rect>& people, const std::vector<cv::Point2d>& feet,
                                      const cv::Rect& region);

}  // namespace vigil
