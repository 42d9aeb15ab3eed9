#include "vigil/calib/vp_calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "vigil/core/error.h"

namespace vigil {
namespace {

std::string pointText(const VanishingPoint& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ")";
}

// f² from a pair, or a reason why the pair cannot be orthogonal directions.
double focalSquared(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return -(a - c).dot(b - c);
}

Eigen::Vector2d orthocentre(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            const Eigen::Vector2d& c) {
  // Intersection of the altitudes from a (perpendicular to bc) and from b (perpendicular to ac).
  Eigen::Matrix2d m;
  m.row(0) = (c - b).transpose();
  m.row(1) = (c - a).transpose();
  const Eigen::Vector2d rhs((c - b).dot(a), (c - a).dot(b));
  checkInput(std::abs(m.determinant()) > 1e-9 * (c - b).squaredNorm() * (c - a).squaredNorm(),
             "the three vanishing points are colinear: no principal point");
  return m.colPivHouseholderQr().solve(rhs);
}

}  // namespace

VpCalibration calibrateFromVps(const std::vector<VanishingPoint>& vps, int width, int height) {
  checkInput(width > 0 && height > 0, "image size must be positive, got " +
                                          sizeToString(width, height));
  checkInput(vps.size() >= 2 && vps.size() <= 3,
             "calibration needs two or three vanishing points of orthogonal directions, got " +
                 std::to_string(vps.size()));
  std::vector<Eigen::Vector2d> pts;
  for (size_t i = 0; i < vps.size(); ++i) {
    checkInput(std::isfinite(vps[i].x) && std::isfinite(vps[i].y), "vanishing point " +
                                                                       std::to_string(i + 1) +
                                                                       " is not a number");
    checkInput(!vps[i].atInfinity(),
               "vanishing point " + std::to_string(i + 1) +
                   " is at infinity: the focal length cannot be measured from it (its "
                   "direction is parallel to the image plane)");
    pts.emplace_back(vps[i].x, vps[i].y);
  }
  VpCalibration out;
  out.vpsUsed = static_cast<int>(vps.size());
  Eigen::Vector2d c((width - 1) / 2.0, (height - 1) / 2.0);
  if (vps.size() == 3) {
    c = orthocentre(pts[0], pts[1], pts[2]);
    checkInput(c.x() >= 0 && c.y() >= 0 && c.x() <= width - 1 && c.y() <= height - 1,
               "the orthocentre of the three vanishing points (" + std::to_string(c.x()) + ", " +
                   std::to_string(c.y()) + ") lies outside the image: they are not of three "
                   "orthogonal directions");
  }
  double f2 = focalSquared(pts[0], pts[1], c);
  checkInput(f2 > 1e-6 * (pts[0] - c).norm() * (pts[1] - c).norm() && f2 > 1.0,
             "vanishing points " + pointText(vps[0]) + " and " + pointText(vps[1]) +
                 " cannot be of orthogonal directions (they lie on the same side of the "
                 "principal point, or nearly in line with it)");
  out.focal = std::sqrt(f2);
  if (vps.size() == 3) {
    for (auto [i, j] : {std::pair<int, int>{0, 2}, {1, 2}}) {
      const double g2 = focalSquared(pts[i], pts[j], c);
      if (g2 > 0) out.focalSpread = std::max(out.focalSpread, std::abs(std::sqrt(g2) - out.focal));
    }
  }
  out.cx = c.x();
  out.cy = c.y();
  Eigen::Matrix3d kinv = Eigen::Matrix3d::Identity();
  kinv(0, 0) = kinv(1, 1) = 1.0 / out.focal;
  kinv(0, 2) = -c.x() / out.focal;
  kinv(1, 2) = -c.y() / out.focal;
  Eigen::Matrix3d r;
  r.col(0) = (kinv * Eigen::Vector3d(pts[0].x(), pts[0].y(), 1.0)).normalized();
  r.col(1) = (kinv * Eigen::Vector3d(pts[1].x(), pts[1].y(), 1.0)).normalized();
  r.col(2) = r.col(0).cross(r.col(1));
  if (vps.size() == 3) {
    const Eigen::Vector3d third = (kinv * Eigen::Vector3d(pts[2].x(), pts[2].y(), 1.0)).normalized();
    if (third.dot(r.col(2)) < 0) r.col(2) = -r.col(2);
  }
  // Nearest rotation (the two directions are orthogonal only up to the VPs' noise).
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  out.rotation = svd.matrixU() * svd.matrixV().transpose();
  if (out.rotation.determinant() < 0) out.rotation.col(2) *= -1.0;
  return out;
}

VpCalibration calibrateFromDetectedVps(const std::vector<VanishingPoint>& detected, int width,
                                       int height, std::vector<VanishingPoint>* used) {
  checkInput(width > 0 && height > 0, "image size must be positive, got " +
                                          sizeToString(width, height));
  auto find = [&](VpLabel label) -> const VanishingPoint* {
    for (const VanishingPoint& v : detected)
      if (v.label == label && !v.atInfinity() && std::isfinite(v.x) && std::isfinite(v.y)) return &v;
    return nullptr;
  };
  const Eigen::Vector2d c((width - 1) / 2.0, (height - 1) / 2.0);
  const std::pair<VpLabel, VpLabel> pairs[] = {{VpLabel::Tracks, VpLabel::Vertical},
                                               {VpLabel::Horizontal, VpLabel::Vertical},
                                               {VpLabel::Tracks, VpLabel::Horizontal}};
  for (const auto& [la, lb] : pairs) {
    const VanishingPoint* a = find(la);
    const VanishingPoint* b = find(lb);
    if (!a || !b) continue;
    const Eigen::Vector2d pa(a->x, a->y), pb(b->x, b->y);
    if (!(focalSquared(pa, pb, c) > 1.0)) continue;
    if (used) *used = {*a, *b};
    return calibrateFromVps({*a, *b}, width, height);
  }
  throw InputError("the detected vanishing points hold no finite pair of orthogonal directions "
                   "(tracks, horizontal or vertical): no focal length can be measured");
}

double floorDistance(const VpCalibration& k, const Eigen::Vector3d& up, double height, double x,
                     double y) {
  checkInput(height > 0.0 && std::isfinite(height), "camera height must be positive (metres)");
  checkInput(up.allFinite() && up.norm() > 0, "the floor's up direction must be a non-zero vector");
  const Eigen::Vector3d ray((x - k.cx) / k.focal, (y - k.cy) / k.focal, 1.0);
  const double along = ray.dot(up.normalized());
  checkInput(along < -1e-9, "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                               ") looks at or above the horizon: it sees no floor");
  return (ray * (height / -along)).norm();
}

}  // namespace vigil

namespace vigil {

StationPose stationPose(const VpCalibration& k, const std::vector<VanishingPoint>& used) {
  std::vector<std::pair<Eigen::Vector3d, VpLabel>> dirs;
  for (const auto& vp : used) {
    if (vp.atInfinity()) continue;
    dirs.emplace_back(Eigen::Vector3d((vp.x - k.cx) / k.focal, (vp.y - k.cy) / k.focal, 1.0).normalized(), vp.label);
  }
  checkInput(dirs.size() >= 2, "a station pose needs two finite VPs");
  Eigen::Vector3d up = Eigen::Vector3d::Zero(), ground = Eigen::Vector3d::Zero();
  for (const auto& [d, label] : dirs) {
    if (label == VpLabel::Vertical && up.isZero()) up = d;
    else if (label != VpLabel::Vertical && ground.isZero()) ground = d;
  }
  if (up.isZero()) up = dirs[0].first.cross(dirs[1].first).normalized();
  if (ground.isZero()) ground = up.cross(Eigen::Vector3d::UnitX()).normalized();
  if (up.y() > 0) up = -up;  // up is against the image's down
  // The ground direction made exactly orthogonal to up, pointing away from the camera.
  ground = (ground - ground.dot(up) * up).normalized();
  if (ground.z() < 0) ground = -ground;
  StationPose pose;
  const Eigen::Vector3d x = ground.cross(up);
  pose.cvFromWorld.col(0) = x;
  pose.cvFromWorld.col(1) = ground;
  pose.cvFromWorld.col(2) = up;
  if (dirs.size() >= 3) {
    double worst = 0;
    for (std::size_t i = 0; i < dirs.size(); ++i)
      for (std::size_t j = i + 1; j < dirs.size(); ++j)
        worst = std::max(worst, std::abs(90.0 - std::acos(std::clamp(std::abs(dirs[i].first.dot(dirs[j].first)), 0.0, 1.0)) * 180.0 / M_PI));
    pose.orthogonalityErrorDeg = worst;
  }
  return pose;
}

}  // namespace vigil
