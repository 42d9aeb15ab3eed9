#include "vigil/segment/fuzzy_cmeans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "fcm_kernel.h"
#include "vigil/core/error.h"

namespace vigil::segment {

namespace {

double uniform01(std::mt19937& rng) { return rng() / 4294967296.0; }

// Index of the point at cumulative weight u * total (weights >= 0, total > 0).
int sampleIndex(const std::vector<double>& weights, double total, std::mt19937& rng) {
  const double target = uniform01(rng) * total;
  double acc = 0.0;
  int last = -1;
  for (int k = 0; k < static_cast<int>(weights.size()); ++k) {
    if (weights[static_cast<std::size_t>(k)] <= 0.0) continue;
    acc += weights[static_cast<std::size_t>(k)];
    last = k;
    if (acc > target) return k;
  }
  return last;
}

// Greedy k-means++ (Arthur & Vassilvitskii 2007 with 2 + log c trials per centre, as
// scikit-learn does) on the weighted points.
std::vector<cv::Vec3d> kmeansPlusPlus(const detail::Points& p, int clusters, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const int n = p.size();
  std::vector<cv::Vec3d> centres;
  const int first = sampleIndex(p.w, std::accumulate(p.w.begin(), p.w.end(), 0.0), rng);
  centres.push_back(p.colour(first));
  std::vector<double> d2(static_cast<std::size_t>(n)), scratch(static_cast<std::size_t>(n)),
      best(static_cast<std::size_t>(n)), wd2(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) d2[static_cast<std::size_t>(k)] = p.distance2(k, centres[0]);
  const int trials = 2 + static_cast<int>(std::log(static_cast<double>(clusters)));
  while (static_cast<int>(centres.size()) < clusters) {
    double potential = 0.0;
    for (int k = 0; k < n; ++k) {
      wd2[static_cast<std::size_t>(k)] = p.w[static_cast<std::size_t>(k)] * d2[static_cast<std::size_t>(k)];
      potential += wd2[static_cast<std::size_t>(k)];
    }
    if (!(potential > 0.0)) throw std::logic_error("k-means++: fewer distinct points than centres");
    double bestPotential = std::numeric_limits<double>::infinity();
    int bestIndex = -1;
    for (int t = 0; t < trials; ++t) {
      const int candidate = sampleIndex(wd2, potential, rng);
      const cv::Vec3d c = p.colour(candidate);
      double pot = 0.0;
      for (int k = 0; k < n; ++k) {
        const double d = std::min(d2[static_cast<std::size_t>(k)], p.distance2(k, c));
        scratch[static_cast<std::size_t>(k)] = d;
        pot += p.w[static_cast<std::size_t>(k)] * d;
      }
      if (pot < bestPotential) {
        bestPotential = pot;
        bestIndex = candidate;
        best.swap(scratch);
      }
    }
    centres.push_back(p.colour(bestIndex));
    d2.swap(best);
  }
  return centres;
}

// The per-pixel pass of labelImage with the bin shifts known at compile time: lut entry
// < 256 a label, kUnsetBin outside the histogram, else 256 + the offset of the bin's table of
// exact colours in `exact`.
constexpr std::uint32_t kUnsetBin = 0xffffffffu;

template <int kBits, class Nearest>
void labelPixels(const cv::Mat& bgr, const std::vector<std::uint32_t>& lut,
                 const std::vector<std::uint8_t>& exact, const Nearest& nearest, cv::Mat& labels) {
  constexpr int kShift = 8 - kBits;
  constexpr std::uint32_t kMask = (1u << kShift) - 1u;
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* out = labels.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, p += 3) {
      const std::uint32_t b = p[0], g = p[1], r = p[2];
      const std::uint32_t entry = lut[((b >> kShift) << (2 * kBits)) | ((g >> kShift) << kBits) | (r >> kShift)];
      if (entry < 256u)
        out[x] = static_cast<std::uint8_t>(entry);
      else if (entry != kUnsetBin)
        out[x] = exact[entry - 256u + (((b & kMask) << (2 * kShift)) | ((g & kMask) << kShift) | (r & kMask))];
      else  // a colour outside the histogram (none when it was built from bgr)
        out[x] = nearest(b, g, r);
    }
  }
}

}  // namespace

void FcmOptions::check() const {
  checkInput(clusters >= 1 && clusters <= 255,
             "the number of clusters must lie in 1..255, got " + std::to_string(clusters));
  checkInput(std::isfinite(m) && m > 1.0 && m <= 50.0,
             "the fuzzifier m must be > 1 (and at most 50), got " + std::to_string(m));
  checkInput(std::isfinite(eps) && eps > 0.0 && eps < 1.0,
             "eps must lie in (0, 1), got " + std::to_string(eps));
  checkInput(maxIterations >= 1, "maxIterations must be at least 1");
  checkInput(histogramBits >= 4 && histogramBits <= 7,
             "histogram bits must lie in 4..7, got " + std::to_string(histogramBits));
  checkInput(initialCentres.empty() || static_cast<int>(initialCentres.size()) == clusters,
             "give one initial centre per cluster");
  for (const cv::Vec3d& c : initialCentres)
    checkInput(std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]),
               "initial centres must be finite");
}

FcmResult fuzzyCMeansHistogram(const ColourHistogram& histogram, const FcmOptions& options) {
  options.check();
  checkInput(histogram.size() > 0, "the colour histogram is empty");
  if (histogram.exact)
    checkInput(options.clusters <= histogram.size(),
               "the image has only " + std::to_string(histogram.size()) +
                   " distinct colour" + (histogram.size() == 1 ? "" : "s") + "; ask for at most " +
                   std::to_string(histogram.size()) + " cluster" + (histogram.size() == 1 ? "" : "s"));
  const detail::Points points(histogram);
  const int c = options.clusters;

  FcmResult result;
  result.histogramPoints = histogram.size();
  result.exactColours = histogram.exact;
  std::vector<cv::Vec3d> centres = options.initialCentres.empty()
                                       ? kmeansPlusPlus(points, c, options.seed)
                                       : options.initialCentres;
  result.initialCentres = centres;

  detail::Accumulator acc(c);
  for (int it = 1; it <= options.maxIterations; ++it) {
    detail::fcmPass(points, centres, options.m, acc);
    double change = 0.0;
    for (int i = 0; i < c; ++i) {
      const cv::Vec3d next = acc.centre(i, centres[static_cast<std::size_t>(i)]);
      const double norm = std::max(cv::norm(next), 1.0);
      change = std::max(change, cv::norm(next - centres[static_cast<std::size_t>(i)]) / norm);
      centres[static_cast<std::size_t>(i)] = next;
    }
    result.iterations = it;
    if (change < options.eps) {
      result.converged = true;
      break;
    }
  }
  detail::fcmPass(points, centres, options.m, acc);
  result.objective = acc.objective;

  // Largest cluster first (hard labels on the histogram); stable for equal shares.
  std::vector<double> share(static_cast<std::size_t>(c), 0.0);
  for (int k = 0; k < points.size(); ++k)
    share[static_cast<std::size_t>(detail::nearest(points, k, centres))] += points.w[static_cast<std::size_t>(k)];
  std::vector<int> order(static_cast<std::size_t>(c));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return share[static_cast<std::size_t>(a)] > share[static_cast<std::size_t>(b)]; });
  for (int i : order) {
    result.centres.push_back(centres[static_cast<std::size_t>(i)]);
    result.share.push_back(share[static_cast<std::size_t>(i)] / histogram.totalWeight);
  }
  std::vector<cv::Vec3d> initial;
  for (int i : order) initial.push_back(result.initialCentres[static_cast<std::size_t>(i)]);
  result.initialCentres = initial;
  for (const cv::Vec3d& v : result.centres)
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
      throw std::logic_error("FCM produced a non-finite centre");
  return result;
}

void detail::labelImage(const cv::Mat& bgr, const ColourHistogram& histogram, FcmResult& result,
                        double m, bool memberships) {
  const int bits = histogram.bits, shift = 8 - bits;
  const int c = static_cast<int>(result.centres.size());
  const std::vector<cv::Vec3d>& v = result.centres;
  auto nearestTo = [&](double b, double g, double r) {
    int best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (int i = 0; i < c; ++i) {
      const double db = b - v[static_cast<std::size_t>(i)][0], dg = g - v[static_cast<std::size_t>(i)][1],
                   dr = r - v[static_cast<std::size_t>(i)][2];
      const double d = db * db + dg * dg + dr * dr;
      if (d < bestD) bestD = d, best = i;
    }
    return best;
  };
  // Label per bin when the whole bin box lies in one Voronoi cell (its 8 corners do: cells
  // are convex); a bin that straddles cells gets a table of its 2^(3*shift) exact colours
  // instead, so no pixel needs a distance computation. lut: < 256 a label, else 256 + the
  // offset of the bin's table in `exact`.
  const std::uint32_t sub = 1u << (3 * shift), mask = (1u << shift) - 1u;
  std::vector<std::uint32_t> lut(std::size_t{1} << (3 * bits), kUnsetBin);
  std::vector<std::uint8_t> exact;
  const int top = (1 << shift) - 1;
  for (const cv::Vec3f& colour : histogram.colours) {
    const int qb = static_cast<int>(colour[0]) >> shift, qg = static_cast<int>(colour[1]) >> shift,
              qr = static_cast<int>(colour[2]) >> shift;
    const std::size_t key = (static_cast<std::size_t>(qb) << (2 * bits)) |
                            (static_cast<std::size_t>(qg) << bits) | static_cast<std::size_t>(qr);
    if (lut[key] != kUnsetBin) continue;
    int label = -1;
    bool straddles = false;
    for (int corner = 0; corner < 8 && !straddles; ++corner) {
      const int l = nearestTo((qb << shift) + ((corner & 1) ? top : 0),
                              (qg << shift) + ((corner & 2) ? top : 0),
                              (qr << shift) + ((corner & 4) ? top : 0));
      if (label < 0) label = l;
      else straddles = l != label;
    }
    if (!straddles) {
      lut[key] = static_cast<std::uint32_t>(label);
      continue;
    }
    lut[key] = 256u + static_cast<std::uint32_t>(exact.size());
    for (std::uint32_t low = 0; low < sub; ++low)
      exact.push_back(static_cast<std::uint8_t>(nearestTo((qb << shift) | (low >> (2 * shift)),
                                                          (qg << shift) | ((low >> shift) & mask),
                                                          (qr << shift) | (low & mask))));
  }
  result.labels.create(bgr.rows, bgr.cols, CV_8U);
  auto nearestLabel = [&](std::uint32_t b, std::uint32_t g, std::uint32_t r) {
    return static_cast<std::uint8_t>(nearestTo(b, g, r));
  };
  switch (bits) {
    case 4: labelPixels<4>(bgr, lut, exact, nearestLabel, result.labels); break;
    case 5: labelPixels<5>(bgr, lut, exact, nearestLabel, result.labels); break;
    case 6: labelPixels<6>(bgr, lut, exact, nearestLabel, result.labels); break;
    default: labelPixels<7>(bgr, lut, exact, nearestLabel, result.labels); break;
  }
  if (!memberships) return;
  result.memberships.assign(static_cast<std::size_t>(c), cv::Mat());
  for (cv::Mat& u : result.memberships) u.create(bgr.rows, bgr.cols, CV_32F);
  std::vector<double> u(static_cast<std::size_t>(c));
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, p += 3) {
      detail::memberships(cv::Vec3d(p[0], p[1], p[2]), v, m, u.data());
      for (int i = 0; i < c; ++i)
        result.memberships[static_cast<std::size_t>(i)].ptr<float>(y)[x] = static_cast<float>(u[static_cast<std::size_t>(i)]);
    }
  }
}

FcmResult fuzzyCMeans(const cv::Mat& image, const FcmOptions& options, Progress& progress) {
  options.check();
  const cv::Mat bgr = toBgr8(image);
  progress.report(0.0, "building the colour histogram");
  const ColourHistogram histogram = buildColourHistogram(bgr, options.histogramBits);
  progress.checkCancelled();
  progress.report(0.2, "clustering colours");
  FcmResult result = fuzzyCMeansHistogram(histogram, options);
  progress.checkCancelled();
  progress.report(0.8, "labelling pixels");
  detail::labelImage(bgr, histogram, result, options.m, options.memberships);
  progress.report(1.0, "done");
  return result;
}

int distinctColours(const cv::Mat& image) {
  const cv::Mat bgr = toBgr8(image);
  std::vector<std::uint64_t> seen((std::size_t{1} << 24) / 64, 0);
  int count = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, p += 3) {
      const std::uint32_t key = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
      std::uint64_t& word = seen[key >> 6];
      const std::uint64_t bit = std::uint64_t{1} << (key & 63);
      if (!(word & bit)) word |= bit, ++count;
    }
  }
  return count;
}

}  // namespace vigil::segment
