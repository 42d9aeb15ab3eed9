#pragma once
// Depth frames with their true planes, for measuring the plane extraction and the VP check
// (`vigil-cli depth-eval`):
//  - station: the simulated station seen by a depth-equipped camera (mountForDepth), the
//    Kinect-class model (σ ∝ z², quantised, holes, 2.5 cm baseline), people walking; true
//    planes: the platform and the back wall; the colour camera's K, its VPs, its height;
//  - corner: a room corner (two walls, a floor) with a box standing near it, turned, 5 mm
//    noise and no quantisation; true planes: floor, both walls, the box's top and sides.
// Seeds 1..N are the tuning half, 1001..1000+N the held-out half.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vigil/core/vanishing_point.h"
#include "vigil/geometry/pinhole_camera.h"
#include "vigil/planes/plane_extraction.h"

namespace vigil::sim {

struct TruePlane {
  std::string name;
  Eigen::Vector3d normal;  // depth camera's Vigil frame, unit, towards the camera
  double d = 0;            // normal · p + d = 0
};

struct DepthCase {
  std::string scene;  // "station" or "corner"
  std::uint32_t seed = 0;
  cv::Mat depthMm;    // CV_16UC1
  Intrinsics depthIntrinsics;
  std::vector<TruePlane> planes;
  Intrinsics colourIntrinsics;
  std::vector<VanishingPoint> vps;               // of the colour camera (exact)
  Eigen::Isometry3d colourFromDepth = Eigen::Isometry3d::Identity();
  double colourCameraHeight = 0;                 // above the floor, m
};

// Throws InputError for an unknown scene.
DepthCase makeDepthCase(const std::string& scene, std::uint32_t seed);

// Back-projected valid readings (depth camera's Vigil frame).
std::vector<Eigen::Vector3f> depthCasePoints(const DepthCase& c);

struct PlaneMatch {
  int truth = -1;        // index into DepthCase::planes, -1 unmatched (spurious)
  double angleDeg = 0;   // between normals
  double offsetM = 0;    // |d − d_true| with the normals aligned
};

// Each found plane against the nearest true plane (within 10° and 0.15 m).
std::vector<PlaneMatch> matchPlanes(const DepthCase& c, const std::vector<planes::Plane>& found);

}  // namespace vigil::sim
