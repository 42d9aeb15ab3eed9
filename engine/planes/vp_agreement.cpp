#include "vigil/planes/vp_agreement.h"

#include <cmath>
#include <string>

#include "vigil/core/error.h"

namespace vigil::planes {
namespace {

double degrees(double radians) { return radians * 180.0 / M_PI; }

// Angle between two lines through the origin (sign-free), degrees.
double lineAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return degrees(std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))));
}

}  // namespace

void VpCheckOptions::check() const {
  checkInput(std::isfinite(limitDeg) && limitDeg > 0 && limitDeg <= 45, "the VP check limit must lie in (0, 45] degrees");
  checkInput(std::isfinite(floorWithinDeg) && floorWithinDeg > 0 && floorWithinDeg <= 45,
             "the floor's angle must lie in (0, 45] degrees");
  checkInput(std::isfinite(wallWithinDeg) && wallWithinDeg > 0 && wallWithinDeg <= 45,
             "the wall's angle must lie in (0, 45] degrees");
}

Eigen::Vector3d vpDirection(const Eigen::Matrix3d& K, const VanishingPoint& vp) {
  const Eigen::Vector3d cv = K.inverse() * Eigen::Vector3d(vp.x, vp.y, vp.w);
  const Eigen::Vector3d vigil(cv.x(), -cv.y(), -cv.z());
  checkInput(vigil.allFinite() && vigil.norm() > 1e-12, "a vanishing point has no direction");
  return vigil.normalized();
}

VpAgreement checkPlanesAgainstVps(const std::vector<Plane>& planes, const Eigen::Matrix3d& K,
                                  const std::vector<VanishingPoint>& vps, const Eigen::Isometry3d& colourFromDepth,
                                  const VpCheckOptions& options) {
  options.check();
  checkInput(K.allFinite() && K(0, 0) > 0 && K(1, 1) > 0 && std::abs(K(2, 2) - 1.0) < 1e-9 && K(2, 0) == 0 &&
                 K(2, 1) == 0,
             "the colour camera's intrinsics are not a camera matrix (positive focal lengths, last row 0 0 1)");
  checkInput(colourFromDepth.matrix().allFinite(), "the depth camera's pose is not finite");
  int vertical = -1;
  for (std::size_t i = 0; i < vps.size() && vertical < 0; ++i)
    if (vps[i].label == VpLabel::Vertical) vertical = static_cast<int>(i);
  checkInput(vertical >= 0, "the plane check needs a vertical VP");
  // Up: the vertical direction on the image's upper side (zenith, not nadir).
  Eigen::Vector3d up = vpDirection(K, vps[vertical]);
  if (up.y() < 0) up = -up;
  const Eigen::Matrix3d R = colourFromDepth.linear();
  const Eigen::Vector3d t = colourFromDepth.translation();
  VpAgreement out;
  // Each plane in the colour camera's frame: n_c = R n, d_c = d − n_c · t.
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  for (const Plane& p : planes) {
    const Eigen::Vector3d n = R * Eigen::Vector3d(p.a, p.b, p.c);
    normals.push_back(n);
    offsets.push_back(p.d - n.dot(t));
  }
  for (std::size_t i = 0; i < planes.size(); ++i) {
    // Oriented towards the depth camera, a floor below it faces up.
    const bool facesUp = normals[i].dot(up) > std::cos(options.floorWithinDeg * M_PI / 180.0);
    if (facesUp && (!out.floor || planes[i].inliers > planes[*out.floor].inliers)) out.floor = static_cast<int>(i);
  }
  if (out.floor) {
    const int f = *out.floor;
    PlaneVpAngle a;
    a.plane = f;
    a.role = PlaneRole::Floor;
    a.vp = vertical;
    a.angleDeg = a.tiltDeg = lineAngle(normals[f], up);
    a.suspect = a.angleDeg > options.limitDeg;
    out.angles.push_back(a);
    out.depthCameraHeight = planes[f].d;
    out.cameraHeight = offsets[f];
  }
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const double tilt = 90.0 - lineAngle(normals[i], up);  // 0 for a vertical wall
    if (tilt > options.wallWithinDeg) continue;
    PlaneVpAngle a;
    a.plane = static_cast<int>(i);
    a.role = PlaneRole::Wall;
    a.tiltDeg = tilt;
    a.angleDeg = tilt;
    double best = 1e9;
    for (std::size_t v = 0; v < vps.size(); ++v) {
      if (vps[v].label == VpLabel::Vertical) continue;
      const double angle = lineAngle(normals[i], vpDirection(K, vps[v]));
      if (angle < best) best = angle, a.vp = static_cast<int>(v);
    }
    if (a.vp >= 0) a.angleDeg = best;
    a.suspect = std::max(a.angleDeg, a.tiltDeg) > options.limitDeg;
    out.angles.push_back(a);
  }
  for (const PlaneVpAngle& a : out.angles) out.suspect = out.suspect || a.suspect;
  return out;
}

}  // namespace vigil::planes
