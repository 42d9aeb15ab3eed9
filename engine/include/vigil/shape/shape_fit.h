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
//
// Pixels in one light's attached shadow (completed by the solver) enter d as a bound: 0 for a
// template whose normal there faces away from the dark light (it predicts the shadow), else
// the template's distance to the shadow's terminator normal. With two lights the templates
// are turned by the item's tilt about its axis (ShapeFit::tiltDeg): an item held against a
// torso or lying on a slope does not face the camera.

#include <map>
#include <string>
#include <vector>

#include "vigil/photometric/normal_map.h"
#include "vigil/shape/item_region.h"

namespace vigil {

enum class ShapeKind { HalfCylinder, Prism, Cuboid };
const char* toString(ShapeKind kind);  // "half-cylinder", "prism", "cuboid"

// The template's normal at cross position t as the given lights see it: full 3D (nx, ny, nz)
// when full3d, else the normalised (nx, 0, nz).
cv::Vec3d templateNormal(ShapeKind kind, double t, double axisAngleDeg, bool full3d);

// The normals' profile across the item (the thesis's figures): the item's valid pixels binned
// by their position t across the axis, each bin's N_x and N_z the median over its pixels (so
// along the axis, robust to specks and highlights), with the three templates at the same t.
// Only bins holding pixels are listed; all vectors have the same length.
struct CrossProfile {
  static constexpr int kBins = 20;       // over t ∈ [-1, 1]
  std::vector<double> offset;            // bin centre t (−1 … +1, image right of the axis > 0)
  std::vector<double> measuredNx, measuredNz;
  std::vector<int> samples;              // pixels per bin
  std::map<ShapeKind, std::vector<double>> templateNx, templateNz;
  bool empty() const { return offset.empty(); }
};

struct ShapeFit {
  std::map<ShapeKind, double> distances;  // thesis d per template
  ShapeKind best = ShapeKind::Cuboid;
  double margin = 0.0;      // (second best − best) / second best, in [0, 1]
  // Least-squares scale k of the half-cylinder's across-axis slope that fits the measured
  // one (1: a round cylinder, 0: flat), and its residual.
  double curvature = 0.0;
  double curvatureResidual = 0.0;
  int samples = 0;          // valid item pixels used (measured and completed)
  double validFraction = 0.0;  // of the item's pixels: measured normals
  // Of the item's pixels: attached-shadow completions (NormalMap::completed), lit by one light
  // only. Their normal is a bound (at least 90° from the dark light), so a template pays
  // there only as far as it would have the dark light reach the pixel: shadows then count as
  // the curvature they are, not as missing pixels.
  double completedFraction = 0.0;
  double coveredFraction() const { return validFraction + completedFraction; }
  // Two lights: the item's tilt about its axis (degrees, towards +x in the x–z plane), from
  // the normals at mirrored positions across it; the templates are compared turned by it.
  double tiltDeg = 0.0;
  // The thesis d per template facing the camera (no tilt); equals distances when tiltDeg is 0.
  std::map<ShapeKind, double> untiltedDistances;
  double observability = 0.0;  // |c_x| = |cos(axis angle)| for two lights, 1 with 3+ lights
  CrossProfile profile;
};

ShapeFit fitShapes(const NormalMap& normals, const ItemRegion& item);

}  // namespace vigil
