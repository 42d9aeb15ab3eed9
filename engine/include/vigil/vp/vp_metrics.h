#pragma once
// Scores of a VP detection against ground truth (SPEC.md, data/README.md).
//  - thesisRatio: |e − g| / |e − c| (thesis l.4800-4870), hit when ≤ t. Points at infinity
//    by the limit: both at infinity → sine of the angle between the directions; one at
//    infinity and the other finite → the limit of the ratio (1 when e is at infinity,
//    +∞ when only g is).
//  - angularErrorDeg: the angle between the 3D directions K⁻¹e and K⁻¹g (sign-free), for
//    cameras with known intrinsics (the simulated station).
//  - horizonError: the horizon through the two strongest non-vertical detections (list
//    order, label ≠ vertical), max vertical distance to the ground-truth horizon at x = 0
//    and x = W over the image height. With one non-vertical detection the horizon is taken
//    through it, orthogonal to the direction of the vertical VP (or level with none);
//    with none, nullopt (a failure in the AUC).
#include <optional>
#include <vector>

#include "vigil/core/vanishing_point.h"

namespace vigil {

double thesisRatio(const VanishingPoint& estimate, const VanishingPoint& truth, double cx, double cy);

double angularErrorDeg(const VanishingPoint& a, const VanishingPoint& b, double focal, double cx,
                       double cy);

std::optional<double> horizonError(const std::vector<VanishingPoint>& detections, double gtY0,
                                   double gtYW, int width, int height);

// The horizon horizonError() scores, as a line a·x + b·y + c = 0 (pixels, (a, b) unit,
// b ≥ 0), with `twoVps` telling whether it runs through two detections or one; nullopt as
// above.
std::optional<Eigen::Vector3d> horizonThroughVps(const std::vector<VanishingPoint>& detections,
                                                 int width, int height, bool* twoVps = nullptr);

// The error of a horizon line as horizonError() defines it; nullopt for a line that is
// vertical in the image or not finite.
std::optional<double> horizonLineError(const Eigen::Vector3d& line, double gtY0, double gtYW,
                                       int width, int height);

// Area under the cumulative curve of the errors up to `limit`, over `limit` (0..1); failed
// images (nullopt) count as errors above the limit.
double horizonAuc(const std::vector<std::optional<double>>& errors, double limit = 0.25);

// The p-th percentile (0..100) by linear interpolation; 0 for an empty list.
double percentile(std::vector<double> values, double p);

}  // namespace vigil
