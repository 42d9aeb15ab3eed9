// The 3D view (widgets/depth, VTK in a QOpenGLWidget) redrawing a 307,200-point cloud while
// it turns, as a drag does: BM_RotateCloud draws the reduced cloud a drag draws,
// BM_RotateCloud_Baseline the full cloud every frame. Frames per second = 1000 / the median
// ms. Needs an X display with OpenGL (Mesa's software renderer under Xvfb is the measure):
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/release/tests/bench/vigil_bench_cloud_view
#include <benchmark/benchmark.h>

#include <QApplication>
#include <random>

#include "vigil/widgets/depth/cloud_view_3d.h"

namespace {

using vigil::widgets::CloudScene;
using vigil::widgets::CloudView3D;

CloudScene kinectSizedRoom() {
  CloudScene s;
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < 640 * 480; ++i) {
    const float r = u(rng);
    if (r < 0.5f) s.points.push_back({-2.0f + 4.0f * u(rng), -1.2f, -0.8f - 2.7f * u(rng)}), s.colours.push_back({230, 25, 75});
    else if (r < 0.85f) s.points.push_back({-2.0f + 4.0f * u(rng), -1.2f + 2.5f * u(rng), -3.5f}), s.colours.push_back({60, 180, 75});
    else s.points.push_back({-2.0f + 4.0f * u(rng), -1.2f + 2.5f * u(rng), -0.8f - 2.7f * u(rng)}), s.colours.push_back({128, 128, 128});
  }
  s.frustum = {{0, 0, 0}, {-0.3f, 0.2f, -0.5f}, {0.3f, 0.2f, -0.5f}, {0.3f, -0.2f, -0.5f}, {-0.3f, -0.2f, -0.5f}};
  return s;
}

CloudView3D& view() {
  static int argc = 1;
  static char name[] = "vigil-bench";
  static char* argv[] = {name, nullptr};
  static QApplication* app = new QApplication(argc, argv);
  static CloudView3D* v = [] {
    auto* w = new CloudView3D;
    w->resize(960, 720);
    w->setScene(kinectSizedRoom());
    w->show();
    for (int i = 0; i < 50; ++i) QCoreApplication::processEvents();
    return w;
  }();
  (void)app;
  return *v;
}

void rotateFrames(benchmark::State& state, bool dragging, bool paint = true) {
  CloudView3D& v = view();
  v.setInteracting(dragging);
  for (auto _ : state) {
    v.rotate(2.0, 0.5);
    benchmark::DoNotOptimize(v.renderedImage().constBits());  // renders and reads the picture back
    if (paint) v.repaint();                                     // and shows it
  }
  if (!v.renderingAvailable()) state.SkipWithError("no OpenGL context (run under xvfb-run)");
  state.counters["points_drawn"] = v.drawnPoints();
  v.setInteracting(false);
}

void BM_RotateCloud(benchmark::State& state) { rotateFrames(state, true); }
BENCHMARK(BM_RotateCloud)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_RotateCloud_Baseline(benchmark::State& state) { rotateFrames(state, false); }
BENCHMARK(BM_RotateCloud_Baseline)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same without painting on the screen: VTK's rendering and the read-back alone.
void BM_RenderOnly(benchmark::State& state) { rotateFrames(state, true, false); }
BENCHMARK(BM_RenderOnly)->Unit(benchmark::kMillisecond)->MinTime(1.0);
void BM_RenderOnly_Baseline(benchmark::State& state) { rotateFrames(state, false, false); }
BENCHMARK(BM_RenderOnly_Baseline)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
