// VP detection at 1280×960 on one thread: the manhattan detector and the station method on
// a rendered station frame. Baseline: the manhattan detector's consensus replaced by plain
// LSD + exhaustive scoring of every pair of the 200 longest segments (no sequential
// removal, no joint fit) — what a J-Linkage-style preference computation costs.
#include <benchmark/benchmark.h>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vigil/hw/sim/render_set.h"
#include "vigil/vp/vp_bench_scenes.h"
#include "vigil/vp/vp_detector.h"

namespace {

using namespace vigil;

const cv::Mat& frame() {
  static const cv::Mat f = [] {
    cv::setNumThreads(1);
    sim::SceneOptions o;
    o.seed = 5;
    o.timeSeconds = 6.0;
    return sim::renderSet(o).lit.front().clone();
  }();
  return f;
}

void BM_VpManhattan(benchmark::State& state) {
  const cv::Mat& f = frame();
  for (auto _ : state) {
    const VpResult r = detectVanishingPoints(f, {VpMethod::Manhattan, std::nullopt});
    benchmark::DoNotOptimize(r.vps.data());
  }
}
BENCHMARK(BM_VpManhattan)->Unit(benchmark::kMillisecond);

void BM_VpManhattan_Baseline(benchmark::State& state) {
  const cv::Mat& f = frame();
  cv::Mat grey;
  cv::cvtColor(f, grey, cv::COLOR_BGR2GRAY);
  for (auto _ : state) {
    cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
    std::vector<cv::Vec4f> segs;
    lsd->detect(grey, segs);
    std::sort(segs.begin(), segs.end(), [](const cv::Vec4f& a, const cv::Vec4f& b) {
      return std::hypot(a[2] - a[0], a[3] - a[1]) > std::hypot(b[2] - b[0], b[3] - b[1]);
    });
    const size_t n = std::min<size_t>(segs.size(), 200);
    std::vector<cv::Vec3d> lines;
    for (size_t i = 0; i < segs.size(); ++i)
      lines.push_back(cv::Vec3d(segs[i][0], segs[i][1], 1).cross(cv::Vec3d(segs[i][2], segs[i][3], 1)));
    double best = 0;
    for (size_t a = 0; a < n; ++a)
      for (size_t b = a + 1; b < n; ++b) {
        const cv::Vec3d v = lines[a].cross(lines[b]);
        double s = 0;
        for (size_t i = 0; i < segs.size(); ++i) {
          const cv::Vec3d l = lines[i];
          const double d = std::abs(l.dot(v)) / (std::hypot(l[0], l[1]) * std::max(1e-12, std::abs(v[2])) + 1e-12);
          s += d < 2.0 ? 1.0 : 0.0;
        }
        best = std::max(best, s);
      }
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BM_VpManhattan_Baseline)->Iterations(2)->Unit(benchmark::kMillisecond);

void BM_VpStation(benchmark::State& state) {
  const cv::Mat& f = frame();
  for (auto _ : state) {
    const VpResult r = detectVanishingPoints(f, {VpMethod::Station, std::nullopt});
    benchmark::DoNotOptimize(r.vps.data());
  }
}
BENCHMARK(BM_VpStation)->Unit(benchmark::kMillisecond);

// Baseline: the thesis's method as written (fixed thresholds, full pipeline).
void BM_VpStation_Baseline(benchmark::State& state) {
  const cv::Mat& f = frame();
  for (auto _ : state) {
    const VpResult r = detectVanishingPoints(f, {VpMethod::StationThesis, std::nullopt});
    benchmark::DoNotOptimize(r.vps.data());
  }
}
BENCHMARK(BM_VpStation_Baseline)->Unit(benchmark::kMillisecond);

// The manhattan detector on the VP bench's scenes (vp_bench_scenes.h, tuning half, 1280×960):
// clutter, occluders, dark frames and strong pitch/roll cost more than the station frame.
// Baseline: OpenCV's LSD alone on the same frame at full resolution, the floor of any
// segment-based detector.
const cv::Mat& benchScene(int index) {
  static std::map<int, cv::Mat> cache;
  cv::setNumThreads(1);
  if (!cache.count(index)) cache[index] = makeVpBenchScene(VpBenchHalf::Tuning, index).image;
  return cache[index];
}

void BM_VpManhattanBenchScene(benchmark::State& state) {
  const cv::Mat& f = benchScene(int(state.range(0)));
  for (auto _ : state) {
    const VpResult r = detectVanishingPoints(f, {VpMethod::Manhattan, std::nullopt});
    benchmark::DoNotOptimize(r.vps.data());
  }
}
BENCHMARK(BM_VpManhattanBenchScene)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

void BM_VpManhattanBenchScene_Baseline(benchmark::State& state) {
  const cv::Mat& f = benchScene(int(state.range(0)));
  for (auto _ : state) {
    cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
    std::vector<cv::Vec4f> segs;
    lsd->detect(f, segs);
    benchmark::DoNotOptimize(segs.data());
  }
}
BENCHMARK(BM_VpManhattanBenchScene_Baseline)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

}  // namespace
