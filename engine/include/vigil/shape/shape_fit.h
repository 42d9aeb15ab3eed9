#pragma once
// The thesis's shape templates (half-cylinder, prism of two 45° facets, cuboid with a flat
// top) generated at the item's measured axis and width, compared with the measured normals by
// the thesis's distance d = mean √((N_x^T − N_x)² + (N_z^T − N_z)²) over the item's valid
// samples; plus a least-squares curvature fit across the axis.
//
// Across the axis (unit cross direction c in the image plane, Vigil frame) at normalised
// position t ∈ [-1, 1], a template's 3D normal is N = sin φ(t) c + cos φ(t) z with
// sin φ = t (half-cylinder), ±sin 45° (prism), 0 (cuboid). Two horizontal lights see the
// normalised x–z projection (sin φ c_x, cos φ): when the axis lies along x (c_x → 0) every
// template looks flat, which is why the verdict checks the orientation.

#include <map>
#include <string>

#include "vigil/photometric/normal_map.h"
#include "vigil/shape/item_region.h"

namespace vigil {

enum class ShapeKind { HalfCylinder, Prism, Cuboid };
const char* toString(ShapeKind kind);  // "half-cylinder", "prism", "cuboid"

// The template's normal at cross position t as the given lights see it: full 3D (nx, ny, nz)
// when full3d, else the normalised (nx, 0, nz).
cv::Vec3d templateNormal(ShapeKind kind, double t, double axisAngleDeg, bool full3d);

struct ShapeFit {
  std::map<ShapeKind, double> distances;  // thesis d per template
  ShapeKind best = ShapeKind::Cuboid;
  double margin = 0.0;      // (second best − best) / second best, in [0, 1]
  // Least-squares scale k of the half-cylinder's across-axis slope that fits the measured
  // one (1: a round cylinder, 0: flat), and its residual.
  double curvature = 0.0;
  double curvatureResidual = 0.0;
  int samples = 0;          // valid item pixels used
  double validFraction = 0.0;  // of the item's pixels
  double observability = 0.0;  // |c_x| = |cos(axis angle)| for two lights, 1 with 3+ lights
};

ShapeFit fitShapes(const NormalMap& normals, const ItemRegion& item);

}  // namespace vigil
