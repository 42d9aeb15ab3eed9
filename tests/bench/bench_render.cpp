// The simulated station's ray caster: the BVH against testing every primitive, and the live
// frame (re-casting only the walking people) against rendering the station again.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "vigil/hw/sim/renderer.h"
#include "vigil/hw/sim/sim_scene.h"

namespace {

using namespace vigil;
using namespace vigil::sim;

SimScene station(int width, int height) {
  SceneOptions o;
  o.kind = SceneKind::Station;
  o.width = width;
  o.height = height;
  o.timeSeconds = 3.0;
  return buildScene(o);
}

// Baseline: nearest hit and shadows by testing every primitive, no hierarchy.
cv::Mat bruteForceIds(const SimScene& s) {
  const Scene& scene = s.scene;
  const PinholeCamera& cam = s.camera;
  cv::Mat ids = cv::Mat::zeros(cam.height(), cam.width(), CV_8U);
  std::vector<Eigen::Vector3d> lights;
  for (const auto& l : s.rig.lights) lights.push_back(cam.fromVigilPoint(*l.position));
  double lit = 0.0;
  for (int y = 0; y < cam.height(); ++y) {
    for (int x = 0; x < cam.width(); ++x) {
      const Ray ray{cam.centre(), cam.rayDirection(x, y)};
      Hit best, h;
      best.t = 1e6;
      int bestIndex = -1;
      for (int i = 0; i < scene.size(); ++i)
        if (scene.primitive(i).intersect(ray, 1e-6, best.t, h)) best = h, bestIndex = i;
      if (bestIndex < 0) continue;
      ids.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(scene.primitive(bestIndex).objectId);
      const Eigen::Vector3d p = ray.origin + best.t * ray.direction + 1e-5 * best.normal;
      for (const Eigen::Vector3d& l : lights) {
        const Eigen::Vector3d d = (l - p).normalized();
        bool blocked = false;
        for (int i = 0; i < scene.size() && !blocked; ++i)
          blocked = scene.primitive(i).intersect(Ray{p, d}, 0.0, (l - p).norm(), h);
        lit += blocked ? 0.0 : 1.0;
      }
    }
  }
  benchmark::DoNotOptimize(lit);
  return ids;
}

void BM_CastStation(benchmark::State& state) {
  const SimScene s = station(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    GeometryBuffers b = renderGeometry(s.scene, s.camera, s.rig);
    benchmark::DoNotOptimize(b.depth.data);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(1));
}
BENCHMARK(BM_CastStation)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_CastStation_Baseline(benchmark::State& state) {
  const SimScene s = station(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  // Sanity: the baseline sees what the hierarchy sees.
  const cv::Mat fast = renderGeometry(s.scene, s.camera, s.rig).objectId;
  if (cv::countNonZero(fast != bruteForceIds(s)) != 0) state.SkipWithError("outputs differ");
  for (auto _ : state) benchmark::DoNotOptimize(bruteForceIds(s).data);
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(1));
}
BENCHMARK(BM_CastStation_Baseline)->Args({320, 240})->Iterations(1)->Unit(benchmark::kMillisecond);

// A live 640×480 frame with the walking people moved: cached static buffers + re-cast.
void BM_LiveFrame(benchmark::State& state) {
  const SimScene s = station(640, 480);
  const GeometryBuffers still = renderGeometry(s.scene, s.camera, s.rig);
  GeometryBuffers b;
  double t = 0.0;
  for (auto _ : state) {
    const Scene walkers = buildWalkers(s.options, t += 1.0 / 15.0, nullptr);
    renderWithDynamic(s.scene, still, walkers, s.camera, s.rig, b);
    const cv::Mat frame = composeFrame(b, s.rig, {true, false}, s.sensor, 1);
    benchmark::DoNotOptimize(frame.data);
  }
}
BENCHMARK(BM_LiveFrame)->Unit(benchmark::kMillisecond);

// Baseline: render the whole station again for every frame.
void BM_LiveFrame_Baseline(benchmark::State& state) {
  const SimScene s = station(640, 480);
  double t = 0.0;
  for (auto _ : state) {
    const Scene walkers = buildWalkers(s.options, t += 1.0 / 15.0, nullptr);
    const GeometryBuffers still = renderGeometry(s.scene, s.camera, s.rig);
    const GeometryBuffers b = renderWithDynamic(s.scene, still, walkers, s.camera, s.rig);
    const cv::Mat frame = composeFrame(b, s.rig, {true, false}, s.sensor, 1);
    benchmark::DoNotOptimize(frame.data);
  }
}
BENCHMARK(BM_LiveFrame_Baseline)->Unit(benchmark::kMillisecond);

}  // namespace
