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

std::optional<cv::Point2d> holderFoot(const std::vector<cv::Rect>& people, const std::vector<cv::Point2d>& feet,
                                      const cv::Rect& region) {
  const cv::Point2d centre(region.x + 0.5 * region.width, region.y + 0.5 * region.height);
  std::optional<cv::Point2d> best;
  int bestOverlap = 0;
  for (std::size_t k = 0; k < people.size() && k < feet.size(); ++k) {
    const cv::Rect& box = people[k];
    if (!(centre.x >= box.x && centre.x < box.x + box.width && centre.y >= box.y && centre.y < box.y + box.height))
      continue;
    if (feet[k].y < region.y + region.height) continue;  // the feet are below what is held
    const int overlap = (box & region).area();
    if (overlap > bestOverlap) {
      bestOverlap = overlap;
      best = feet[k];
    }
  }
  return best;
}

}  // namespace vigil
