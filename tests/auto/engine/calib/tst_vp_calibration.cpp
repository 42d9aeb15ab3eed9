// Calibration from VPs against cameras with known intrinsics and pose: the simulated
// station's ground truth, synthetic cameras, and the degenerate cases.
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <Eigen/Geometry>

#include "vigil/calib/vp_calibration.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/vp/vp_detector.h"

namespace vigil {
namespace {

VanishingPoint vpOf(const PinholeCamera& cam, const Eigen::Vector3d& d) {
  return VanishingPoint::fromHomogeneous(cam.vanishingPoint(d), VpLabel::Other);
}

TEST(VpCalibration, FocalFromTwoVpsOfAStationRender) {
  for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
    sim::SceneOptions o;
    o.seed = seed;
    const sim::SimScene s = sim::buildScene(o);
    // Tracks and vertical VPs are finite in every station render.
    const VpCalibration k = calibrateFromVps({s.vps[0], s.vps[2]}, o.width, o.height);
    EXPECT_NEAR(k.focal, s.camera.intrinsics().fx, 1e-6 * k.focal) << "seed " << seed;
    // Column 0 is the track direction in the camera frame.
    const Eigen::Vector3d track = s.camera.cvFromWorld() * Eigen::Vector3d::UnitY();
    EXPECT_NEAR(std::abs(k.rotation.col(0).dot(track)), 1.0, 1e-9);
  }
}

TEST(VpCalibration, PrincipalPointIsTheOrthocentreOfThreeVps) {
  Intrinsics in = Intrinsics::centred(1280, 960, 900.0);
  in.cx = 610.0, in.cy = 500.0;
  const PinholeCamera cam = PinholeCamera::lookAt(in, {0, 0, 0}, {3.0, 10.0, -2.5},
                                                  Eigen::Vector3d::UnitZ(), 4.0);
  const VpCalibration k = calibrateFromVps(
      {vpOf(cam, Eigen::Vector3d::UnitX()), vpOf(cam, Eigen::Vector3d::UnitY()),
       vpOf(cam, Eigen::Vector3d::UnitZ())},
      1280, 960);
  EXPECT_NEAR(k.cx, 610.0, 1e-6);
  EXPECT_NEAR(k.cy, 500.0, 1e-6);
  EXPECT_NEAR(k.focal, 900.0, 1e-6);
  EXPECT_LT(k.focalSpread, 1e-6);
  EXPECT_NEAR((k.rotation - cam.cvFromWorld()).cwiseAbs().maxCoeff(), 0.0, 1e-9);
}

TEST(VpCalibration, ContractExample) {
  const VpCalibration k = calibrateFromVps(
      {VanishingPoint{1640, 480, 1, VpLabel::Horizontal, 0}, VanishingPoint{-360, 480, 1, VpLabel::Horizontal, 0}},
      1280, 960);
  EXPECT_NEAR(k.focal, 1000.0, 1.0);
}

TEST(VpCalibration, DegenerateInputsAreRejectedWithAReason) {
  auto vp = [](double x, double y, double w = 1) { return VanishingPoint{x, y, w, VpLabel::Other, 0}; };
  EXPECT_THROW(calibrateFromVps({vp(100, 100)}, 1280, 960), InputError);
  EXPECT_THROW(calibrateFromVps({vp(1, 0, 0), vp(100, 500)}, 1280, 960), InputError);  // infinity
  EXPECT_THROW(calibrateFromVps({vp(2000, 480), vp(2100, 490)}, 1280, 960), InputError);  // same side
  EXPECT_THROW(calibrateFromVps({vp(2000, 480), vp(-300, 480)}, 0, 960), InputError);
  EXPECT_THROW(calibrateFromVps({vp(0, 0), vp(100, 100), vp(200, 200)}, 1280, 960), InputError);  // colinear
  try {
    calibrateFromVps({vp(1, 0, 0), vp(100, 500)}, 1280, 960);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("infinity"), std::string::npos);
  }
}

// The whole chain on pixels: VPs detected (focal unknown) on station renders lit and dark,
// noise 1-4, people walking (the scenes of vp-eval --station), then calibrated. The test
// prints the errors; the bounds are the 2 % per scene and 1.5 % for the median.
TEST(VpCalibration, FocalFromDetectedVpsOfStationRendersWithinTwoPercent) {
  std::vector<double> errors;
  for (int seed = 1; seed <= 8; ++seed) {
    sim::SceneOptions o;
    o.seed = std::uint32_t(seed);
    o.timeSeconds = 2.5 * seed;
    o.noiseSigma = 1.0 + (seed % 4);
    o.ambient = (seed % 3 == 0) ? 0.08 : 0.2;
    const sim::RenderedSet set = sim::renderSet(o);
    const cv::Mat& frame = seed % 2 == 0 ? set.ambient : set.lit.front();
    const VpResult r = detectVanishingPoints(frame);
    std::vector<VanishingPoint> used;
    const VpCalibration k = calibrateFromDetectedVps(r.vps, frame.cols, frame.rows, &used);
    ASSERT_EQ(used.size(), 2u);
    const double truth = set.sim.camera.intrinsics().fx;
    errors.push_back(std::abs(k.focal - truth) / truth);
    EXPECT_LT(errors.back(), 0.02) << "seed " << seed << ": focal " << k.focal << " px, truth " << truth;
  }
  std::sort(errors.begin(), errors.end());
  std::printf("focal error from detected VPs, sorted (%%):");
  for (double e : errors) std::printf(" %.2f", 100 * e);
  std::printf("\n");
  EXPECT_LT(errors[errors.size() / 2], 0.015);
}

TEST(VpCalibration, DetectedVpsWithoutAnOrthogonalPairAreRejected) {
  auto vp = [](double x, double y, VpLabel l, double w = 1) { return VanishingPoint{x, y, w, l, 0}; };
  EXPECT_THROW(calibrateFromDetectedVps({}, 1280, 960), InputError);
  // Only `other` VPs, or the tracks VP alone, or a vertical VP at infinity: no pair.
  EXPECT_THROW(calibrateFromDetectedVps({vp(1640, 480, VpLabel::Other), vp(-360, 480, VpLabel::Other)}, 1280, 960),
               InputError);
  EXPECT_THROW(calibrateFromDetectedVps({vp(700, 400, VpLabel::Tracks), vp(0, 1, VpLabel::Vertical, 0)}, 1280, 960),
               InputError);
  std::vector<VanishingPoint> used;
  const VpCalibration k = calibrateFromDetectedVps(
      {vp(5, 5, VpLabel::Other), vp(1640, 480, VpLabel::Tracks), vp(-360, 480, VpLabel::Horizontal)}, 1280, 960, &used);
  EXPECT_NEAR(k.focal, 1000.0, 1.0);
  ASSERT_EQ(used.size(), 2u);
  EXPECT_EQ(used[0].label, VpLabel::Tracks);
}

TEST(VpCalibration, FloorDistanceFromCameraHeight) {
  sim::SceneOptions o;
  const sim::SimScene s = sim::buildScene(o);
  const VpCalibration k = calibrateFromVps({s.vps[0], s.vps[2]}, o.width, o.height);
  // World up in the camera frame, from the vertical VP's direction (sign: z up).
  const Eigen::Vector3d up = s.camera.cvFromWorld() * Eigen::Vector3d::UnitZ();
  const double platform = 1.1, height = s.camera.centre().z() - platform;
  const Eigen::Vector3d floorPoint(2.5, 12.0, platform);
  const auto px = s.camera.project(floorPoint);
  ASSERT_TRUE(px);
  EXPECT_NEAR(floorDistance(k, up, height, px->x(), px->y()),
              (floorPoint - s.camera.centre()).norm(), 1e-6);
  EXPECT_THROW(floorDistance(k, up, height, px->x(), -5000.0), InputError);
}

}  // namespace
}  // namespace vigil
