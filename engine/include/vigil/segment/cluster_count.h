#pragma once
// Choosing the number of FCM clusters automatically (the thesis left it as future work; it
// found 5-6 best on 15 of 18 scenes by eye). Every count c in [minClusters, maxClusters]
// (and one probe at maxClusters + 1) is clustered on the same colour histogram and scored by
// the Xie-Beni index
//   XB(c) = J_m / (n * min_{i != j} |v_i - v_j|^2)      (n = number of pixels)
// i.e. compactness over separation (Xie & Beni 1991, generalised to the fuzzifier m, with
// pixel counts as weights). Plain "lowest XB" is known to favour too few clusters when one
// pair of colours is much farther apart than the rest; what XB shows sharply is
// over-splitting: once c exceeds the number of colour populations, one population is cut in
// two, the closest centres come within the noise and XB jumps by an order of magnitude.
// The rule (ValidityIndex::XieBeniJump, the default):
//   - a count with XB = 0 (every colour on a centre) wins, the smallest such;
//   - else the c with the largest jump XB(c + 1) / XB(c), when that jump is >= 3;
//   - else (no over-splitting visible, e.g. smooth shading) the lowest XB.
// ValidityIndex::XieBeni is the plain lowest XB. Ties go to the smaller count. Each count
// keeps the best (lowest J_m) of `restarts` seeded starts. The partition coefficient
// PC = sum_k sum_i u_ik^2 / n is reported alongside, for information.
// Speed: the search runs on a coarser histogram (searchBits, 5 = bins of 8 levels); the
// chosen count is then refined on the fcm.histogramBits histogram (6 by default) starting
// from the search's centres, and that refinement is the returned FcmResult.
// The range is clamped to the image's distinct colours; a single-colour image gives 1.

#include <vector>

#include "vigil/core/progress.h"
#include "vigil/segment/fuzzy_cmeans.h"

namespace vigil::segment {

enum class ValidityIndex { XieBeniJump, XieBeni };

struct AutoClusterOptions {
  ValidityIndex index = ValidityIndex::XieBeniJump;
  double minJump = 3.0;  // smallest XB(c + 1) / XB(c) taken as over-splitting
  int minClusters = 2;
  int maxClusters = 10;
  int restarts = 2;     // seeded starts per count (seed, seed + 1, ...)
  int searchBits = 5;   // histogram bits of the search (4..7)
  FcmOptions fcm;       // m, eps, seed, bits, memberships of the final run; clusters ignored
  void check() const;   // InputError unless 1 <= min <= max <= 255, restarts >= 1
};

struct ClusterCandidate {
  int clusters = 0;
  double xieBeni = 0.0;               // finite; 1e300 when two centres coincide
  double partitionCoefficient = 0.0;
  double jump = 0.0;                  // XB(c + 1) / XB(c) (finite; 0 when unknown)
  double objective = 0.0;
  int iterations = 0;
};

struct AutoClusterResult {
  int clusters = 0;                       // the chosen count
  std::vector<ClusterCandidate> candidates;
  FcmResult fcm;                          // the full result at the chosen count
};

AutoClusterResult fuzzyCMeansAuto(const cv::Mat& image, const AutoClusterOptions& options,
                                  Progress& progress = Progress::none());

// Xie-Beni index and partition coefficient of centres on a histogram (weighted).
ClusterCandidate scoreClustering(const ColourHistogram& histogram,
                                 const std::vector<cv::Vec3d>& centres, double m);

}  // namespace vigil::segment
