// The floor from a calibration (the commissioning ruler): cameras with a known pose give
// floor distances, heights and the camera height from a known length back from their own
// projections; VPs that cannot be orthogonal for a plausible lens are refused with reasons.
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "vigil/calib/floor_model.h"
#include "vigil/core/error.h"
#include "vigil/geometry/pinhole_camera.h"
#include "vigil/hw/sim/sim_scene.h"

namespace vigil {
namespace {

VanishingPoint vpOf(const PinholeCamera& cam, const Eigen::Vector3d& d, VpLabel label) {
  return VanishingPoint::fromHomogeneous(cam.vanishingPoint(d), label);
}

struct Rig {
  PinholeCamera camera;
  AcceptedCalibration calibration;
  FloorModel floor() const {
    const VpCalibration& k = calibration.calibration;
    return FloorModel(k.focal, k.cx, k.cy, calibration.pose.cvFromWorld, camera.centre().z());
  }
  Eigen::Vector2d pixel(const Eigen::Vector3d& world) const { return *camera.project(world); }
};

// A camera `height` m above the floor z = 0, looking down the platform (y) and a little
// across, calibrated from its own tracks and vertical VPs.
Rig station(double height, double focal, double yawDeg) {
  Rig r;
  const double yaw = yawDeg * M_PI / 180.0;
  r.camera = PinholeCamera::lookAt(Intrinsics::centred(1280, 960, focal), {0.4, -1.0, height},
                                   {0.4 + 12 * std::sin(yaw), -1.0 + 12 * std::cos(yaw), 0.0},
                                   Eigen::Vector3d::UnitZ());
  r.calibration = calibrateAcceptedVps({vpOf(r.camera, Eigen::Vector3d::UnitY(), VpLabel::Tracks),
                                        vpOf(r.camera, Eigen::Vector3d::UnitZ(), VpLabel::Vertical)},
                                       1280, 960);
  return r;
}

TEST(FloorModel, FloorDistancesAndHeightsOfKnownPoints) {
  for (const auto& [height, focal, yaw] : {std::tuple{3.2, 800.0, 10.0}, {2.6, 1100.0, -25.0}, {4.5, 650.0, 0.0}}) {
    const Rig r = station(height, focal, yaw);
    EXPECT_NEAR(r.calibration.calibration.focal, focal, 1e-6 * focal);
    const FloorModel floor = r.floor();
    // 1 m along, 2.5 m across, diagonal: the distance does not depend on the world frame.
    const Eigen::Vector3d a(1.0, 8.0, 0.0);
    for (const Eigen::Vector3d& step : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(2.5, 0, 0), Eigen::Vector3d(-1, 1.5, 0)})
      EXPECT_NEAR(floor.floorDistance(r.pixel(a), r.pixel(a + step)), step.norm(), 1e-6) << "height " << height;
    // A person 1.8 m tall at a: foot and head.
    const FloorModel::Height h = floor.heightAbove(r.pixel(a), r.pixel(a + Eigen::Vector3d(0, 0, 1.8)));
    EXPECT_NEAR(h.metres, 1.8, 1e-6);
    EXPECT_NEAR(h.foot.z(), 0.0, 1e-9);
    // A head clicked 4 px beside the vertical: still its height, the top put back on it.
    const Eigen::Vector2d off = r.pixel(a + Eigen::Vector3d(0, 0, 1.8)) + Eigen::Vector2d(4, 0);
    const FloorModel::Height h2 = floor.heightAbove(r.pixel(a), off);
    EXPECT_NEAR(h2.metres, 1.8, 0.02 * 1.8);
    EXPECT_LT((h2.topPixel - r.pixel(a + Eigen::Vector3d(0, 0, h2.metres))).norm(), 1e-6);
    // The known length gives the height back.
    EXPECT_NEAR(heightFromFloorLength(r.calibration.calibration.focal, r.calibration.calibration.cx,
                                      r.calibration.calibration.cy, r.calibration.pose.cvFromWorld, r.pixel(a),
                                      r.pixel(a + Eigen::Vector3d(2, 0, 0)), 2.0),
                height, 1e-6);
  }
}

TEST(FloorModel, ProjectIsTheInverseOfFloorPoint) {
  const FloorModel floor = station(3.0, 900.0, 15.0).floor();
  const Eigen::Vector3d p = floor.floorPoint(700, 800);
  const Eigen::Vector2d back = *floor.project(p);
  EXPECT_NEAR(back.x(), 700, 1e-6);
  EXPECT_NEAR(back.y(), 800, 1e-6);
  EXPECT_FALSE(floor.project(Eigen::Vector3d(0, -50, 3.0)).has_value());  // behind the camera
}

TEST(FloorModel, HorizonRunsThroughTheVanishingPointsOfFloorDirections) {
  // Rolled by 6°, so the horizon is not a row.
  const PinholeCamera cam = PinholeCamera::lookAt(Intrinsics::centred(1280, 960, 700), {0, 0, 3}, {2, 6, 1.2},
                                                  Eigen::Vector3d::UnitZ(), 6.0);
  const auto seg = horizonInImage(700, 639.5, 479.5, cam.cvFromWorld().col(2), 1280, 960);
  ASSERT_TRUE(seg.has_value());
  const Eigen::Vector3d line = Eigen::Vector3d(seg->first.x(), seg->first.y(), 1)
                                   .cross(Eigen::Vector3d(seg->second.x(), seg->second.y(), 1))
                                   .normalized();
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, 1, 0), Eigen::Vector3d(1, 1, 0)}) {
    const Eigen::Vector3d v = cam.vanishingPoint(d);
    EXPECT_NEAR(line.dot(v / v.z()) / line.head<2>().norm(), 0.0, 1e-6);
  }
  const CameraAngles angles = cameraAngles(cam.cvFromWorld());
  EXPECT_NEAR(std::abs(angles.rollDeg), 6.0, 1e-6);
  EXPECT_NEAR(angles.tiltDownDeg, std::atan2(3.0 - 1.2, std::hypot(2.0, 6.0)) * 180 / M_PI, 1e-6);
  // A camera looking straight down sees no horizon.
  EXPECT_FALSE(horizonInImage(700, 639.5, 479.5, Eigen::Vector3d(0, 0, -1), 1280, 960).has_value());
}

TEST(FloorModel, SimulatedStationFromItsTrueVps) {
  for (std::uint32_t seed : {1u, 2u, 3u, 4u, 5u}) {
    sim::SceneOptions o;
    o.seed = seed;
    const sim::SimScene s = sim::buildScene(o);
    std::vector<VanishingPoint> used;
    for (const VanishingPoint& v : s.vps)
      if (!v.atInfinity() && (v.label == VpLabel::Tracks || v.label == VpLabel::Vertical)) used.push_back(v);
    ASSERT_EQ(used.size(), 2u) << "seed " << seed;
    const AcceptedCalibration k = calibrateAcceptedVps(used, o.width, o.height);
    EXPECT_NEAR(k.calibration.focal, s.camera.intrinsics().fx, 1e-6 * k.calibration.focal);
    const FloorModel floor(k.calibration.focal, k.calibration.cx, k.calibration.cy, k.pose.cvFromWorld,
                           s.camera.centre().z());
    const Eigen::Vector3d a = s.camera.centre() + Eigen::Vector3d(0, 0, -s.camera.centre().z()) +
                              6.0 * (s.camera.cvFromWorld().transpose() * Eigen::Vector3d::UnitZ())
                                        .cwiseProduct(Eigen::Vector3d(1, 1, 0))
                                        .normalized();
    const Eigen::Vector3d b = a + Eigen::Vector3d(0.6, 0.8, 0);
    EXPECT_NEAR(floor.floorDistance(*s.camera.project(a), *s.camera.project(b)), 1.0, 1e-6) << "seed " << seed;
  }
}

TEST(FloorModel, VpsThatCannotBeOrthogonalAreRefusedWithTheReason) {
  // Both on the same side of the centre: no focal length at all.
  try {
    calibrateAcceptedVps({{900, 100, 1, VpLabel::Tracks}, {1100, 200, 1, VpLabel::Vertical}}, 1280, 960);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not of orthogonal directions"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("miss a right angle by"), std::string::npos) << e.what();
  }
  // Orthogonal only for a 4 px lens (a 178° view): no plausible lens.
  EXPECT_THROW(calibrateAcceptedVps({{643.5, 479.5, 1, VpLabel::Tracks}, {639.5, 483.5, 1, VpLabel::Vertical}}, 1280, 960),
               InputError);
  // Three VPs: one moved far off its direction.
  const PinholeCamera cam = PinholeCamera::lookAt(Intrinsics::centred(1280, 960, 900), {0, 0, 3}, {3, 10, -2.5},
                                                  Eigen::Vector3d::UnitZ());
  std::vector<VanishingPoint> three = {vpOf(cam, Eigen::Vector3d::UnitX(), VpLabel::Horizontal),
                                       vpOf(cam, Eigen::Vector3d::UnitY(), VpLabel::Tracks),
                                       vpOf(cam, Eigen::Vector3d::UnitZ(), VpLabel::Vertical)};
  EXPECT_NO_THROW(calibrateAcceptedVps(three, 1280, 960));
  three[2] = vpOf(cam, Eigen::Vector3d(0.25, 0, 1).normalized(), VpLabel::Vertical);
  EXPECT_THROW(calibrateAcceptedVps(three, 1280, 960), InputError);
  // One VP, or one at infinity.
  EXPECT_THROW(calibrateAcceptedVps({three[0]}, 1280, 960), InputError);
  EXPECT_THROW(calibrateAcceptedVps({three[0], {1, 0, 0, VpLabel::Vertical}}, 1280, 960), InputError);
}

TEST(FloorModel, BadInputIsRefused) {
  const FloorModel floor = station(3.0, 900.0, 0.0).floor();
  EXPECT_THROW(floor.floorPoint(640, 0), InputError);  // above the horizon
  EXPECT_THROW(floor.floorPoint(std::nan(""), 500), InputError);
  EXPECT_THROW(FloorModel(900, 640, 480, Eigen::Matrix3d::Identity(), 0.0), InputError);
  EXPECT_THROW(FloorModel(-1, 640, 480, Eigen::Matrix3d::Identity(), 3.0), InputError);
  EXPECT_THROW(FloorModel(900, 640, 480, 2 * Eigen::Matrix3d::Identity(), 3.0), InputError);
  const Eigen::Vector2d p(640, 800);
  EXPECT_THROW(heightFromFloorLength(900, 639.5, 479.5, station(3.0, 900, 0).calibration.pose.cvFromWorld, p, p, 1.0),
               InputError);
  EXPECT_THROW(heightFromFloorLength(900, 639.5, 479.5, station(3.0, 900, 0).calibration.pose.cvFromWorld, p,
                                     Eigen::Vector2d(700, 800), -1.0),
               InputError);
  // A "top" below the foot.
  EXPECT_THROW(floor.heightAbove({640, 700}, {640, 900}), InputError);
}

}  // namespace
}  // namespace vigil
