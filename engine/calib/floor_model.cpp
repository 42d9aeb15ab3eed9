#include "vigil/calib/floor_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "vigil/core/error.h"
#include "vigil/core/number_text.h"

namespace vigil {

namespace {

constexpr double kPi = 3.14159265358979323846;

double degrees(double rad) { return rad * 180.0 / kPi; }

// Degrees by which the viewing rays of a and b miss a right angle for focal length f.
double missDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double f) {
  const Eigen::Vector3d ra(a.x(), a.y(), f), rb(b.x(), b.y(), f);
  const double c = std::clamp(ra.dot(rb) / (ra.norm() * rb.norm()), -1.0, 1.0);
  return std::abs(90.0 - degrees(std::acos(c)));
}

double focalForFov(int width, double fovDeg) { return (width / 2.0) / std::tan(fovDeg * kPi / 360.0); }

}  // namespace

AcceptedCalibration calibrateAcceptedVps(const std::vector<VanishingPoint>& vps, int width, int height,
                                         const VpAcceptance& limits) {
  checkInput(width > 0 && height > 0, "image size must be positive");
  checkInput(vps.size() == 2 || vps.size() == 3,
             "accept two or three vanishing points of orthogonal directions, not " + std::to_string(vps.size()));
  for (std::size_t i = 0; i < vps.size(); ++i)
    checkInput(!vps[i].atInfinity() && std::isfinite(vps[i].x) && std::isfinite(vps[i].y),
               "vanishing point " + std::to_string(i + 1) + " (" + toString(vps[i].label) +
                   ") is at infinity: it gives no focal length");
  const double fMin = focalForFov(width, limits.maxFovDeg), fMax = focalForFov(width, limits.minFovDeg);
  const std::string lens = "(a field of view of " + fixedText(limits.minFovDeg, 0) + "° to " + fixedText(limits.maxFovDeg, 0) + "°)";
  if (vps.size() == 2) {
    // The principal point at the image centre, as calibrateFromVps takes it for two VPs.
    const Eigen::Vector2d c((width - 1) / 2.0, (height - 1) / 2.0);
    const Eigen::Vector2d a = Eigen::Vector2d(vps[0].x, vps[0].y) - c, b = Eigen::Vector2d(vps[1].x, vps[1].y) - c;
    const double f2 = -a.dot(b);
    if (!(f2 > 0) || std::sqrt(f2) < fMin || std::sqrt(f2) > fMax) {
      double best = 90.0;
      for (int k = 0; k <= 512; ++k) best = std::min(best, missDeg(a, b, fMin * std::pow(fMax / fMin, k / 512.0)));
      throw InputError("the " + std::string(toString(vps[0].label)) + " and " + toString(vps[1].label) +
                       " vanishing points are not of orthogonal directions: with any plausible lens " + lens +
                       " their directions miss a right angle by " + fixedText(best, 1) + "° at least");
    }
  }
  AcceptedCalibration out;
  out.calibration = calibrateFromVps(vps, width, height);
  out.pose = stationPose(out.calibration, vps);
  out.orthogonalityErrorDeg = out.pose.orthogonalityErrorDeg;
  out.fovDeg = 2.0 * degrees(std::atan((width / 2.0) / out.calibration.focal));
  checkInput(out.calibration.focal >= fMin && out.calibration.focal <= fMax,
             "the vanishing points give a focal length of " + fixedText(out.calibration.focal, 0) +
                 " px, a field of view of " + fixedText(out.fovDeg, 0) + "°: not a plausible lens " + lens);
  checkInput(out.orthogonalityErrorDeg <= limits.maxOrthogonalityErrorDeg,
             "the three vanishing points are not of orthogonal directions: they miss a right angle by " +
                 fixedText(out.orthogonalityErrorDeg, 1) + "° (at most " + fixedText(limits.maxOrthogonalityErrorDeg, 1) +
                 "° accepted); accept the two best ones");
  return out;
}

FloorModel::FloorModel(double focalPx, double cx, double cy, const Eigen::Matrix3d& cvFromWorld, double heightM)
    : focal_(focalPx), cx_(cx), cy_(cy), height_(heightM), cvFromWorld_(cvFromWorld) {
  checkInput(std::isfinite(focalPx) && focalPx > 0, "the focal length must be positive");
  checkInput(std::isfinite(cx) && std::isfinite(cy), "the principal point must be a number");
  checkInput(std::isfinite(heightM) && heightM > 0, "the camera height must be positive (metres)");
  checkInput(cvFromWorld.allFinite() &&
                 (cvFromWorld.transpose() * cvFromWorld - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                 cvFromWorld.determinant() > 0,
             "the calibration's rotation is not a rotation");
  centre_ = Eigen::Vector3d(0, 0, heightM);
}

Eigen::Vector3d FloorModel::ray(double x, double y) const {
  return (cvFromWorld_.transpose() * Eigen::Vector3d((x - cx_) / focal_, (y - cy_) / focal_, 1.0)).normalized();
}

Eigen::Vector3d FloorModel::floorPoint(double x, double y) const {
  checkInput(std::isfinite(x) && std::isfinite(y), "the pixel must be a number");
  const Eigen::Vector3d d = ray(x, y);
  // Rays nearly along the horizon meet the floor absurdly far (and unreliably): refused.
  checkInput(d.z() < -1e-3, "pixel (" + fixedText(x, 1) + ", " + fixedText(y, 1) +
                                ") looks at or above the horizon: it sees no floor");
  return centre_ + d * (height_ / -d.z());
}

double FloorModel::floorDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return (floorPoint(a.x(), a.y()) - floorPoint(b.x(), b.y())).norm();
}

FloorModel::Height FloorModel::heightAbove(const Eigen::Vector2d& foot, const Eigen::Vector2d& top) const {
  Height h;
  h.foot = floorPoint(foot.x(), foot.y());
  checkInput(std::isfinite(top.x()) && std::isfinite(top.y()), "the pixel must be a number");
  const Eigen::Vector3d d = ray(top.x(), top.y()), up(0, 0, 1);
  // Closest points of the top's ray C + t d and the foot's vertical F + s up.
  const Eigen::Vector3d w = centre_ - h.foot;
  const double b = d.dot(up), denom = 1.0 - b * b;
  checkInput(denom > 1e-6, "the point above looks along the vertical: no height can be measured");
  const double t = (b * up.dot(w) - d.dot(w)) / denom;
  const double s = (up.dot(w) - b * d.dot(w)) / denom;
  checkInput(t > 0, "the point above is behind the camera");
  checkInput(s >= 0, "the point above is below the floor point: click the foot on the floor first, then the top");
  h.metres = s;
  const std::optional<Eigen::Vector2d> p = project(h.foot + s * up);
  h.topPixel = p ? *p : top;
  return h;
}

std::optional<Eigen::Vector2d> FloorModel::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d c = cvFromWorld_ * (p - centre_);
  if (!(c.z() > 1e-9)) return std::nullopt;
  return Eigen::Vector2d(focal_ * c.x() / c.z() + cx_, focal_ * c.y() / c.z() + cy_);
}

double heightFromFloorLength(double focalPx, double cx, double cy, const Eigen::Matrix3d& cvFromWorld,
                             const Eigen::Vector2d& a, const Eigen::Vector2d& b, double lengthM) {
  checkInput(std::isfinite(lengthM) && lengthM > 0, "the known length must be positive (metres)");
  // Floor points scale with the height: measure at 1 m, then scale.
  const FloorModel unit(focalPx, cx, cy, cvFromWorld, 1.0);
  const double d = unit.floorDistance(a, b);
  checkInput(d > 1e-9, "the two ends of the known length are one floor point");
  return lengthM / d;
}

std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> horizonInImage(double focalPx, double cx, double cy,
                                                                          const Eigen::Vector3d& upCv, int width,
                                                                          int height) {
  checkInput(focalPx > 0 && width > 0 && height > 0 && upCv.allFinite() && upCv.norm() > 0,
             "the horizon needs a focal length, an image size and the floor's normal");
  // Pixels whose ray is level: up · K⁻¹ p = 0, a line l · (x, y, 1) = 0.
  const Eigen::Vector3d l(upCv.x() / focalPx, upCv.y() / focalPx,
                          upCv.z() - upCv.x() * cx / focalPx - upCv.y() * cy / focalPx);
  const double w = width - 1, h = height - 1;
  std::vector<Eigen::Vector2d> hits;
  auto keep = [&](double x, double y) {
    if (x >= -1e-9 && x <= w + 1e-9 && y >= -1e-9 && y <= h + 1e-9) {
      for (const auto& p : hits)
        if ((p - Eigen::Vector2d(x, y)).norm() < 1e-6) return;
      hits.emplace_back(x, y);
    }
  };
  if (std::abs(l.y()) > 1e-12) {
    keep(0, -l.z() / l.y());
    keep(w, -(l.z() + l.x() * w) / l.y());
  }
  if (std::abs(l.x()) > 1e-12) {
    keep(-l.z() / l.x(), 0);
    keep(-(l.z() + l.y() * h) / l.x(), h);
  }
  if (hits.size() < 2) return std::nullopt;
  return std::make_pair(hits[0], hits[1]);
}

CameraAngles cameraAngles(const Eigen::Matrix3d& cvFromWorld) {
  const Eigen::Vector3d up = cvFromWorld.col(2);  // the floor's normal in the cv frame
  CameraAngles a;
  a.tiltDownDeg = degrees(std::asin(std::clamp(-up.z(), -1.0, 1.0)));
  // Up seen in the image is −y for an upright camera.
  a.rollDeg = degrees(std::atan2(up.x(), -up.y()));
  return a;
}

}  // namespace vigil
