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

Candidate PlaneSums::plane() const {
  const Eigen::Vector3d mean = Eigen::Vector3d(sx, sy, sz) / count;
  Eigen::Matrix3d outer;
  outer << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(outer / count - mean * mean.transpose());
  Candidate p;
  p.n = eig.eigenvectors().col(0).normalized();
  p.d = -p.n.dot(mean + ref);
  return p;
}

Candidate fitWithin(const Candidate& p, const Soa& s, const Reach& reach, int* count) {
  PlaneSums sums;
  sums.ref = -p.d * p.n;
  const Eigen::Vector3f n = p.n.cast<float>();
  const auto d = static_cast<float>(p.d), t = static_cast<float>(reach.threshold);
  const auto cosMax = static_cast<float>(reach.cosMax);
  const bool normals = !s.nx.empty();
  for (int k = 0; k < s.size(); ++k)
    if (std::abs(n.x() * s.x[k] + n.y() * s.y[k] + n.z() * s.z[k] + d) < t &&
        (!normals || std::abs(n.x() * s.nx[k] + n.y() * s.ny[k] + n.z() * s.nz[k]) > cosMax))
      sums.add(s.x[k], s.y[k], s.z[k]);
  *count = sums.count;
  return sums.count >= 3 ? sums.plane() : p;
}

void orient(Candidate& p) {
  const bool flip = p.d < -1e-12 || (std::abs(p.d) <= 1e-12 && p.n.y() < 0);
  if (flip) p.n = -p.n, p.d = -p.d;
}

std::vector<Candidate> refineJointly(const Soa& all, const std::vector<Candidate>& planes, const Reach& reach,
                                     int minInliers) {
  const int count = static_cast<int>(planes.size());
  if (count < 2 || count > 64) return planes;
  std::vector<Candidate> current = planes;
  const auto t = static_cast<float>(reach.threshold);
  const auto cosMax = static_cast<float>(reach.cosMax);
  const bool normals = !all.nx.empty();
  std::vector<std::uint64_t> near(static_cast<std::size_t>(all.size()));  // bit p: within t of plane p
  std::vector<std::uint64_t> reached(static_cast<std::size_t>(all.size()));  // bit p: within reach of p
  for (int round = 0; round < 2; ++round) {
    std::vector<Eigen::Vector3f> n(static_cast<std::size_t>(count));
    std::vector<float> d(static_cast<std::size_t>(count));
    for (int p = 0; p < count; ++p) n[p] = current[p].n.cast<float>(), d[p] = static_cast<float>(current[p].d);
    // Which points each plane reaches, and the box of them (widened by the threshold).
    std::vector<Eigen::AlignedBox3f> box(static_cast<std::size_t>(count));
    std::vector<int> reachedCount(static_cast<std::size_t>(count), 0);
    for (int k = 0; k < all.size(); ++k) {
      std::uint64_t mask = 0, hits = 0;
      const Eigen::Vector3f q = all.point(k);
      for (int p = 0; p < count; ++p) {
        if (!(std::abs(n[p].dot(q) + d[p]) < t)) continue;
        mask |= std::uint64_t{1} << p;
        box[p].extend(q);
        if (!normals || std::abs(n[p].x() * all.nx[k] + n[p].y() * all.ny[k] + n[p].z() * all.nz[k]) > cosMax)
          hits |= std::uint64_t{1} << p, ++reachedCount[p];
      }
      near[k] = mask, reached[k] = hits;
    }
    for (Eigen::AlignedBox3f& b : box)
      if (!b.isEmpty()) b.min().array() -= t, b.max().array() += t;
    std::vector<PlaneSums> clean(static_cast<std::size_t>(count)), shared(static_cast<std::size_t>(count));
    for (int p = 0; p < count; ++p) clean[p].ref = shared[p].ref = -current[p].d * current[p].n;
    for (int k = 0; k < all.size(); ++k) {
      if (!reached[k]) continue;
      const Eigen::Vector3f q = all.point(k);
      // Planes whose box holds the point among those it lies near: more than one = shared.
      std::uint64_t boxed = 0;
      for (int p = 0; p < count; ++p)
        if ((near[k] >> p & 1) && box[p].contains(q)) boxed |= std::uint64_t{1} << p;
      for (int p = 0; p < count; ++p) {
        if (!(reached[k] >> p & 1)) continue;
        PlaneSums& into = (boxed & ~(std::uint64_t{1} << p)) == 0 ? clean[p] : shared[p];
        into.add(q.x(), q.y(), q.z());
      }
    }
    for (int p = 0; p < count; ++p) {
      const int enough = std::max({3, minInliers, reachedCount[p] / 2});
      PlaneSums use = clean[p];
      if (use.count < enough) use.add(shared[p]);
      if (use.count < 3) continue;
      current[p] = use.plane();
      orient(current[p]);
    }
  }
  return current;
}

// Points in the same or in touching cells of a regionGap grid are joined, so parts closer
// than the gap always join and parts more than 2√3 gaps apart never do.
void splitRegions(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& members, double gap,
                  int minRegion, Plane& plane, std::vector<int>& regionLabels) {
  std::unordered_map<std::int64_t, int> cellOf;  // cell key -> cell index
  std::vector<Eigen::Vector3i> cells;
  std::vector<int> cellOfPoint(members.size());
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x() & 0x1fffff) << 42) | (static_cast<std::int64_t>(c.y() & 0x1fffff) << 21) |
           static_cast<std::int64_t>(c.z() & 0x1fffff);
  };
  cellOf.reserve(members.size() / 8 + 16);
  std::int64_t lastKey = -1;
  int lastCell = -1;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const Eigen::Vector3f& p = points[members[k]];
    const Eigen::Vector3i c((p / static_cast<float>(gap)).array().floor().cast<int>());
    const std::int64_t cellKey = key(c);
    if (cellKey != lastKey) {  // neighbours in a depth image mostly share a cell
      const auto [it, added] = cellOf.emplace(cellKey, static_cast<int>(cells.size()));
      if (added) cells.push_back(c);
      lastKey = cellKey, lastCell = it->second;
    }
    cellOfPoint[k] = lastCell;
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
  std::vector<int> regionOfRoot(cells.size(), -1);
  std::vector<PlaneRegion> regions;
  for (std::size_t k = 0; k < members.size(); ++k) {
    int& index = regionOfRoot[static_cast<std::size_t>(find(cellOfPoint[k]))];
    if (index < 0) index = static_cast<int>(regions.size()), regions.emplace_back();
    PlaneRegion& r = regions[static_cast<std::size_t>(index)];
    const Eigen::Vector3d p = points[members[k]].cast<double>();
    if (r.inliers == 0) r.min = r.max = p;
    r.min = r.min.cwiseMin(p), r.max = r.max.cwiseMax(p);
    r.centre += p;
    ++r.inliers;
  }
  std::vector<int> listed;  // indices into regions of the ones listed
  for (std::size_t i = 0; i < regions.size(); ++i) {
    PlaneRegion& r = regions[i];
    r.centre /= r.inliers;
    if (r.inliers >= minRegion) listed.push_back(static_cast<int>(i));
    else plane.fragmentPoints += r.inliers;
  }
  std::sort(listed.begin(), listed.end(), [&](int i, int j) {
    const PlaneRegion &a = regions[static_cast<std::size_t>(i)], &b = regions[static_cast<std::size_t>(j)];
    if (a.inliers != b.inliers) return a.inliers > b.inliers;
    return std::lexicographical_compare(a.centre.data(), a.centre.data() + 3, b.centre.data(), b.centre.data() + 3);
  });
  std::vector<int> rank(regions.size(), -1);
  for (std::size_t k = 0; k < listed.size(); ++k) {
    rank[static_cast<std::size_t>(listed[k])] = static_cast<int>(k);
    plane.regions.push_back(regions[static_cast<std::size_t>(listed[k])]);
  }
  for (std::size_t k = 0; k < members.size(); ++k)
    regionLabels[static_cast<std::size_t>(members[k])] =
        rank[static_cast<std::size_t>(regionOfRoot[static_cast<std::size_t>(find(cellOfPoint[k]))])];
}

}  // namespace vigil::planes::detail
