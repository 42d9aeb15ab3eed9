#pragma once
// Fuzzy C-means in RGB (SPEC.md "Segmentation", thesis l.5300-5340). Minimises
//   J_m = sum_k sum_i u_ik^m |x_k - v_i|^2,  sum_i u_ik = 1,  m > 1 (2 by default),
// alternating u_ik = 1 / sum_j (d_ik / d_jk)^(2/(m-1)) and v_i = sum_k u_ik^m x_k /
// sum_k u_ik^m, and stops when max_i |v_i(t) - v_i(t-1)| / |v_i(t)| < eps (|v_i(t)| is
// floored at 1 grey level so a black centre cannot divide by zero) or after maxIterations.
//
// It runs on the colour histogram (colour_histogram.h), every bin a point x_k weighted by
// its pixel count w_k: J_m = sum_k w_k sum_i u_ik^m |x_k - v_i|^2. With exact colours this
// is the per-pixel problem itself; with 6-bit bins (4 levels wide) the centres differ from
// per-pixel FCM by a few hundredths of a level (tests/auto/engine/segment checks < 1).
//
// Deterministic: the initial centres come from seeded greedy k-means++ on the histogram
// (std::mt19937 with `seed`), so the same image, options and seed give the same result.
// A point on a centre (d = 0) belongs to it fully (shared equally between coincident
// centres). Clusters are returned largest first (by pixels whose hard label they are).

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "vigil/core/progress.h"
#include "vigil/segment/colour_histogram.h"

namespace vigil::segment {

struct FcmOptions {
  int clusters = 6;            // c >= 1; 1 gives the mean colour
  double m = 2.0;              // fuzzifier, > 1
  double eps = 1e-4;           // relative centre change that stops the iterations, > 0
  int maxIterations = 300;
  std::uint32_t seed = 1;
  int histogramBits = 6;       // 4..7, see colour_histogram.h
  bool memberships = false;    // also return per-pixel memberships (c CV_32F images)
  // When not empty: start from these centres (BGR) instead of k-means++ (size = clusters).
  std::vector<cv::Vec3d> initialCentres;

  // Throws InputError on a value outside the ranges above.
  void check() const;
};

struct FcmResult {
  std::vector<cv::Vec3d> centres;          // BGR, largest cluster first
  std::vector<double> share;               // fraction of pixels labelled with each cluster
  std::vector<cv::Vec3d> initialCentres;   // where the iterations started (same order)
  cv::Mat labels;                          // CV_8U hard labels (nearest centre = max u)
  std::vector<cv::Mat> memberships;        // CV_32F u_i per pixel, when asked for
  int iterations = 0;
  bool converged = false;
  double objective = 0.0;                  // J_m at the final centres (optimal u)
  int histogramPoints = 0;                 // weighted points clustered
  bool exactColours = false;               // histogram held the exact distinct colours
};

// FCM of an 8-bit image (BGR, BGRA or grey). InputError: empty image, not 8-bit, bad
// options, or more clusters than the image has distinct colours.
FcmResult fuzzyCMeans(const cv::Mat& image, const FcmOptions& options,
                      Progress& progress = Progress::none());

// The same on an already built histogram (no labels or memberships: no image). Used by the
// automatic cluster count to cluster one histogram many times.
FcmResult fuzzyCMeansHistogram(const ColourHistogram& histogram, const FcmOptions& options);

// Number of distinct colours of an image (exact).
int distinctColours(const cv::Mat& image);

}  // namespace vigil::segment
