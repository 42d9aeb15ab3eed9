// Fuzzy C-means on the colour histogram (engine/segment) at 1280x960, c = 6, histogram
// building and pixel labelling included, against plain per-pixel FCM (same start, same
// stopping rule, m = 2 specialised) and against cv::kmeans (k-means++ start, one attempt,
// stopping when no centre moves more than the 0.02 levels FCM's eps = 1e-4 allows at a
// centre norm of ~200, at most 300 iterations); and the automatic count over 2..10.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "../auto/engine/segment/synthetic_regions.h"
#include "vigil/segment/cluster_count.h"
#include "vigil/segment/fuzzy_cmeans.h"

namespace {

using namespace vigil::segment;

const vigil::test::SyntheticRegions& scene() {
  static const vigil::test::SyntheticRegions s = vigil::test::makeRegions(1280, 960, 6, 8.0, 42);
  return s;
}

FcmOptions options() {
  FcmOptions o;
  o.clusters = 6;
  o.seed = 1;
  return o;
}

// Per-pixel FCM with m = 2 (u_i = d_i^-1 / sum_j d_j^-1), then hard labels.
cv::Mat perPixelFcm(const cv::Mat& bgr, std::vector<cv::Vec3d> v, double eps, int maxIterations, int* iterations) {
  const int c = static_cast<int>(v.size());
  std::vector<double> d(static_cast<std::size_t>(c));
  for (int it = 1; it <= maxIterations; ++it) {
    std::vector<cv::Vec3d> num(static_cast<std::size_t>(c), cv::Vec3d(0, 0, 0));
    std::vector<double> den(static_cast<std::size_t>(c), 0.0);
    for (int y = 0; y < bgr.rows; ++y) {
      const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
      for (int x = 0; x < bgr.cols; ++x) {
        const cv::Vec3d px(row[x][0], row[x][1], row[x][2]);
        double s = 0.0;
        int zero = -1;
        for (int i = 0; i < c; ++i) {
          const cv::Vec3d diff = px - v[static_cast<std::size_t>(i)];
          d[static_cast<std::size_t>(i)] = diff.dot(diff);
          if (d[static_cast<std::size_t>(i)] < 1e-12) zero = i;
          else s += 1.0 / d[static_cast<std::size_t>(i)];
        }
        for (int i = 0; i < c; ++i) {
          const double u = zero >= 0 ? (i == zero) : 1.0 / (d[static_cast<std::size_t>(i)] * s);
          num[static_cast<std::size_t>(i)] += u * u * px;
          den[static_cast<std::size_t>(i)] += u * u;
        }
      }
    }
    double change = 0.0;
    for (int i = 0; i < c; ++i) {
      const cv::Vec3d next = num[static_cast<std::size_t>(i)] / den[static_cast<std::size_t>(i)];
      change = std::max(change, cv::norm(next - v[static_cast<std::size_t>(i)]) / std::max(cv::norm(next), 1.0));
      v[static_cast<std::size_t>(i)] = next;
    }
    *iterations = it;
    if (change < eps) break;
  }
  cv::Mat labels(bgr.size(), CV_8U);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      int best = 0;
      double bestD = 1e300;
      for (int i = 0; i < c; ++i) {
        const double dd = cv::norm(cv::Vec3d(p[0], p[1], p[2]) - v[static_cast<std::size_t>(i)], cv::NORM_L2SQR);
        if (dd < bestD) bestD = dd, best = i;
      }
      labels.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(best);
    }
  return labels;
}

void runHistogramFcm(benchmark::State& state) {
  const cv::Mat& image = scene().image;
  int iterations = 0;
  for (auto _ : state) {
    const FcmResult r = fuzzyCMeans(image, options());
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.labels.data);
  }
  state.counters["iterations"] = iterations;
}

void BM_FcmHistogram(benchmark::State& state) { runHistogramFcm(state); }
BENCHMARK(BM_FcmHistogram)->Unit(benchmark::kMillisecond);

void BM_FcmHistogram_Baseline(benchmark::State& state) {
  const cv::Mat& image = scene().image;
  const FcmResult fast = fuzzyCMeans(image, options());  // same start as the histogram run
  int iterations = 0;
  cv::Mat labels;
  for (auto _ : state) {
    labels = perPixelFcm(image, fast.initialCentres, options().eps, options().maxIterations, &iterations);
    benchmark::DoNotOptimize(labels.data);
  }
  state.counters["iterations"] = iterations;
  // Same start, same clusters: the hard labels agree (the histogram's quantisation may move
  // a pixel on a boundary, no more).
  const double agree = 1.0 - static_cast<double>(cv::countNonZero(labels != fast.labels)) / static_cast<double>(labels.total());
  state.counters["label_agreement"] = agree;
  if (agree < 0.999) state.SkipWithError("outputs differ: per-pixel FCM labels disagree with the histogram FCM's");
}
BENCHMARK(BM_FcmHistogram_Baseline)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_FcmVsKmeans(benchmark::State& state) { runHistogramFcm(state); }
BENCHMARK(BM_FcmVsKmeans)->Unit(benchmark::kMillisecond);

void BM_FcmVsKmeans_Baseline(benchmark::State& state) {
  const cv::Mat& image = scene().image;
  cv::Mat labels;
  for (auto _ : state) {
    cv::Mat data;
    image.reshape(1, static_cast<int>(image.total())).convertTo(data, CV_32F);
    cv::Mat centres;
    cv::theRNG().state = 1;
    cv::kmeans(data, 6, labels, cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 300, 0.02), 1,
               cv::KMEANS_PP_CENTERS, centres);
    benchmark::DoNotOptimize(labels.data);
  }
  // Another algorithm, the same six regions: each k-means cluster matched to the FCM cluster it
  // overlaps most, the partitions agree.
  const cv::Mat fcm = fuzzyCMeans(image, options()).labels;
  cv::Mat overlap = cv::Mat::zeros(6, 6, CV_64F);
  const int* k = labels.ptr<int>();
  for (int i = 0; i < static_cast<int>(image.total()); ++i) overlap.at<double>(k[i], fcm.ptr<std::uint8_t>()[i]) += 1;
  double matched = 0.0;
  for (int r = 0; r < 6; ++r) {
    double best = 0.0;
    cv::minMaxLoc(overlap.row(r), nullptr, &best);
    matched += best;
  }
  const double agree = matched / static_cast<double>(image.total());
  state.counters["label_agreement"] = agree;
  if (agree < 0.95) state.SkipWithError("outputs differ: k-means and FCM partition the regions differently");
}
BENCHMARK(BM_FcmVsKmeans_Baseline)->Unit(benchmark::kMillisecond);

void BM_FcmAuto(benchmark::State& state) {
  const cv::Mat& image = scene().image;
  int chosen = 0;
  for (auto _ : state) {
    AutoClusterOptions o;
    const AutoClusterResult r = fuzzyCMeansAuto(image, o);
    chosen = r.clusters;
    benchmark::DoNotOptimize(r.fcm.labels.data);
  }
  state.counters["clusters"] = chosen;
}
BENCHMARK(BM_FcmAuto)->Unit(benchmark::kMillisecond);

}  // namespace
