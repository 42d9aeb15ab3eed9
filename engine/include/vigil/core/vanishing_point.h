#pragma once
// A vanishing point as a homogeneous image point. Pixel coordinates: x = column, y = row
// (down), origin at the centre of the top-left pixel. w = 1 for a finite point (x, y); w = 0
// for a point at infinity, where (x, y) is the unit image direction the lines run along.
// Never huge or NaN coordinates.

#include <Eigen/Core>
#include <string>

namespace vigil {

enum class VpLabel { Tracks, Horizontal, Vertical, Other };

// "tracks", "horizontal", "vertical", "other".
const char* toString(VpLabel label);

struct VanishingPoint {
  double x = 0.0;
  double y = 0.0;
  double w = 1.0;  // 1 finite, 0 at infinity
  VpLabel label = VpLabel::Other;
  double vote = 0.0;

  bool atInfinity() const { return w == 0.0; }

  // From any homogeneous 3-vector h (not all zero): finite when the point lies within
  // maxFinite pixels of the origin, else a unit direction with w = 0. The sign of a
  // direction is fixed so that its first non-zero component is positive.
  static VanishingPoint fromHomogeneous(const Eigen::Vector3d& h, VpLabel label,
                                        double maxFinite = 1e9);
};

}  // namespace vigil
