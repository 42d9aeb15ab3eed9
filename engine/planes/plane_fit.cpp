#include "plane_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace vigil::planes::detail {

int countWithin(const Candidate& p, const Soa& s, const Reach& reach) {
  const auto a = static_cast<float>(p.n.x()), b = static_cast<float>(p.n.y()), c = static_cast<float>(p.n.z());
  const auto d = static_cast<float>(p.d), t = static_cast<float>(reach.threshold);
  const float *x = s.x.data(), *y = s.y.data(), *z = s.z.data();
  int count = 0;
  const int n = s.size();
  if (s.nx.empty()) {
    for (int k = 0; k < n; ++k) count += std::abs(a * x[k] + b * y[k] + c * z[k] + d) < t;
    return count;
  }
  const float *nx = s.nx.data(), *ny = s.ny.data(), *nz = s.nz.data();
  const auto cosMax = static_cast<float>(reach.cosMax);
  for (int k = 0; k < n; ++k)
    count += (std::abs(a * x[k] + b * y[k] + c * z[k] + d) < t) & (std::abs(a * nx[k] + b * ny[k] + c * nz[k]) > cosMax);
  return count;
}

std::vector<int> within(const Candidate& p, const Soa& s, const Reach& reach) {
  const Eigen::Vector3f n = p.n.cast<float>();
  const auto d = static_cast<float>(p.d), t = static_cast<float>(reach.threshold);
  const auto cosMax = static_cast<float>(reach.cosMax);
  const bool normals = !s.nx.empty();
  std::vector<int> in;
  for (int k = 0; k < s.size(); ++k)
    if (std::abs(n.x() * s.x[k] + n.y() * s.y[k] + n.z() * s.z[k] + d) < t &&
        (!normals || std::abs(n.x() * s.nx[k] + n.y() * s.ny[k] + n.z() * s.nz[k]) > cosMax))
      in.push_back(k);
  return in;
}

void addLocalNormals(Soa& s, double cell) {
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x() & 0x1fffff) << 42) | (static_cast<std::int64_t>(c.y() & 0x1fffff) << 21) |
           static_cast<std::int64_t>(c.z() & 0x1fffff);
  };
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    int count = 0;
    Eigen::Vector3f normal = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  };
  std::unordered_map<std::int64_t, int> cellOf;
  std::vector<Cell> cells;
  std::vector<int> cellOfPoint(static_cast<std::size_t>(s.size()));
  const auto inv = static_cast<float>(1.0 / cell);
  for (int k = 0; k < s.size(); ++k) {
    const Eigen::Vector3f p = s.point(k);
    const Eigen::Vector3i c((p * inv).array().floor().cast<int>());
    const auto [it, added] = cellOf.emplace(key(c), static_cast<int>(cells.size()));
    if (added) cells.emplace_back();
    Cell& into = cells[static_cast<std::size_t>(it->second)];
    const Eigen::Vector3d q = p.cast<double>();
    into.sum += q, into.outer += q * q.transpose(), ++into.count;
    cellOfPoint[static_cast<std::size_t>(k)] = it->second;
  }
  for (Cell& c : cells) {
    if (c.count < 6) continue;
    const Eigen::Vector3d mean = c.sum / c.count;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c.outer / c.count - mean * mean.transpose());
    c.normal = eig.eigenvectors().col(0).normalized().cast<float>();
  }
  s.nx.resize(s.x.size()), s.ny.resize(s.x.size()), s.nz.resize(s.x.size());
  for (int k = 0; k < s.size(); ++k) {
    const Eigen::Vector3f& n = cells[static_cast<std::size_t>(cellOfPoint[static_cast<std::size_t>(k)])].normal;
    s.nx[k] = n.x(), s.ny[k] = n.y(), s.nz[k] = n.z();
  }
}

Soa outside(const Candidate& p, const Soa& s, double threshold) {
  const Eigen::Vector3f n = p.n.cast<float>();
  const auto d = static_cast<float>(p.d), t = static_cast<float>(threshold);
  Soa rest;
  rest.reserve(s.size());
  for (int k = 0; k < s.size(); ++k)
    if (!(std::abs(n.x() * s.x[k] + n.y() * s.y[k] + n.z() * s.z[k] + d) < t)) rest.pushFrom(s, k);
  return rest;
}

Candidate fitPlane(const Soa& s, const std::vector<int>& which) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k : which) mean += s.point(k).cast<double>();
  mean /= static_cast<double>(which.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int k : which) {
    const Eigen::Vector3d q = s.point(k).cast<double>() - mean;
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  Candidate p;
  p.n = eig.eigenvectors().col(0).normalized();  // smallest eigenvalue first
  p.d = -p.n.dot(mean);
  return p;
}

void orient(Candidate& p) {
  const bool flip = p.d < -1e-12 || (std::abs(p.d) <= 1e-12 && p.n.y() < 0);
  if (flip) p.n = -p.n, p.d = -p.d;
}

std::vector<Candidate> refineJointly(const Soa& all, const std::vector<Candidate>& planes, const Reach& reach,
                                     int minInliers) {
  const int count = static_cast<int>(planes.size());
  if (count < 2) return planes;
  std::vector<Candidate> current = planes;
  const auto t = static_cast<float>(reach.threshold);
  for (int round = 0; round < 2; ++round) {
    // Which points each plane reaches, and the box of them (widened by the threshold).
    std::vector<std::vector<char>> near(static_cast<std::size_t>(count));
    std::vector<Eigen::AlignedBox3f> box(static_cast<std::size_t>(count));
    std::vector<int> reached(static_cast<std::size_t>(count), 0);
    for (int p = 0; p < count; ++p) {
      const Eigen::Vector3f n = current[p].n.cast<float>();
      const auto d = static_cast<float>(current[p].d);
      std::vector<char>& mark = near[p];
      mark.resize(static_cast<std::size_t>(all.size()));
      for (int k = 0; k < all.size(); ++k) {
        mark[k] = std::abs(n.x() * all.x[k] + n.y() * all.y[k] + n.z() * all.z[k] + d) < t;
        if (mark[k]) box[p].extend(all.point(k)), ++reached[p];
      }
      if (!box[p].isEmpty()) box[p].min().array() -= t, box[p].max().array() += t;
    }
    std::vector<Candidate> next = current;
    for (int p = 0; p < count; ++p) {
      std::vector<int> clean, every;
      for (int k : within(current[p], all, reach)) {
        every.push_back(k);
        bool shared = false;
        for (int q = 0; q < count && !shared; ++q) shared = q != p && near[q][k] && box[q].contains(all.point(k));
        if (!shared) clean.push_back(k);
      }
      const auto enough = static_cast<std::size_t>(std::max(minInliers, reached[p] / 2));
      const std::vector<int>& use = clean.size() >= std::max<std::size_t>(3, enough) ? clean : every;
      if (use.size() < 3) continue;
      next[p] = fitPlane(all, use);
      orient(next[p]);
    }
    current = next;
  }
  return current;
}

// Points in the same or in touching cells of a regionGap grid are joined, so parts closer
// than the gap always join and parts more than 2√3 gaps apart never do.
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

}  // namespace vigil::planes::detail
