#pragma once
// 3D planes of a point cloud (SPEC.md "3D planes", thesis chapter 5): sequential RANSAC.
// Fit a plane ax + by + cz + d = 0 (unit normal) to the remaining points, keep the points
// within `threshold` metres of it as that plane's inliers, remove them and repeat, until
// `maxPlanes` planes are found or the best plane has fewer than `minInliers` points. Each
// plane is refitted by least squares (PCA) on its inliers before they are taken. Seeded
// and deterministic.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "vigil/core/progress.h"

namespace vigil::planes {

struct PlaneOptions {
  double threshold = 0.02;   // metres: |ax + by + cz + d| below this is an inlier
  int maxPlanes = 8;
  int minInliers = 50;       // a plane with fewer inliers ends the search
  int maxIterations = 2000;  // RANSAC samples per plane at most (fewer once 99 % sure)
  std::uint32_t seed = 1;
  // Coplanar but disjoint parts of a plane (two table tops at one height) are told apart:
  // inliers linked by steps shorter than `regionGap` metres form one region (steps longer
  // than 2√3 gaps never link).
  double regionGap = 0.1;
  // After the search, refit each plane without the points it shares with a neighbouring
  // plane near a corner (they tilt the least-squares fit towards that plane). Off: each plane
  // keeps its own inliers' fit, as PCL's SACSegmentation does (for comparison).
  bool refitCorners = true;
  // Local normals (PCA of the points in cubes of normalCell metres; 0 = not used): a point
  // counts for a plane only when its local normal lies within normalAngleDeg of the
  // plane's, so a slice through a box's sides is no plane and a corner's other face does
  // not pull the fit (PCL's normal-plane model). The cubes must be large against the noise
  // (a quantised far depth map has no useful normals at a few centimetres).
  double normalCell = 0.0;
  // A plane found parallel (within 1°) to an earlier one at its offset (within the threshold)
  // is a layer of it (a quantised depth map's steps): its points go to the earlier plane,
  // refitted on all of them. Off: every layer is a plane of its own, as PCL finds them.
  bool mergeLayers = true;
  double normalAngleDeg = 10.0;
  // Throws InputError naming the bad value.
  void check() const;
};

// A connected part of a plane's inliers.
struct PlaneRegion {
  int inliers = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mean of its points
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // bounding box
};

struct Plane {
  // Unit normal (a, b, c), oriented towards the sensor (the origin lies on its positive
  // side; for a plane through the origin, b >= 0).
  double a = 0, b = 0, c = 0, d = 0;
  int inliers = 0;
  // Largest first; parts of fewer than max(3, minInliers / 10) points are not listed
  // (`fragmentPoints` counts them).
  std::vector<PlaneRegion> regions;
  int fragmentPoints = 0;
};

struct PlaneResult {
  std::vector<Plane> planes;  // in the order found (largest first, as RANSAC takes them)
  std::vector<int> labels;    // per input point: its plane's index, or -1
  std::vector<int> regionLabels;  // per input point: its region's index in its plane, or -1
};

// The outline of a plane's region: the convex hull of its points, on the plane (metres, the
// cloud's frame), counter-clockwise seen from the side the normal points to.
struct RegionOutline {
  int plane = -1, region = -1;
  std::vector<Eigen::Vector3d> corners;
};
std::vector<RegionOutline> regionOutlines(const std::vector<Eigen::Vector3f>& points, const PlaneResult& result);

// Non-finite points are never inliers (label -1). Throws InputError for bad options or
// fewer than 3 finite points.
PlaneResult extractPlanes(const std::vector<Eigen::Vector3f>& points, const PlaneOptions& options,
                          Progress& progress = Progress::none());

}  // namespace vigil::planes
