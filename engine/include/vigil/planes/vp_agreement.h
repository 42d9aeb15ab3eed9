#pragma once
// Plane normals confirm the vanishing points (thesis chapter 5): the floor's normal must be
// the vertical VP's direction K⁻¹v, and a wall's normal one horizontal VP's direction and
// square to the vertical. A disagreement over `limitDeg` flags "VP or calibration suspect".
// The floor plane also gives the camera's height, the calibration's metric scale.
//
// Frames: planes in the depth camera's Vigil frame (x right, y up, z towards the viewer),
// VPs in the colour image; colourFromDepth maps depth-frame points into the colour camera's
// Vigil frame (rotation R, translation t = the depth camera's centre there).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "vigil/core/vanishing_point.h"
#include "vigil/planes/plane_extraction.h"

namespace vigil::planes {

struct VpCheckOptions {
  double limitDeg = 2.0;       // over this, the VP or the calibration is suspect
  double floorWithinDeg = 20;  // a plane facing up within this of the vertical VP is floor-like
  double wallWithinDeg = 20;   // a plane within this of square to the vertical is a wall
  void check() const;          // throws InputError
};

enum class PlaneRole { Floor, Wall };

struct PlaneVpAngle {
  int plane = -1;             // index into the planes
  PlaneRole role = PlaneRole::Floor;
  int vp = -1;                // index into the VPs compared with (-1: no horizontal VP for a wall)
  double angleDeg = 0;        // between the normal and the VP's direction, sign-free
  double tiltDeg = 0;         // walls: off square to the vertical VP (floor: = angleDeg)
  bool suspect = false;       // max(angleDeg, tiltDeg) > limitDeg
};

struct VpAgreement {
  std::vector<PlaneVpAngle> angles;  // the floor first, then walls in plane order
  std::optional<int> floor;          // index of the floor plane
  std::optional<double> cameraHeight;       // colour camera above the floor plane, m
  std::optional<double> depthCameraHeight;  // depth camera above it, m
  bool suspect = false;                     // any angle suspect
};

// The direction (colour camera's Vigil frame, unit) of a VP through intrinsics K: K⁻¹v.
Eigen::Vector3d vpDirection(const Eigen::Matrix3d& K, const VanishingPoint& vp);

// The floor: among planes facing up (normal within floorWithinDeg of the vertical VP, the
// camera above it), the one with most inliers. Walls: planes within wallWithinDeg of square
// to the vertical. Throws InputError when K is not a camera matrix (focal lengths not
// positive, not finite) or when no VP is labelled vertical.
VpAgreement checkPlanesAgainstVps(const std::vector<Plane>& planes, const Eigen::Matrix3d& colourK,
                                  const std::vector<VanishingPoint>& vps,
                                  const Eigen::Isometry3d& colourFromDepth = Eigen::Isometry3d::Identity(),
                                  const VpCheckOptions& options = VpCheckOptions());

}  // namespace vigil::planes
