#include <gtest/gtest.h>

#include "vigil/geometry/pinhole_camera.h"

namespace vigil {
namespace {

PinholeCamera tilted() {
  return PinholeCamera::lookAt(Intrinsics::centred(1280, 960, 1000.0), {1.0, -3.0, 4.0},
                               {-0.5, 30.0, 1.0}, Eigen::Vector3d::UnitZ(), 3.0);
}

TEST(PinholeCamera, RaysProjectBackToTheirPixel) {
  const PinholeCamera cam = tilted();
  for (double x : {0.0, 639.5, 1279.0})
    for (double y : {0.0, 333.0, 959.0}) {
      const auto px = cam.project(cam.centre() + 7.5 * cam.rayDirection(x, y));
      ASSERT_TRUE(px);
      EXPECT_NEAR(px->x(), x, 1e-9);
      EXPECT_NEAR(px->y(), y, 1e-9);
    }
}

TEST(PinholeCamera, VanishingPointIsTheLimitOfFarPoints) {
  const PinholeCamera cam = tilted();
  const Eigen::Vector3d d = Eigen::Vector3d(0.1, 1.0, -0.05).normalized();
  const Eigen::Vector3d h = cam.vanishingPoint(d);
  const auto far = cam.project(cam.centre() + 1e9 * d);
  ASSERT_TRUE(far);
  EXPECT_NEAR(far->x(), h.x() / h.z(), 1e-4);
  EXPECT_NEAR(far->y(), h.y() / h.z(), 1e-4);
}

TEST(PinholeCamera, VigilFrameIsRightUpTowardsTheCamera) {
  const PinholeCamera cam = tilted();
  // The optical axis points away from the camera: -z in Vigil's frame.
  const Eigen::Vector3d forward = cam.rayDirection(cam.intrinsics().cx, cam.intrinsics().cy);
  EXPECT_NEAR(cam.toVigilDirection(forward).z(), -1.0, 1e-12);
  // Image up (smaller rows) is +y.
  const Eigen::Vector3d up = cam.rayDirection(639.5, 0.0) - forward;
  EXPECT_GT(cam.toVigilDirection(up).y(), 0.0);
  const Eigen::Vector3d p(2.0, 5.0, 1.0);
  EXPECT_NEAR((cam.fromVigilPoint(cam.toVigilPoint(p)) - p).norm(), 0.0, 1e-12);
  EXPECT_FALSE(cam.project(cam.centre() - 5.0 * forward).has_value()) << "behind the camera";
}

}  // namespace
}  // namespace vigil
