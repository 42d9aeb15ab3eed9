#pragma once
// A Kinect-class structured-light depth camera for the simulated scenes: 640 × 480, depth z
// (along the optical axis) with noise σ(z) = sigmaAtOneMetre · z² (Khoshelham & Elberink
// 2012), disparity quantisation (steps growing as z²), no reading near depth edges (the
// projector's shadow), below the minimum range or beyond a range that ends between
// rangeStart and rangeEnd (drawn per pixel), and a fixed baseline from the colour camera.

#include <opencv2/core.hpp>
#include <Eigen/Core>
#include <cstdint>

#include "vigil/geometry/pinhole_camera.h"
#include "vigil/hw/sim/scene.h"
#include "vigil/hw/sim/sim_scene.h"

namespace vigil::sim {

struct KinectModel {
  int width = 640, height = 480;
  double focal = 525.0;            // px, at 640 wide
  double sigmaAtOneMetre = 0.0015; // m; σ(z) = this · z²
  double constantSigma = 0.0;      // m, added in quadrature (a bench's fixed noise)
  double disparityStep = 1.0 / 350.0;  // quantisation step of z at 1 m (m); 0 = none
  double minRange = 0.5;           // m
  double rangeStart = 3.5, rangeEnd = 4.0;  // m: readings fade out between these
  double edgeJump = 0.05;          // m (at 1 m, grows with z): neighbours differing more are edges
  // The depth camera's optical centre in the colour camera's Vigil frame (m), same
  // orientation: Kinect v1's IR camera sits 2.5 cm beside its colour camera.
  Eigen::Vector3d baseline{-0.025, 0.0, 0.0};
  // Throws InputError naming the bad value.
  void check() const;
  Intrinsics intrinsics() const;
};

// The depth camera of `colour` under the model: same orientation, centre moved by the baseline.
PinholeCamera depthCameraOf(const PinholeCamera& colour, const KinectModel& model);

// True z along the optical axis (m, 0 where no surface) of `scene` plus `dynamic` (may be
// empty) seen by `camera`: a primary ray per pixel, no lighting.
cv::Mat trueDepth(const Scene& scene, const Scene* dynamic, const PinholeCamera& camera);

// z along the optical axis from the renderer's distances along the rays (0 stays 0).
cv::Mat depthAlongAxis(const cv::Mat& rayDistance, const PinholeCamera& camera);

// The station as a depth-equipped camera sees it: a Kinect-class sensor reads to 4 m, and the
// station's track camera (3 m above the platform, looking 30 m down the track) has nothing
// that near. This camera hangs 2.5-2.9 m above the platform, 1.6-2.0 m from the back wall,
// pitched down about 38° onto the platform and the wall (seeded jitter). Moves the items and
// VPs with it; the light rig stays attached to the camera (its aim is not redone).
void mountForDepth(SimScene& station);

// The sensor's reading of a true depth map: CV_16UC1 millimetres, 0 = no reading.
// Deterministic in `seed`.
cv::Mat kinectReading(const cv::Mat& trueZ, const KinectModel& model, std::uint64_t seed);

}  // namespace vigil::sim
