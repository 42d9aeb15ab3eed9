// Region outlines: the convex hull (Andrew's monotone chain) of each region's points in its
// plane's coordinates, lifted back onto the plane.
#include <Eigen/Geometry>
#include <algorithm>
#include <map>

#include "vigil/planes/plane_extraction.h"

namespace vigil::planes {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

std::vector<RegionOutline> regionOutlines(const std::vector<Eigen::Vector3f>& points, const PlaneResult& result) {
  std::map<std::pair<int, int>, std::vector<int>> members;
  const std::size_t n = std::min({points.size(), result.labels.size(), result.regionLabels.size()});
  for (std::size_t i = 0; i < n; ++i)
    if (result.labels[i] >= 0 && result.regionLabels[i] >= 0)
      members[{result.labels[i], result.regionLabels[i]}].push_back(static_cast<int>(i));
  std::vector<RegionOutline> out;
  for (const auto& [key, indices] : members) {
    const Plane& plane = result.planes.at(static_cast<std::size_t>(key.first));
    const Eigen::Vector3d normal(plane.a, plane.b, plane.c);
    // An in-plane basis (u, v) with u × v = normal.
    const Eigen::Vector3d seed = std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = normal.cross(seed).normalized(), v = normal.cross(u);
    std::vector<Eigen::Vector2d> flat;
    flat.reserve(indices.size());
    for (int i : indices) {
      const Eigen::Vector3d p = points[static_cast<std::size_t>(i)].cast<double>();
      flat.emplace_back(u.dot(p), v.dot(p));
    }
    RegionOutline o;
    o.plane = key.first, o.region = key.second;
    for (const Eigen::Vector2d& c : hull(flat)) o.corners.push_back(c.x() * u + c.y() * v - plane.d * normal);
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace vigil::planes
