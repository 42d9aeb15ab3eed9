#include "vigil/planes/plane_extraction.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <unordered_map>

#include "vigil/core/error.h"

namespace vigil::planes {
namespace {

struct Candidate {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double d = 0;
};

// Inliers of the plane among the points still free, as indices into `free`.
std::vector<int> inliersOf(const Candidate& p, const std::vector<Eigen::Vector3f>& points,
                           const std::vector<int>& free, double threshold) {
  std::vector<int> in;
  const Eigen::Vector3f n = p.n.cast<float>();
  const auto d = static_cast<float>(p.d), t = static_cast<float>(threshold);
  for (int k = 0; k < static_cast<int>(free.size()); ++k)
    if (std::abs(n.dot(points[free[k]]) + d) < t) in.push_back(k);
  return in;
}

int countInliers(const Candidate& p, const std::vector<Eigen::Vector3f>& points, const std::vector<int>& free,
                 double threshold) {
  const Eigen::Vector3f n = p.n.cast<float>();
  const auto d = static_cast<float>(p.d), t = static_cast<float>(threshold);
  int count = 0;
  for (int i : free) count += std::abs(n.dot(points[i]) + d) < t;
  return count;
}

// Least squares: the plane through the inliers' centroid normal to their least spread.
Candidate refit(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& free,
                const std::vector<int>& in) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k : in) mean += points[free[k]].cast<double>();
  mean /= static_cast<double>(in.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int k : in) {
    const Eigen::Vector3d q = points[free[k]].cast<double>() - mean;
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  Candidate p;
  p.n = eig.eigenvectors().col(0).normalized();  // smallest eigenvalue first
  p.d = -p.n.dot(mean);
  return p;
}

// Towards the sensor: the origin on the positive side (d > 0); through the origin, b >= 0.
void orient(Candidate& p) {
  const bool flip = p.d < -1e-12 || (std::abs(p.d) <= 1e-12 && p.n.y() < 0);
  if (flip) p.n = -p.n, p.d = -p.d;
}

// The connected parts of the points `members` (indices into points): points in the same or
// in touching cells of a regionGap grid are joined, so parts closer than the gap always
// join and parts more than 2√3 gaps apart never do.
void splitRegions(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& members, double gap,
                  int minRegion, Plane& plane) {
  std::unordered_map<std::int64_t, int> cellOf;  // cell key -> cell index
  std::vector<Eigen::Vector3i> cells;
  std::vector<int> cellOfPoint(members.size());
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x() & 0x1fffff) << 42) | (static_cast<std::int64_t>(c.y() & 0x1fffff) << 21) |
           static_cast<std::int64_t>(c.z() & 0x1fffff);
  };
  for (std::size_t k = 0; k < members.size(); ++k) {
    const Eigen::Vector3f& p = points[members[k]];
    const Eigen::Vector3i c((p / static_cast<float>(gap)).array().floor().cast<int>());
    const auto [it, added] = cellOf.emplace(key(c), static_cast<int>(cells.size()));
    if (added) cells.push_back(c);
    cellOfPoint[k] = it->second;
  }
  std::vector<int> parent(cells.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cellOf.find(key(cells[i] + Eigen::Vector3i(dx, dy, dz)));
          if (it != cellOf.end()) parent[find(static_cast<int>(i))] = find(it->second);
        }
  std::unordered_map<int, PlaneRegion> byRoot;
  for (std::size_t k = 0; k < members.size(); ++k) {
    PlaneRegion& r = byRoot[find(cellOfPoint[k])];
    const Eigen::Vector3d p = points[members[k]].cast<double>();
    if (r.inliers == 0) r.min = r.max = p;
    r.min = r.min.cwiseMin(p), r.max = r.max.cwiseMax(p);
    r.centre += p;
    ++r.inliers;
  }
  for (auto& [root, r] : byRoot) {
    r.centre /= r.inliers;
    if (r.inliers >= minRegion) plane.regions.push_back(r);
    else plane.fragmentPoints += r.inliers;
  }
  std::sort(plane.regions.begin(), plane.regions.end(), [](const PlaneRegion& a, const PlaneRegion& b) {
    if (a.inliers != b.inliers) return a.inliers > b.inliers;
    return std::lexicographical_compare(a.centre.data(), a.centre.data() + 3, b.centre.data(), b.centre.data() + 3);
  });
}

}  // namespace

void PlaneOptions::check() const {
  checkInput(std::isfinite(threshold) && threshold > 0.0 && threshold <= 10.0,
             "the plane threshold must lie in (0, 10] metres, got " + std::to_string(threshold));
  checkInput(maxPlanes >= 1 && maxPlanes <= 64, "the number of planes must lie in 1..64, got " +
                                                    std::to_string(maxPlanes));
  checkInput(minInliers >= 3, "a plane needs at least 3 inliers, got " + std::to_string(minInliers));
  checkInput(maxIterations >= 1 && maxIterations <= 1000000,
             "RANSAC iterations must lie in 1..1000000, got " + std::to_string(maxIterations));
  checkInput(std::isfinite(regionGap) && regionGap >= 1e-3 && regionGap <= 100.0,
             "the region gap must lie in [0.001, 100] metres, got " + std::to_string(regionGap));
}

PlaneResult extractPlanes(const std::vector<Eigen::Vector3f>& points, const PlaneOptions& options,
                          Progress& progress) {
  options.check();
  PlaneResult result;
  result.labels.assign(points.size(), -1);
  std::vector<int> free;
  free.reserve(points.size());
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    if (points[i].allFinite()) free.push_back(i);
  checkInput(free.size() >= 3, "the cloud has " + std::to_string(free.size()) +
                                   " finite points; a plane needs at least 3");
  std::mt19937 rng(options.seed);
  while (static_cast<int>(result.planes.size()) < options.maxPlanes &&
         static_cast<int>(free.size()) >= std::max(3, options.minInliers)) {
    if (progress.cancelled()) throw InputError("plane extraction cancelled");
    progress.report(static_cast<double>(result.planes.size()) / options.maxPlanes,
                    "plane " + std::to_string(result.planes.size() + 1));
    std::uniform_int_distribution<int> pick(0, static_cast<int>(free.size()) - 1);
    Candidate best;
    int bestCount = 0;
    // Samples until 99 % sure of one all-inlier sample at the best inlier share seen.
    double needed = options.maxIterations;
    for (int it = 0; it < options.maxIterations && it < needed; ++it) {
      const int i = pick(rng), j = pick(rng), k = pick(rng);
      if (i == j || j == k || i == k) continue;
      const Eigen::Vector3d p0 = points[free[i]].cast<double>();
      const Eigen::Vector3d n = (points[free[j]].cast<double>() - p0).cross(points[free[k]].cast<double>() - p0);
      const double norm = n.norm();
      if (!(norm > 1e-12)) continue;  // three points on a line
      Candidate c;
      c.n = n / norm;
      c.d = -c.n.dot(p0);
      const int count = countInliers(c, points, free, options.threshold);
      if (count <= bestCount) continue;
      best = c, bestCount = count;
      const double share = static_cast<double>(count) / static_cast<double>(free.size());
      const double miss = 1.0 - share * share * share;
      needed = miss <= 0.0 ? 0.0 : miss >= 1.0 ? options.maxIterations : std::log(0.01) / std::log(miss);
    }
    if (bestCount < options.minInliers) break;
    // Refit on the inliers, then take the refitted plane's inliers (kept only if no fewer).
    const std::vector<int> first = inliersOf(best, points, free, options.threshold);
    Candidate refined = refit(points, free, first);
    std::vector<int> in = inliersOf(refined, points, free, options.threshold);
    if (in.size() < first.size()) refined = best, in = first;
    orient(refined);
    const int index = static_cast<int>(result.planes.size());
    Plane plane;
    plane.a = refined.n.x(), plane.b = refined.n.y(), plane.c = refined.n.z(), plane.d = refined.d;
    plane.inliers = static_cast<int>(in.size());
    std::vector<char> taken(free.size(), 0);
    std::vector<int> members;
    members.reserve(in.size());
    for (int k : in) taken[k] = 1, result.labels[free[k]] = index, members.push_back(free[k]);
    splitRegions(points, members, options.regionGap, std::max(3, options.minInliers / 10), plane);
    result.planes.push_back(std::move(plane));
    std::vector<int> rest;
    rest.reserve(free.size() - in.size());
    for (int k = 0; k < static_cast<int>(free.size()); ++k)
      if (!taken[k]) rest.push_back(free[k]);
    free.swap(rest);
  }
  progress.report(1.0, "done");
  return result;
}

}  // namespace vigil::planes
