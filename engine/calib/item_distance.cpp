#include "vigil/calib/item_distance.h"

#include <cmath>

namespace vigil {

std::optional<double> floorDepth(const FloorCamera& c, double x, double y) {
  if (!(c.heightM > 0) || !(c.focalPx > 0) || !c.upCv.allFinite() || c.upCv.norm() == 0) return std::nullopt;
  const Eigen::Vector3d ray((x - c.cx) / c.focalPx, (y - c.cy) / c.focalPx, 1.0);
  const double along = ray.dot(c.upCv.normalized());
  // A ray must go down at least a little: near the horizon the depth runs away.
  if (!(along < -1e-3)) return std::nullopt;
  const double depth = c.heightM / -along;  // the ray's z is 1, so this is the depth
  if (!std::isfinite(depth) || depth > 200.0) return std::nullopt;
  return depth;
}

}  // namespace vigil
