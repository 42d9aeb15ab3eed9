#include "vigil/geometry/pinhole_camera.h"

#include <Eigen/Geometry>
#include <cmath>

#include "vigil/core/error.h"

namespace vigil {

bool plausibleDepthFocal(double fx, double fy, int width) {
  const double w = width;
  return std::isfinite(fx) && std::isfinite(fy) && fx >= 0.2 * w && fx <= 20.0 * w && fy >= 0.2 * w &&
         fy <= 20.0 * w;
}

bool principalPointInside(double cx, double cy, int width, int height) {
  return std::isfinite(cx) && std::isfinite(cy) && cx >= 0 && cx <= width - 1 && cy >= 0 && cy <= height - 1;
}
namespace {
// cv -> vigil: flip y and z.
const Eigen::Matrix3d kVigilFromCv = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
}  // namespace

Eigen::Matrix3d Intrinsics::K() const {
  Eigen::Matrix3d k;
  k << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return k;
}

Intrinsics Intrinsics::centred(int width, int height, double focal) {
  checkInput(width > 0 && height > 0, "image size must be positive, got " +
                                          sizeToString(width, height));
  checkInput(focal > 0.0 && std::isfinite(focal), "focal length must be positive");
  Intrinsics in;
  in.width = width;
  in.height = height;
  in.fx = in.fy = focal;
  in.cx = (width - 1) / 2.0;
  in.cy = (height - 1) / 2.0;
  return in;
}

PinholeCamera::PinholeCamera(const Intrinsics& intrinsics, const Eigen::Matrix3d& cvFromWorld,
                             const Eigen::Vector3d& centre)
    : intrinsics_(intrinsics), cvFromWorld_(cvFromWorld), centre_(centre) {}

PinholeCamera PinholeCamera::lookAt(const Intrinsics& intrinsics, const Eigen::Vector3d& eye,
                                    const Eigen::Vector3d& target,
                                    const Eigen::Vector3d& worldUp, double rollDeg) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  Eigen::Vector3d right = forward.cross(worldUp);
  checkInput(right.norm() > 1e-9, "camera cannot look along its up vector");
  right.normalize();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d cvFromWorld;
  cvFromWorld.row(0) = right.transpose();
  cvFromWorld.row(1) = down.transpose();
  cvFromWorld.row(2) = forward.transpose();
  const double roll = rollDeg * M_PI / 180.0;
  const Eigen::Matrix3d rolled =
      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose();
  return PinholeCamera(intrinsics, rolled * cvFromWorld, eye);
}

Eigen::Vector3d PinholeCamera::rayDirection(double x, double y) const {
  const Eigen::Vector3d cv((x - intrinsics_.cx) / intrinsics_.fx,
                           (y - intrinsics_.cy) / intrinsics_.fy, 1.0);
  return (cvFromWorld_.transpose() * cv).normalized();
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& worldPoint) const {
  const Eigen::Vector3d cv = cvFromWorld_ * (worldPoint - centre_);
  if (cv.z() <= 1e-9) return std::nullopt;
  return Eigen::Vector2d(intrinsics_.fx * cv.x() / cv.z() + intrinsics_.cx,
                         intrinsics_.fy * cv.y() / cv.z() + intrinsics_.cy);
}

Eigen::Vector3d PinholeCamera::vanishingPoint(const Eigen::Vector3d& worldDirection) const {
  return intrinsics_.K() * (cvFromWorld_ * worldDirection);
}

Eigen::Matrix3d PinholeCamera::vigilFromWorld() const { return kVigilFromCv * cvFromWorld_; }

Eigen::Vector3d PinholeCamera::toVigilDirection(const Eigen::Vector3d& d) const {
  return vigilFromWorld() * d;
}

Eigen::Vector3d PinholeCamera::toVigilPoint(const Eigen::Vector3d& p) const {
  return vigilFromWorld() * (p - centre_);
}

Eigen::Vector3d PinholeCamera::fromVigilDirection(const Eigen::Vector3d& d) const {
  return vigilFromWorld().transpose() * d;
}

Eigen::Vector3d PinholeCamera::fromVigilPoint(const Eigen::Vector3d& p) const {
  return vigilFromWorld().transpose() * p + centre_;
}

}  // namespace vigil
