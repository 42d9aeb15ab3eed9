// Multi-frame enhancement of 6 colour frames, 640×480 → 1280×960, on one thread (the
// commissioning VP check's input, thesis §4-1). Baseline: bicubic up-scaling of the same
// 6 frames, the cheapest way to reach the fine grid. The frames are a sharp 1280×960
// station render moved by random shifts of up to ±2 px, area-averaged 2× and given noise
// σ = 2, as in tst_multi_frame.cpp's PSNR test.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vigil/enhance/multi_frame.h"
#include "vigil/hw/sim/render_set.h"

namespace {

using namespace vigil;

const std::vector<cv::Mat>& frames() {
  static const std::vector<cv::Mat> f = [] {
    cv::setNumThreads(1);
    sim::SceneOptions o;
    o.kind = sim::SceneKind::Station;
    o.noiseSigma = 0.0;
    o.ambient = 0.5;
    o.width = 1280;
    o.height = 960;
    const cv::Mat truth = sim::renderSet(o).lit.front();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    cv::RNG noise(3);
    std::vector<cv::Mat> out;
    for (int k = 0; k < 6; ++k) {
      const double dx = k ? u(rng) : 0.0, dy = k ? u(rng) : 0.0;
      const cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, 2 * dx, 0, 1, 2 * dy);
      cv::Mat moved, small, level, n;
      cv::warpAffine(truth, moved, t, truth.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
      cv::resize(moved, small, truth.size() / 2, 0, 0, cv::INTER_AREA);
      small.convertTo(level, CV_32F);
      n.create(level.size(), level.type());
      noise.fill(n, cv::RNG::NORMAL, 0, 2.0);
      level += n;
      level.convertTo(small, CV_8U);
      out.push_back(small);
    }
    return out;
  }();
  return f;
}

void BM_Enhance6Frames(benchmark::State& state) {
  const std::vector<cv::Mat>& f = frames();
  for (auto _ : state) {
    const EnhanceResult r = enhanceFrames(f, EnhanceOptions{});
    benchmark::DoNotOptimize(r.image.data);
  }
}
BENCHMARK(BM_Enhance6Frames)->Unit(benchmark::kMillisecond);

void BM_Enhance6Frames_Baseline(benchmark::State& state) {
  const std::vector<cv::Mat>& f = frames();
  for (auto _ : state) {
    for (const cv::Mat& m : f) {
      cv::Mat up;
      cv::resize(m, up, m.size() * 2, 0, 0, cv::INTER_CUBIC);
      benchmark::DoNotOptimize(up.data);
    }
  }
}
BENCHMARK(BM_Enhance6Frames_Baseline)->Unit(benchmark::kMillisecond);

}  // namespace
