#include "vigil/planes/plane_extraction.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "vigil/core/error.h"
#include "plane_fit.h"

namespace vigil::planes {
namespace {

using detail::Candidate;
using detail::Soa;

// Hypotheses are scored on a random sample of the free points when the cloud is large: a
// quantised depth map (office1) needs ~1000 samples per plane, and scoring each on 250,000
// points was 95 % of the time. The best few are then counted on every free point.
constexpr int kScoringSample = 12000;
constexpr int kVerified = 4;

struct Scored {
  Candidate plane;
  int count = 0;
};

// RANSAC on `sample`: the kVerified best distinct hypotheses, best first.
std::vector<Scored> bestHypotheses(const Soa& sample, const PlaneOptions& options, const detail::Reach& reach,
                                   std::mt19937& rng) {
  std::vector<Scored> best;
  const int n = sample.size();
  std::uniform_int_distribution<int> pick(0, n - 1);
  double needed = options.maxIterations;
  for (int it = 0; it < options.maxIterations && it < needed; ++it) {
    const int i = pick(rng), j = pick(rng), k = pick(rng);
    if (i == j || j == k || i == k) continue;
    const Eigen::Vector3d p0 = sample.point(i).cast<double>();
    const Eigen::Vector3d nrm = (sample.point(j).cast<double>() - p0).cross(sample.point(k).cast<double>() - p0);
    const double norm = nrm.norm();
    if (!(norm > 1e-12)) continue;  // three points on a line
    Candidate c;
    c.n = nrm / norm;
    c.d = -c.n.dot(p0);
    const int count = detail::countWithin(c, sample, reach);
    if (best.size() == kVerified && count <= best.back().count) continue;
    best.push_back({c, count});
    std::sort(best.begin(), best.end(), [](const Scored& a, const Scored& b) { return a.count > b.count; });
    if (best.size() > kVerified) best.pop_back();
    if (count < best.front().count) continue;
    // Samples until 99 % sure of one all-inlier sample at the best inlier share seen.
    const double share = static_cast<double>(count) / n;
    const double miss = 1.0 - share * share * share;
    needed = miss <= 0.0 ? 0.0 : miss >= 1.0 ? options.maxIterations : std::log(0.01) / std::log(miss);
  }
  return best;
}

// A random sample of the free points.
Soa scoringSample(const Soa& free, std::mt19937& rng) {
  Soa s;
  s.reserve(kScoringSample);
  std::uniform_int_distribution<int> pick(0, free.size() - 1);
  for (int k = 0; k < kScoringSample; ++k) {
    const int i = pick(rng);
    s.pushFrom(free, i);
  }
  return s;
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
  checkInput(std::isfinite(normalCell) && (normalCell == 0.0 || (normalCell >= 1e-3 && normalCell <= 10.0)),
             "the normal cell must be 0 (off) or lie in [0.001, 10] metres, got " + std::to_string(normalCell));
  checkInput(std::isfinite(normalAngleDeg) && normalAngleDeg > 0 && normalAngleDeg < 90,
             "the normal angle must lie in (0, 90) degrees, got " + std::to_string(normalAngleDeg));
}

PlaneResult extractPlanes(const std::vector<Eigen::Vector3f>& points, const PlaneOptions& options,
                          Progress& progress) {
  options.check();
  PlaneResult result;
  result.labels.assign(points.size(), -1);
  result.regionLabels.assign(points.size(), -1);
  Soa free;
  free.reserve(static_cast<int>(points.size()));
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    if (points[i].allFinite()) free.push(points[i].x(), points[i].y(), points[i].z(), i);
  checkInput(free.size() >= 3, "the cloud has " + std::to_string(free.size()) +
                                   " finite points; a plane needs at least 3");
  detail::Reach reach;
  reach.threshold = options.threshold;
  reach.cosMax = std::cos(options.normalAngleDeg * M_PI / 180.0);
  if (options.normalCell > 0) detail::addLocalNormals(free, options.normalCell);
  const detail::Soa all = options.refitCorners ? free : detail::Soa();
  std::mt19937 rng(options.seed);
  std::vector<Candidate> found;
  while (static_cast<int>(found.size()) < options.maxPlanes && free.size() >= std::max(3, options.minInliers)) {
    if (progress.cancelled()) throw InputError("plane extraction cancelled");
    progress.report(0.9 * static_cast<double>(found.size()) / options.maxPlanes,
                    "plane " + std::to_string(found.size() + 1));
    const bool sampled = free.size() > 2 * kScoringSample;
    const Soa sample = sampled ? scoringSample(free, rng) : Soa();
    const Soa& pool = sampled ? sample : free;
    const std::vector<Scored> hypotheses = bestHypotheses(pool, options, reach, rng);
    Candidate best;
    int bestCount = 0;
    for (const Scored& h : hypotheses) {
      const int count = sampled ? detail::countWithin(h.plane, free, reach) : h.count;
      if (count > bestCount) best = h.plane, bestCount = count;
    }
    if (bestCount < options.minInliers) break;
    // Local optimisation on the pool: least squares on the inliers while that takes no fewer
    // points (the full-resolution fit comes with the joint refit below).
    int poolCount = 0;
    Candidate refined = detail::fitWithin(best, pool, reach, &poolCount);
    for (int round = 0; round < 3; ++round) {
      int count = 0;
      const Candidate next = detail::fitWithin(refined, pool, reach, &count);  // counts `refined`
      if (count < poolCount) break;
      const bool same = count == poolCount;
      best = refined, poolCount = count, refined = next;
      if (same) break;
    }
    detail::orient(best);
    found.push_back(best);
    free = detail::outside(best, free, options.threshold);
  }
  progress.report(0.9, "refining");
  // Points of a neighbouring plane near a corner lie within the threshold of both planes
  // and would tilt each least-squares fit towards the other: refit without them.
  if (options.refitCorners) found = detail::refineJointly(all, found, reach, options.minInliers);
  // A quantised depth map leaves the points of a plane that fall outside its band as planes
  // parallel to it at its offset (its layers, 2-4 cm apart at 3 m for a Kinect): with
  // mergeLayers each such plane becomes a layer of the first, and its points the first's.
  std::vector<int> owner(found.size());
  std::vector<Candidate> kept;
  std::vector<bool> layered;
  const double cosLayer = std::cos(M_PI / 180.0);
  for (std::size_t j = 0; j < found.size(); ++j) {
    owner[j] = -1;
    for (std::size_t k = 0; k < kept.size() && options.mergeLayers && owner[j] < 0; ++k)
      if (kept[k].n.dot(found[j].n) > cosLayer && std::abs(kept[k].d - found[j].d) < options.threshold)
        owner[j] = static_cast<int>(k), layered[k] = true;
    if (owner[j] < 0) owner[j] = static_cast<int>(kept.size()), kept.push_back(found[j]), layered.push_back(false);
  }
  // Labels as the sequential search takes them: each plane (or layer) its free points within
  // reach.
  std::vector<std::vector<int>> members(kept.size());
  std::vector<int> open;  // finite points not labelled yet
  open.reserve(points.size());
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    if (points[i].allFinite()) open.push_back(i);
  for (std::size_t p = 0; p < found.size(); ++p) {
    const Eigen::Vector3f n = found[p].n.cast<float>();
    const auto d = static_cast<float>(found[p].d), t = static_cast<float>(options.threshold);
    std::size_t stay = 0;
    for (const int i : open) {
      if (std::abs(n.dot(points[static_cast<std::size_t>(i)]) + d) < t)
        result.labels[static_cast<std::size_t>(i)] = owner[p], members[static_cast<std::size_t>(owner[p])].push_back(i);
      else
        open[stay++] = i;
    }
    open.resize(stay);
  }
  for (std::size_t p = 0; p < kept.size(); ++p) {
    if (layered[p] && members[p].size() >= 3) {  // the surface through all its layers
      detail::PlaneSums sums;
      sums.ref = -kept[p].d * kept[p].n;
      for (const int i : members[p]) {
        const Eigen::Vector3f& q = points[static_cast<std::size_t>(i)];
        sums.add(q.x(), q.y(), q.z());
      }
      kept[p] = sums.plane();
      detail::orient(kept[p]);
    }
    Plane plane;
    plane.a = kept[p].n.x(), plane.b = kept[p].n.y(), plane.c = kept[p].n.z(), plane.d = kept[p].d;
    plane.inliers = static_cast<int>(members[p].size());
    detail::splitRegions(points, members[p], options.regionGap, std::max(3, options.minInliers / 10), plane,
                         result.regionLabels);
    result.planes.push_back(std::move(plane));
  }
  progress.report(1.0, "done");
  return result;
}

}  // namespace vigil::planes
