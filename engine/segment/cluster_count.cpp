#include "vigil/segment/cluster_count.h"

#include <algorithm>
#include <limits>
#include <cmath>

#include "fcm_kernel.h"
#include "vigil/core/error.h"

namespace vigil::segment {

namespace {
constexpr double kCoincident = 1e300;  // XB when two centres coincide (no separation)
}

void AutoClusterOptions::check() const {
  checkInput(minClusters >= 1 && minClusters <= maxClusters && maxClusters <= 255,
             "the cluster range must satisfy 1 <= min <= max <= 255, got " +
                 std::to_string(minClusters) + ".." + std::to_string(maxClusters));
  checkInput(restarts >= 1 && restarts <= 100, "restarts must lie in 1..100");
  checkInput(searchBits >= 4 && searchBits <= 7, "search histogram bits must lie in 4..7");
  checkInput(std::isfinite(minJump) && minJump > 1.0, "minJump must be > 1");
  FcmOptions f = fcm;
  f.clusters = 1;
  f.initialCentres.clear();
  f.check();
}

ClusterCandidate scoreClustering(const ColourHistogram& histogram,
                                 const std::vector<cv::Vec3d>& centres, double m) {
  checkInput(!centres.empty() && centres.size() <= 255,
             "scoring needs 1..255 centres, got " + std::to_string(centres.size()));
  for (const cv::Vec3d& c : centres)
    checkInput(std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]), "a centre is not finite");
  checkInput(std::isfinite(m) && m > 1.0 && m <= 50.0,
             "the fuzzifier m must be > 1 (and at most 50), got " + std::to_string(m));
  checkInput(histogram.totalWeight > 0.0, "scoring needs a histogram with some weight");
  const detail::Points points(histogram);
  detail::Accumulator acc(static_cast<int>(centres.size()));
  detail::fcmPass(points, centres, m, acc);
  ClusterCandidate score;
  score.clusters = static_cast<int>(centres.size());
  score.objective = acc.objective;
  score.partitionCoefficient = acc.pcSum / histogram.totalWeight;
  double separation = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < centres.size(); ++i)
    for (std::size_t j = i + 1; j < centres.size(); ++j) {
      const cv::Vec3d d = centres[i] - centres[j];
      separation = std::min(separation, d.dot(d));
    }
  if (centres.size() < 2) score.xieBeni = 0.0;
  else if (separation < 1e-12) score.xieBeni = kCoincident;
  else score.xieBeni = std::min(kCoincident, acc.objective / (histogram.totalWeight * separation));
  return score;
}

AutoClusterResult fuzzyCMeansAuto(const cv::Mat& image, const AutoClusterOptions& options,
                                  Progress& progress) {
  options.check();
  const cv::Mat bgr = toBgr8(image);
  progress.report(0.0, "building the colour histogram");
  const ColourHistogram histogram = buildColourHistogram(bgr, options.searchBits);
  const int distinct = histogram.exact ? histogram.size() : std::numeric_limits<int>::max();
  const int hi = std::min(options.maxClusters, distinct);
  const int lo = std::min(options.minClusters, hi);
  const int probe = std::min({hi + 1, distinct, 255});  // == hi when no probe is possible

  AutoClusterResult result;
  FcmOptions fcm = options.fcm;
  fcm.initialCentres.clear();
  fcm.memberships = false;
  std::vector<FcmResult> best;
  double probeXb = -1.0;
  for (int c = lo; c <= probe; ++c) {
    progress.checkCancelled();
    progress.report(0.05 + 0.9 * (c - lo) / std::max(1, hi - lo + 1),
                    "clustering with " + std::to_string(c) + " clusters");
    fcm.clusters = c;
    FcmResult chosen;
    for (int r = 0; r < (c == 1 ? 1 : options.restarts); ++r) {
      fcm.seed = options.fcm.seed + static_cast<std::uint32_t>(r);
      FcmResult run = fuzzyCMeansHistogram(histogram, fcm);
      if (r == 0 || run.objective < chosen.objective) chosen = std::move(run);
    }
    ClusterCandidate score = scoreClustering(histogram, chosen.centres, fcm.m);
    score.iterations = chosen.iterations;
    if (c > hi) {
      probeXb = score.xieBeni;
      break;
    }
    result.candidates.push_back(score);
    best.push_back(std::move(chosen));
  }
  std::vector<ClusterCandidate>& cand = result.candidates;
  for (std::size_t k = 0; k < cand.size(); ++k) {
    const double next = k + 1 < cand.size() ? cand[k + 1].xieBeni : probeXb;
    cand[k].jump = next >= 0.0 && cand[k].xieBeni > 0.0 ? std::min(next / cand[k].xieBeni, 1e300) : 0.0;
  }
  std::size_t pick = 0;
  bool decided = false;
  if (options.index == ValidityIndex::XieBeniJump) {
    for (std::size_t k = 0; k < cand.size() && !decided; ++k)
      if (cand[k].clusters >= 2 && cand[k].xieBeni == 0.0) pick = k, decided = true;
    if (!decided) {
      for (std::size_t k = 1; k < cand.size(); ++k)
        if (cand[k].jump > cand[pick].jump) pick = k;
      decided = cand[pick].jump >= options.minJump;
    }
  }
  if (!decided) {
    pick = 0;
    for (std::size_t k = 1; k < cand.size(); ++k)
      if (cand[k].xieBeni < cand[pick].xieBeni) pick = k;
  }
  result.clusters = result.candidates[pick].clusters;
  progress.report(0.9, "refining " + std::to_string(result.clusters) + " clusters");
  FcmOptions refine = options.fcm;
  refine.clusters = result.clusters;
  refine.initialCentres = best[pick].centres;
  refine.memberships = false;
  const ColourHistogram fine = options.searchBits == options.fcm.histogramBits
                                   ? histogram
                                   : buildColourHistogram(bgr, options.fcm.histogramBits);
  result.fcm = fuzzyCMeansHistogram(fine, refine);
  progress.report(0.95, "labelling pixels");
  detail::labelImage(bgr, fine, result.fcm, fcm.m, options.fcm.memberships);
  progress.report(1.0, "done");
  return result;
}

}  // namespace vigil::segment
