// Photometric stereo: the two-light solve for a 1280×960 frame (precomputed 2×2 inverse,
// branch-free row loop, streaming stores) against a per-pixel cv::solve of the same system;
// the whole prepared path from 8-bit frames (conversion and edge-preserving smoothing) for
// reference. Targets (issue 3): BM_TwoLightNormals <= 3 ms and >= 20x the baseline,
// BM_Classify200 <= 10 ms. Run: vigil_bench --benchmark_filter='TwoLight|Classify'.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <cmath>

#include "vigil/hw/sim/render_set.h"
#include "vigil/photometric/luminance.h"
#include "vigil/photometric/photometric_stereo.h"

namespace {

using namespace vigil;

struct TwoLightFixture {
  sim::RenderedSet set;
  std::vector<cv::Mat> frames;
  cv::Mat ambient;
  std::vector<LightSource> lights;

  static const TwoLightFixture& get() {
    static const TwoLightFixture f = [] {
      TwoLightFixture t;
      sim::SceneOptions o;
      o.kind = sim::SceneKind::Board;
      o.width = 1280;
      o.height = 960;
      t.set = sim::renderSet(o);
      for (const cv::Mat& im : t.set.lit) t.frames.push_back(toLuminance(im));
      t.ambient = toLuminance(t.set.ambient);
      t.lights = t.set.sim.rig.lights;
      return t;
    }();
    return f;
  }
};

void BM_TwoLightNormals(benchmark::State& state) {
  const TwoLightFixture& f = TwoLightFixture::get();
  const PhotometricStereo ps(f.lights);
  NormalMap m;  // reused from frame to frame, as the live stream does
  for (auto _ : state) {
    ps.solve(f.frames, f.ambient, m);
    benchmark::DoNotOptimize(m.nx.data);
  }
  state.SetItemsProcessed(state.iterations() * f.ambient.total());
}
BENCHMARK(BM_TwoLightNormals)->Unit(benchmark::kMillisecond);

// The same into fresh buffers every time (what a one-shot caller pays).
void BM_TwoLightNormalsFreshBuffers(benchmark::State& state) {
  const TwoLightFixture& f = TwoLightFixture::get();
  const PhotometricStereo ps(f.lights);
  for (auto _ : state) {
    NormalMap m = ps.solve(f.frames, f.ambient);
    benchmark::DoNotOptimize(m.nx.data);
  }
}
BENCHMARK(BM_TwoLightNormalsFreshBuffers)->Unit(benchmark::kMillisecond);

// Baseline: the same masking rules, but the system is built and solved by cv::solve at every
// pixel.
void BM_TwoLightNormals_Baseline(benchmark::State& state) {
  const TwoLightFixture& f = TwoLightFixture::get();
  const PhotometricOptions opt;
  cv::Matx22d a;
  for (int k = 0; k < 2; ++k) {
    a(k, 0) = f.lights[k].intensity * f.lights[k].direction.x();
    a(k, 1) = f.lights[k].intensity * f.lights[k].direction.z();
  }
  const cv::Size size = f.ambient.size();
  cv::Mat nx(size, CV_32F), nz(size, CV_32F), albedo(size, CV_32F), mask(size, CV_8U);
  for (auto _ : state) {
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        const float r1 = f.frames[0].at<float>(y, x), r2 = f.frames[1].at<float>(y, x);
        const float amb = f.ambient.at<float>(y, x);
        const cv::Vec2d i(r1 - amb, r2 - amb);
        cv::Vec2d m;
        const bool solved = cv::solve(cv::Mat(a), cv::Mat(i), cv::Mat(m), cv::DECOMP_LU);
        const double len = std::hypot(m[0], m[1]);
        const bool ok = solved && r1 < opt.saturationLevel && r2 < opt.saturationLevel &&
                        i[0] > opt.darkThreshold && i[1] > opt.darkThreshold && m[1] > 0 &&
                        len > opt.minAlbedo;
        nx.at<float>(y, x) = ok ? static_cast<float>(m[0] / len) : 0.0f;
        nz.at<float>(y, x) = ok ? static_cast<float>(m[1] / len) : 0.0f;
        albedo.at<float>(y, x) = ok ? static_cast<float>(len) : 0.0f;
        mask.at<std::uint8_t>(y, x) = ok ? 255 : 0;
      }
    }
    benchmark::DoNotOptimize(nx.data);
  }
  state.SetItemsProcessed(state.iterations() * f.ambient.total());
}
BENCHMARK(BM_TwoLightNormals_Baseline)->Unit(benchmark::kMillisecond)->Iterations(2);

// The whole path from 8-bit BGR frames: grey conversion, bilateral smoothing (σ 1.5 px), solve.
void BM_TwoLightNormalsFromImages(benchmark::State& state) {
  const TwoLightFixture& f = TwoLightFixture::get();
  const PhotometricStereo ps(f.lights);
  for (auto _ : state) {
    NormalMap m = ps.solveImages(f.set.lit, f.set.ambient);
    benchmark::DoNotOptimize(m.nx.data);
  }
}
BENCHMARK(BM_TwoLightNormalsFromImages)->Unit(benchmark::kMillisecond);

// Woodham with 4 lights (per-pixel subsets of usable lights), 1280×960.
void BM_FourLightNormals(benchmark::State& state) {
  static const auto data = [] {
    sim::SceneOptions o;
    o.kind = sim::SceneKind::Board;
    o.lightCount = 4;
    const sim::RenderedSet set = sim::renderSet(o);
    std::vector<cv::Mat> frames;
    for (const cv::Mat& im : set.lit) frames.push_back(toLuminance(im));
    return std::make_tuple(frames, toLuminance(set.ambient), set.sim.rig.lights);
  }();
  const PhotometricStereo ps(std::get<2>(data));
  for (auto _ : state) {
    NormalMap m = ps.solve(std::get<0>(data), std::get<1>(data));
    benchmark::DoNotOptimize(m.nx.data);
  }
}
BENCHMARK(BM_FourLightNormals)->Unit(benchmark::kMillisecond);

}  // namespace

// The verdict for a 200×200 rectangle (crop with context, normals, item search, templates),
// and its two costliest stages alone, for profiling (1280×960 umbrella render).
#include "vigil/classify/region_analysis.h"
#include "vigil/shape/item_region.h"

namespace {

struct ClassifyFixture {
  vigil::sim::RenderedSet set;
  cv::Rect roi;

  static const ClassifyFixture& get() {
    static const ClassifyFixture f = [] {
      ClassifyFixture c;
      vigil::sim::SceneOptions o;
      o.kind = vigil::sim::SceneKind::Umbrella;
      o.width = 1280;
      o.height = 960;
      c.set = vigil::sim::renderSet(o);
      const auto& r = c.set.truth["roi"];
      const cv::Point centre(r[0].get<int>() + r[2].get<int>() / 2, r[1].get<int>() + r[3].get<int>() / 2);
      c.roi = cv::Rect(centre.x - 100, centre.y - 100, 200, 200);
      return c;
    }();
    return f;
  }
};

// The product's path: the solve policy (attached-shadow completion on), as every command.
void BM_Classify200(benchmark::State& state) {
  const ClassifyFixture& f = ClassifyFixture::get();
  const vigil::LightCapture capture{f.set.lit, f.set.ambient, f.set.sim.rig.lights};
  vigil::RegionAnalysisOptions options;
  options.photometric = vigil::PhotometricOptions::policy();
  for (auto _ : state) {
    const vigil::RegionAnalysis a = vigil::analyseRegion(capture, f.roi, options);
    benchmark::DoNotOptimize(a.verdict.confidence);
  }
}
BENCHMARK(BM_Classify200)->Unit(benchmark::kMillisecond);

// The same on every core, as vigil-cli and the workstation run it (this file's other figures
// are on one core, for like-with-like ratios): the rectangle's images, the colour features and
// the bar search's angles are independent pieces (engine runTasks).
void BM_Classify200AllCores(benchmark::State& state) {
  const ClassifyFixture& f = ClassifyFixture::get();
  const vigil::LightCapture capture{f.set.lit, f.set.ambient, f.set.sim.rig.lights};
  vigil::RegionAnalysisOptions options;
  options.photometric = vigil::PhotometricOptions::policy();
  const int threads = cv::getNumThreads();
  cv::setNumThreads(cv::getNumberOfCPUs());
  const vigil::RegionAnalysis oneCore = [&] {
    cv::setNumThreads(1);
    vigil::RegionAnalysis a = vigil::analyseRegion(capture, f.roi, options);
    cv::setNumThreads(cv::getNumberOfCPUs());
    return a;
  }();
  for (auto _ : state) {
    const vigil::RegionAnalysis a = vigil::analyseRegion(capture, f.roi, options);
    benchmark::DoNotOptimize(a.verdict.confidence);
    // The pieces are taken in a fixed order: the answer is the one-core answer.
    if (a.verdict.confidence != oneCore.verdict.confidence || a.item.pixels() != oneCore.item.pixels())
      state.SkipWithError("the verdict on every core differs from the one on one core");
  }
  cv::setNumThreads(threads);
  state.counters["cores"] = cv::getNumberOfCPUs();
}
BENCHMARK(BM_Classify200AllCores)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same without completion (the bare solver): what the policy costs.
void BM_Classify200BareSolve(benchmark::State& state) {
  const ClassifyFixture& f = ClassifyFixture::get();
  const vigil::LightCapture capture{f.set.lit, f.set.ambient, f.set.sim.rig.lights};
  for (auto _ : state) {
    const vigil::RegionAnalysis a = vigil::analyseRegion(capture, f.roi);
    benchmark::DoNotOptimize(a.verdict.confidence);
  }
}
BENCHMARK(BM_Classify200BareSolve)->Unit(benchmark::kMillisecond);

// Stage: normals of the 300×300 patch, smoothing inside the rectangle only (as analyseRegion).
void BM_Classify200StageNormals(benchmark::State& state) {
  const ClassifyFixture& f = ClassifyFixture::get();
  const vigil::PhotometricStereo ps(f.set.sim.rig.lights);
  const cv::Rect patch(f.roi.x - 50, f.roi.y - 50, 300, 300);
  std::vector<cv::Mat> crops;
  for (const cv::Mat& im : f.set.lit) crops.push_back(im(patch));
  for (auto _ : state) {
    const vigil::NormalMap m = ps.solveImages(crops, f.set.ambient(patch), cv::Rect(50, 50, 200, 200));
    benchmark::DoNotOptimize(m.nx.data);
  }
}
BENCHMARK(BM_Classify200StageNormals)->Unit(benchmark::kMillisecond);

// Stage: the item search (bar search on rotated integral images, full-resolution mask, ends).
void BM_Classify200StageFindItem(benchmark::State& state) {
  const ClassifyFixture& f = ClassifyFixture::get();
  const vigil::RegionAnalysis v = vigil::analyseRegion({f.set.lit, f.set.ambient, f.set.sim.rig.lights}, f.roi);
  cv::Mat colour;
  f.set.ambient(v.patch).copyTo(colour);
  for (auto _ : state) {
    const vigil::ItemRegion item = vigil::findItem(colour, v.normals, v.item.roi);
    benchmark::DoNotOptimize(item.axisAngleDeg);
  }
}
BENCHMARK(BM_Classify200StageFindItem)->Unit(benchmark::kMillisecond);

}  // namespace
