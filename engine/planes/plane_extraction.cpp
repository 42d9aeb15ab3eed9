#include "vigil/planes/plane_extraction.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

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

}  // namespace

void PlaneOptions::check() const {
  checkInput(std::isfinite(threshold) && threshold > 0.0 && threshold <= 10.0,
             "the plane threshold must lie in (0, 10] metres, got " + std::to_string(threshold));
  checkInput(maxPlanes >= 1 && maxPlanes <= 64, "the number of planes must lie in 1..64, got " +
                                                    std::to_string(maxPlanes));
  checkInput(minInliers >= 3, "a plane needs at least 3 inliers, got " + std::to_string(minInliers));
  checkInput(maxIterations >= 1 && maxIterations <= 1000000,
             "RANSAC iterations must lie in 1..1000000, got " + std::to_string(maxIterations));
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
    result.planes.push_back({refined.n.x(), refined.n.y(), refined.n.z(), refined.d, static_cast<int>(in.size())});
    std::vector<char> taken(free.size(), 0);
    for (int k : in) taken[k] = 1, result.labels[free[k]] = index;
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
