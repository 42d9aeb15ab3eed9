#pragma once
// Radial lens distortion k1 from the straightness of long lines (SPEC.md "Multi-frame
// enhancement": "k1 ... estimated from the straightness of long lines"; the plumb-line idea
// of Brown 1971 and Devernay & Faugeras 2001).
//
// Model, as undistortRadial (vigil/enhance/multi_frame.h) removes it: x_d = x_u (1 + k1 r_u²),
// pixels centred on the image centre, r normalised by the half diagonal.
//
// LSD segments of the distorted image are linked into edge chains (ends that continue each
// other within a few degrees and pixels, mutual best links only, so chains never branch);
// each chain is traced to sub-pixel edge points (traceEdge, which follows the curve rather
// than the chord). For a candidate k1 every point is undistorted and each chain scored by
// the mean square distance ms of its points from their total-least-squares line; the cost
// Σ n · log(1 + ms / σ²) (σ = 0.5 px) lets chains that are curved in the world (people,
// cables) cost about the same for every k1 instead of pulling it. A 1D grid over the
// admissible range, then golden-section refinement around the best node.

#include <opencv2/core.hpp>

namespace vigil {

struct RadialEstimate {
  double k1 = 0.0;
  int chains = 0;          // edge chains used
  int points = 0;          // their sub-pixel edge points
  double rmsBefore = 0.0;  // px, median over the chains of the rms distance from a line, k1 = 0
  double rmsAfter = 0.0;   // px, the same after removing k1
};

// Search range: k1 in [kMinK1, kMaxK1]. Below about −0.148 the model x_u → x_d folds over
// inside the image's corners (no undistorted point for the corner), so it is the limit.
constexpr double kMinK1 = -0.14;
constexpr double kMaxK1 = 0.4;

// Any depth, grey or colour. Throws InputError for an empty image or one smaller than 64×64,
// and for an image with too few long edge chains to tell (fewer than 8, or less than a
// tenth of the image diagonal in all), and when the edges do not constrain k1 (the fit
// hardly changes when k1 moves by 0.02, as on a dark frame): no estimate rather than a guess.
RadialEstimate estimateRadialK1(const cv::Mat& image);

// The inverse of the model: the undistorted position (pixels) of the distorted pixel
// (x, y), in place; false (x, y unchanged) where the model has no inverse for this k1.
bool undistortPoint(double k1, double cx, double cy, double norm, double& x, double& y);

// The forward model on an image: the distorted view of an undistorted image (bilinear),
// what a lens with this k1 would show. Used to test the estimate on renders.
cv::Mat distortRadial(const cv::Mat& image, double k1);

}  // namespace vigil
