#include "vigil/segment/fuzzy_cmeans.h"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "fcm_kernel.h"
#include "pixel_codes.h"
#include "vigil/core/error.h"

namespace vigil::segment {

namespace {

double uniform01(std::mt19937& rng) { return rng() / 4294967296.0; }

// Index of the point at cumulative weight u * total (weights >= 0, total > 0). Whole blocks
// of 64 points are skipped by their sums (vector code), then the points are walked.
int sampleIndex(const std::vector<double>& weights, double total, std::mt19937& rng) {
  const double target = uniform01(rng) * total;
  constexpr std::size_t kBlock = 64, kLanes = 8;
  const std::size_t n = weights.size();
  double acc = 0.0;
  std::size_t k0 = 0;
  for (; k0 + kBlock <= n; k0 += kBlock) {
    double part[kLanes] = {};
    for (std::size_t j = 0; j < kBlock; j += kLanes)
      for (std::size_t l = 0; l < kLanes; ++l) part[l] += weights[k0 + j + l];
    double sum = 0.0;
    for (double s : part) sum += s;
    if (acc + sum > target) break;
    acc += sum;
  }
  int last = -1;
  for (std::size_t k = k0; k < n; ++k) {
    if (weights[k] <= 0.0) continue;
    acc += weights[k];
    last = static_cast<int>(k);
    if (acc > target) return last;
  }
  for (std::size_t k = k0; last < 0 && k-- > 0;)  // rounding left the target unreached
    if (weights[k] > 0.0) last = static_cast<int>(k);
  return last;
}

// Greedy k-means++ (Arthur & Vassilvitskii 2007 with 2 + log c trials per centre, as
// scikit-learn does) on the weighted points.
std::vector<cv::Vec3d> kmeansPlusPlus(const detail::Points& p, int clusters, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const std::size_t padded = p.b.size();  // the padding has no weight: never sampled
  std::vector<cv::Vec3d> centres;
  const int first = sampleIndex(p.w, std::accumulate(p.w.begin(), p.w.end(), 0.0), rng);
  centres.push_back(p.colour(first));
  std::vector<double> d2(padded), scratch(padded), best(padded), wd2(padded, std::numeric_limits<double>::infinity());
  double potential = detail::nearestPotential(p, wd2.data(), centres[0], d2.data());
  const int trials = 2 + static_cast<int>(std::log(static_cast<double>(clusters)));
  while (static_cast<int>(centres.size()) < clusters) {
    for (std::size_t k = 0; k < padded; ++k) wd2[k] = p.w[k] * d2[k];
    if (!(potential > 0.0)) throw std::logic_error("k-means++: fewer distinct points than centres");
    double bestPotential = std::numeric_limits<double>::infinity();
    int bestIndex = -1;
    for (int t = 0; t < trials; ++t) {
      const int candidate = sampleIndex(wd2, potential, rng);
      const double pot = detail::nearestPotential(p, d2.data(), p.colour(candidate), scratch.data());
      if (pot < bestPotential) {
        bestPotential = pot;
        bestIndex = candidate;
        best.swap(scratch);
      }
    }
    centres.push_back(p.colour(bestIndex));
    d2.swap(best);
    potential = bestPotential;
  }
  return centres;
}

// Where labelImage finds the label of a bin: `label` < 255 the label of the whole bin (it
// lies inside one Voronoi cell), else `offset` the start of its table of exact colours in
// `exact`, or kUnsetBin for a bin outside the histogram (none when it was built from the
// image labelled). Kept per thread between calls and back to unset when a call ends: a
// fresh 1.25 MB table costs more in page faults and clearing than labelling a frame.
constexpr std::uint8_t kNotOneLabel = 255;
constexpr std::uint32_t kUnsetBin = 0xffffffffu;

struct BinLabels {
  std::vector<std::uint8_t> label;
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> touched;  // keys set by this call
  std::vector<std::uint8_t> exact;

  static BinLabels& forThread(std::size_t binCount) {
    thread_local BinLabels t;
    if (t.label.size() < binCount) t.label.assign(binCount, kNotOneLabel), t.offset.assign(binCount, kUnsetBin);
    return t;
  }
  void reset() {
    for (std::uint32_t key : touched) label[key] = kNotOneLabel, offset[key] = kUnsetBin;
    touched.clear();
    exact.clear();
  }
};

// The centres and, for every pair, the bisector of i and j as g_ij(x) = a_ij . x + b_ij =
// |x - v_i|^2 - |x - v_j|^2, negative where v_i is the nearer.
struct Cells {
  std::vector<cv::Vec3d> v;
  std::vector<cv::Vec3d> a;
  std::vector<double> b;

  explicit Cells(const std::vector<cv::Vec3d>& centres) : v(centres) {
    const std::size_t c = v.size();
    a.resize(c * c), b.resize(c * c);
    for (std::size_t i = 0; i < c; ++i)
      for (std::size_t j = 0; j < c; ++j) a[i * c + j] = 2.0 * (v[j] - v[i]), b[i * c + j] = v[i].dot(v[i]) - v[j].dot(v[j]);
  }
  int size() const { return static_cast<int>(v.size()); }
  // Nearest of `candidates` (all centres when null), lowest index among equals.
  int nearest(double x, double y, double z, const std::vector<int>* candidates = nullptr) const {
    int best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    const int n = candidates ? static_cast<int>(candidates->size()) : size();
    for (int k = 0; k < n; ++k) {
      const int i = candidates ? (*candidates)[static_cast<std::size_t>(k)] : k;
      const cv::Vec3d& c = v[static_cast<std::size_t>(i)];
      const double d = (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2]);
      if (d < bestD) bestD = d, best = i;
    }
    return best;
  }
  // Centre i and the centres j whose bisector with i may cross the box centred on `mid`
  // with half-width `half` (max of g_ij over the box not clearly negative), in index order.
  // One entry: every colour of the box is nearest to i alone.
  void rivals(int i, const cv::Vec3d& mid, double half, std::vector<int>& out) const {
    out.assign(1, i);
    const std::size_t c = v.size(), row = static_cast<std::size_t>(i) * c;
    for (std::size_t j = 0; j < c; ++j) {
      if (j == static_cast<std::size_t>(i)) continue;
      const cv::Vec3d& aj = a[row + j];
      const double top = aj.dot(mid) + b[row + j] + half * (std::abs(aj[0]) + std::abs(aj[1]) + std::abs(aj[2]));
      if (top > -1e-6) out.push_back(static_cast<int>(j));
    }
    if (out.size() > 1) std::sort(out.begin(), out.end());  // ties go to the lowest index
  }
};

// The occupied bins of a histogram, once each, in key order.
std::vector<std::uint32_t> occupiedBins(const ColourHistogram& h) {
  if (!h.exact) return h.keys;
  const int shift = 8 - h.bits;
  std::vector<std::uint32_t> keys;
  for (const cv::Vec3f& colour : h.colours)
    keys.push_back((static_cast<std::uint32_t>(colour[0]) >> shift << (2 * h.bits)) |
                   (static_cast<std::uint32_t>(colour[1]) >> shift << h.bits) |
                   (static_cast<std::uint32_t>(colour[2]) >> shift));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

// The label of every bin that surely lies in one Voronoi cell, else -1 (most bins, in
// vector code): every colour x of the box is within r = half sqrt(3) of its middle, so
// |x - v_1| <= sqrt(d_1) + r < sqrt(d_2) - r <= |x - v_j| when the nearest and second
// nearest centres of the middle are more than 2r apart in distance.
std::vector<int> labelsOfSureBins(const std::vector<std::uint32_t>& keys, int bits, const Cells& cells) {
  constexpr int kLanes = 8;
  const int shift = 8 - bits;
  const std::uint32_t channel = (1u << bits) - 1u;
  const double half = 0.5 * static_cast<double>((1u << shift) - 1u), gap = 2.0 * half * std::sqrt(3.0) + 1e-6;
  std::vector<int> label(keys.size(), -1);
  for (std::size_t k0 = 0; k0 < keys.size(); k0 += kLanes) {
    const int n = static_cast<int>(std::min<std::size_t>(kLanes, keys.size() - k0));
    double mb[kLanes] = {}, mg[kLanes] = {}, mr[kLanes] = {}, first[kLanes], second[kLanes], arg[kLanes] = {};
    for (int l = 0; l < n; ++l) {
      const std::uint32_t key = keys[k0 + static_cast<std::size_t>(l)];
      mb[l] = ((key >> (2 * bits)) << shift) + half;
      mg[l] = (((key >> bits) & channel) << shift) + half;
      mr[l] = ((key & channel) << shift) + half;
    }
    for (int l = 0; l < kLanes; ++l) first[l] = second[l] = std::numeric_limits<double>::infinity();
    for (int j = 0; j < cells.size(); ++j) {
      const cv::Vec3d& v = cells.v[static_cast<std::size_t>(j)];
      for (int l = 0; l < kLanes; ++l) {
        const double d = (mb[l] - v[0]) * (mb[l] - v[0]) + (mg[l] - v[1]) * (mg[l] - v[1]) + (mr[l] - v[2]) * (mr[l] - v[2]);
        const bool nearer = d < first[l];
        second[l] = nearer ? first[l] : (d < second[l] ? d : second[l]);
        arg[l] = nearer ? j : arg[l];
        first[l] = nearer ? d : first[l];
      }
    }
    for (int l = 0; l < n; ++l)
      if (std::sqrt(second[l]) - std::sqrt(first[l]) > gap) label[k0 + static_cast<std::size_t>(l)] = static_cast<int>(arg[l]);
  }
  return label;
}

// The pixel pass of labelImage with the bin shifts known at compile time.
template <int kBits>
void labelPixels(const cv::Mat& bgr, const BinLabels& bins, const Cells& cells, cv::Mat& labels) {
  using L = detail::BinLayout<kBits>;
  constexpr int kChunk = 256;
  std::uint32_t keys[kChunk];
  const std::uint8_t* label = bins.label.data();
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* row = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* out = labels.ptr<std::uint8_t>(y);
    for (int x0 = 0; x0 < bgr.cols; x0 += kChunk) {
      const int n = std::min(kChunk, bgr.cols - x0);
      detail::binKeys<kBits, false>(row + 3 * x0, n, keys, nullptr);
      std::uint8_t* chunk = out + x0;
#pragma GCC unroll 8
      for (int i = 0; i < n; ++i) chunk[i] = label[keys[i]];
      // Then the few pixels of bins without one label.
      for (auto* q = static_cast<std::uint8_t*>(std::memchr(chunk, kNotOneLabel, static_cast<std::size_t>(n))); q;
           q = static_cast<std::uint8_t*>(std::memchr(q + 1, kNotOneLabel, static_cast<std::size_t>(chunk + n - q - 1)))) {
        const int i = static_cast<int>(q - chunk);
        const std::uint8_t* p = row + 3 * (x0 + i);
        const std::uint32_t offset = bins.offset[keys[i]];
        *q = offset != kUnsetBin ? bins.exact[offset + L::low(p[0], p[1], p[2])]
                                 : static_cast<std::uint8_t>(cells.nearest(p[0], p[1], p[2]));
      }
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
  std::vector<int> nearest(points.b.size());
  detail::nearestCentres(points, centres, nearest.data());
  for (std::size_t k = 0; k < static_cast<std::size_t>(points.size()); ++k)
    share[static_cast<std::size_t>(nearest[k])] += points.w[k];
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
  const Cells cells(v);
  // A bin whose box lies in one Voronoi cell gets its label; a bin that straddles cells gets
  // a table of its 2^(3*shift) exact colours, each nearest among the centres whose cells
  // the box may reach, so no pixel needs a distance computation.
  BinLabels& bins = BinLabels::forThread(std::size_t{1} << (3 * bits));
  struct Reset {
    BinLabels& b;
    ~Reset() { b.reset(); }
  } reset{bins};
  const std::uint32_t sub = 1u << (3 * shift), mask = (1u << shift) - 1u;
  const double half = 0.5 * static_cast<double>(mask);
  const std::vector<std::uint32_t> keys = occupiedBins(histogram);
  const std::vector<int> sure = labelsOfSureBins(keys, bits, cells);
  std::vector<int> rivals;
  bins.touched.reserve(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::uint32_t key = keys[k];
    bins.touched.push_back(key);
    if (sure[k] >= 0) {
      bins.label[key] = static_cast<std::uint8_t>(sure[k]);
      continue;
    }
    const std::uint32_t qb = key >> (2 * bits), qg = (key >> bits) & ((1u << bits) - 1u), qr = key & ((1u << bits) - 1u);
    const cv::Vec3d mid((qb << shift) + half, (qg << shift) + half, (qr << shift) + half);
    cells.rivals(cells.nearest(mid[0], mid[1], mid[2]), mid, half, rivals);
    if (rivals.size() == 1) {
      bins.label[key] = static_cast<std::uint8_t>(rivals[0]);
      continue;
    }
    bins.offset[key] = static_cast<std::uint32_t>(bins.exact.size());
    for (std::uint32_t low = 0; low < sub; ++low)
      bins.exact.push_back(static_cast<std::uint8_t>(cells.nearest((qb << shift) | (low >> (2 * shift)),
                                                                   (qg << shift) | ((low >> shift) & mask),
                                                                   (qr << shift) | (low & mask), &rivals)));
  }
  result.labels.create(bgr.rows, bgr.cols, CV_8U);
  switch (bits) {
    case 4: labelPixels<4>(bgr, bins, cells, result.labels); break;
    case 5: labelPixels<5>(bgr, bins, cells, result.labels); break;
    case 6: labelPixels<6>(bgr, bins, cells, result.labels); break;
    default: labelPixels<7>(bgr, bins, cells, result.labels); break;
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
