#pragma once
// The plane extraction's inner pieces (private to engine/planes): points as plain arrays so
// the inlier counts vectorise, least-squares fits, the joint refit near corners, regions.

#include <Eigen/Core>
#include <vector>

#include "vigil/planes/plane_extraction.h"

namespace vigil::planes::detail {

struct Candidate {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double d = 0;
};

// Points as three coordinate arrays, each with its index in the input cloud and, when the
// local normals are used, its local normal (NaN where its cell has none).
struct Soa {
  std::vector<float> x, y, z;
  std::vector<float> nx, ny, nz;  // empty without local normals
  std::vector<int> index;
  int size() const { return static_cast<int>(index.size()); }
  void reserve(int n) { x.reserve(n), y.reserve(n), z.reserve(n), index.reserve(n); }
  void push(float px, float py, float pz, int i) { x.push_back(px), y.push_back(py), z.push_back(pz), index.push_back(i); }
  void pushFrom(const Soa& o, int k) {
    push(o.x[k], o.y[k], o.z[k], o.index[k]);
    if (!o.nx.empty()) nx.push_back(o.nx[k]), ny.push_back(o.ny[k]), nz.push_back(o.nz[k]);
  }
  Eigen::Vector3f point(int k) const { return {x[k], y[k], z[k]}; }
};

// What counts as a plane's point: within `threshold` of it and, with local normals, a local
// normal within acos(cosMax) of the plane's (either sign).
struct Reach {
  double threshold = 0.02;
  double cosMax = 0.0;  // used only when the points carry normals
};

int countWithin(const Candidate& p, const Soa& s, const Reach& reach);
// Positions (into s) of the points within reach.
std::vector<int> within(const Candidate& p, const Soa& s, const Reach& reach);
// Local normals of the points (PCA of the points sharing a cell of `cell` metres; NaN for
// cells of fewer than 6 points), stored into s.
void addLocalNormals(Soa& s, double cell);
// The points farther than the threshold.
Soa outside(const Candidate& p, const Soa& s, double threshold);
// Least squares (PCA) through the points s[k] for k in `which` (at least 3).
Candidate fitPlane(const Soa& s, const std::vector<int>& which);

// Running sums for a least-squares plane, about a reference point (for precision).
struct PlaneSums {
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  double sx = 0, sy = 0, sz = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  int count = 0;
  void add(float px, float py, float pz) {
    const double x = px - ref.x(), y = py - ref.y(), z = pz - ref.z();
    sx += x, sy += y, sz += z, xx += x * x, xy += x * y, xz += x * z, yy += y * y, yz += y * z, zz += z * z;
    ++count;
  }
  void add(const PlaneSums& o) {  // o about the same reference
    sx += o.sx, sy += o.sy, sz += o.sz, xx += o.xx, xy += o.xy, xz += o.xz, yy += o.yy, yz += o.yz, zz += o.zz;
    count += o.count;
  }
  Candidate plane() const;  // needs count >= 3
};
// In one pass: the least-squares plane of the points within reach of p, and their count.
Candidate fitWithin(const Candidate& p, const Soa& s, const Reach& reach, int* count);
// Towards the sensor: the origin on the positive side (d > 0); through the origin, b >= 0.
void orient(Candidate& p);

// Each plane refitted on its points within the threshold that are not also within the
// threshold of another plane near that plane's points (the strip along a corner), twice.
// A plane left with fewer than max(minInliers, half its points) keeps all of them (two
// parallel planes closer than twice the threshold share everything).
std::vector<Candidate> refineJointly(const Soa& all, const std::vector<Candidate>& planes, const Reach& reach,
                                     int minInliers);

// The connected parts of the points `members` (indices into points) on a regionGap grid;
// regionLabels[member] = its region's index in plane.regions (-1: a fragment).
void splitRegions(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& members, double gap,
                  int minRegion, Plane& plane, std::vector<int>& regionLabels);

}  // namespace vigil::planes::detail
