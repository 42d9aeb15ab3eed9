#include "vigil/core/vanishing_point.h"

#include <cmath>

#include "vigil/core/error.h"

namespace vigil {

const char* toString(VpLabel label) {
  switch (label) {
    case VpLabel::Tracks: return "tracks";
    case VpLabel::Horizontal: return "horizontal";
    case VpLabel::Vertical: return "vertical";
    case VpLabel::Other: return "other";
  }
  return "other";
}

VanishingPoint VanishingPoint::fromHomogeneous(const Eigen::Vector3d& h, VpLabel label,
                                               double maxFinite) {
  checkInput(h.allFinite() && h.norm() > 0.0, "a vanishing point needs a non-zero, finite "
                                               "homogeneous vector");
  VanishingPoint vp;
  vp.label = label;
  const double planar = std::hypot(h.x(), h.y());
  if (std::abs(h.z()) * maxFinite > planar) {
    vp.x = h.x() / h.z();
    vp.y = h.y() / h.z();
    vp.w = 1.0;
    return vp;
  }
  double dx = h.x() / planar, dy = h.y() / planar;
  if (dx < 0.0 || (dx == 0.0 && dy < 0.0)) dx = -dx, dy = -dy;
  vp.x = dx;
  vp.y = dy;
  vp.w = 0.0;
  return vp;
}

}  // namespace vigil
