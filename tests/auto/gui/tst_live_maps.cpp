// Live normals through the real threads on the simulated knife scene: with a region set,
// the capture worker cycles the lights, the maps worker solves each completed set off the
// GUI thread and the window shows the region's maps and needles; switching Live normals off
// stops the cycle with every light off. The maps worker alone: the exact ground truth of a
// rendered set, and only the newest set kept when the GUI does not keep up.
#include "station/live_maps.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "analysis/analysis_run.h"
#include "workstation.h"
#include "qt_test_application.h"
#include "sim_station_config.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/photometric/photometric_stereo.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/overlays/needle_overlay.h"
#include "vigil/widgets/analysis/normal_map_view.h"
#include "vigil/widgets/tools/roi_tool.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QSignalSpy>
#include <QThread>

#include <cmath>

namespace {

using vigil::gui::CapturedSet;
using vigil::gui::LiveMap;
using vigil::gui::LiveMapsWorker;

class LiveMapsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
};

vigil::hw::StationConfig knifeScene() { return vigil::test::simStation("knife", 3); }

TEST_F(LiveMapsTest, TheRegionGetsLiveMapsWhileTheLightsCycle) {
  vigil::gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  vigil::gui::LiveStation station(knifeScene());
  vigil::gui::AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  bool light1 = false, light2 = false, ambient = false;
  QVector<bool> last;
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::lightsChanged, &window,
                   [&](const QVector<bool>& s) {
                     last = s;
                     if (s.size() == 2) {
                       light1 |= s[0] && !s[1];
                       light2 |= s[1] && !s[0];
                       ambient |= !s[0] && !s[1];
                     }
                   });
  QRect item;
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::heldItemFound, &window,
                   [&](const QRect& box) { item = box; });
  window.show();
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->hasSignal(); }, 60000));
  QMetaObject::invokeMethod(station.worker(), &vigil::gui::CaptureWorker::findHeldItem,
                            Qt::QueuedConnection);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !item.isNull(); }, 10000));
  EXPECT_TRUE(window.liveAction()->isChecked());
  EXPECT_EQ(window.liveMapsShown(), 0u);

  window.roiTool()->setRoi(item);
  EXPECT_EQ(window.liveRegion(), item);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.liveMapsShown() >= 8; }, 30000));
  EXPECT_TRUE(light1 && light2 && ambient);
  const vigil::widgets::NormalMapView* view = window.liveMapView();
  ASSERT_TRUE(view->hasMaps());
  EXPECT_EQ(view->panelCount(), 3);  // two lights: N_x, N_z, albedo
  EXPECT_EQ(view->panelImage(0).size(), item.size());
  EXPECT_TRUE(window.needleOverlay()->hasContent());
  EXPECT_EQ(window.needleOverlay()->imageRect(), item);
  EXPECT_TRUE(window.statusText("maps").contains(QStringLiteral("maps/s")));
  EXPECT_GT(window.liveMapsPerSecond(), 0.0);

  // The needles follow their action.
  window.needlesAction()->trigger();
  EXPECT_FALSE(window.needleOverlay()->isVisible());
  window.needlesAction()->trigger();
  EXPECT_TRUE(window.needleOverlay()->isVisible());

  // Off: the cycle stops with every light off and the maps go.
  window.liveAction()->trigger();
  EXPECT_TRUE(window.liveRegion().isEmpty());
  EXPECT_FALSE(window.liveMapView()->hasMaps());
  EXPECT_FALSE(window.needleOverlay()->hasContent());
  ASSERT_TRUE(vigil::test::waitUntil([&] { return last.size() == 2 && !last[0] && !last[1]; }, 5000));
  vigil::test::processEventsFor(400);
  EXPECT_FALSE(window.liveMapView()->hasMaps());
  ASSERT_EQ(last.size(), 2);
  EXPECT_FALSE(last[0] || last[1]);
  station.stop();
}

CapturedSet boardSet(vigil::sim::RenderedSet* rendered) {
  vigil::sim::SceneOptions options;
  options.kind = vigil::sim::SceneKind::Board;
  options.width = 320;
  options.height = 240;
  options.noiseSigma = 0.0;
  *rendered = vigil::sim::renderSet(options);
  CapturedSet set;
  set.ambient = rendered->ambient;
  set.lit = rendered->lit;
  set.lights = rendered->sim.rig.lights;
  set.focalPx = rendered->sim.camera.intrinsics().fx;
  return set;
}

TEST_F(LiveMapsTest, TheWorkerSolvesTheRegionOfTheSetItIsGiven) {
  vigil::sim::RenderedSet rendered;
  const CapturedSet set = boardSet(&rendered);
  LiveMapsWorker worker;
  QThread thread;
  worker.moveToThread(&thread);
  thread.start();
  QSignalSpy ready(&worker, &LiveMapsWorker::mapReady);
  worker.submit(set, 1);  // no region yet: ignored
  vigil::test::processEventsFor(200);
  EXPECT_EQ(ready.count(), 0);

  const QRect roi(40, 30, 240, 180);
  worker.setRoi(roi);
  worker.submit(set, 2);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == 1; }, 20000));
  const auto map = ready.at(0).at(0).value<LiveMap>();
  EXPECT_EQ(map.serial, 2u);
  EXPECT_EQ(map.roi, roi);
  ASSERT_EQ(map.map.nx.cols, roi.width());
  ASSERT_EQ(map.map.nx.rows, roi.height());
  // Against the renderer's exact normals, where both are valid.
  const cv::Mat& gtN = rendered.buffers.normals;
  double sum = 0;
  int n = 0;
  for (int y = 0; y < roi.height(); y += 3)
    for (int x = 0; x < roi.width(); x += 3) {
      if (!map.map.mask.at<uchar>(y, x)) continue;
      const cv::Vec3f g = gtN.at<cv::Vec3f>(roi.y() + y, roi.x() + x);
      const double gxz = std::hypot(g[0], g[2]);
      if (gxz < 0.5) continue;
      const double dot = (map.map.nx.at<float>(y, x) * g[0] + map.map.nz.at<float>(y, x) * g[2]) / gxz;
      sum += std::acos(std::min(1.0, dot)) * 180.0 / M_PI;
      ++n;
    }
  ASSERT_GT(n, 500);
  EXPECT_LT(sum / n, 5.0);

  // The GUI never acknowledges: after kMaxMapsInFlight maps the rest are dropped.
  for (quint64 s = 3; s < 12; ++s) {
    worker.submit(set, s);
    vigil::test::processEventsFor(30);
  }
  vigil::test::processEventsFor(2000);
  EXPECT_EQ(ready.count(), LiveMapsWorker::kMaxMapsInFlight);
  EXPECT_GT(worker.dropped(), 0u);
  worker.acknowledge();
  worker.acknowledge();
  worker.submit(set, 20);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == 3; }, 20000));
  EXPECT_EQ(ready.at(2).at(0).value<LiveMap>().serial, 20u);
  thread.quit();
  thread.wait();
}

}  // namespace

namespace {

// Near lights (the station): the crop the worker solves keeps the whole frame's pinhole, so
// its maps equal the whole frame's inside the region, wherever the region is.
TEST_F(LiveMapsTest, ACropKeepsTheNearLightsGeometryOfTheWholeFrame) {
  vigil::sim::SceneOptions options;
  options.kind = vigil::sim::SceneKind::Station;
  options.width = 320;
  options.height = 240;
  const vigil::sim::RenderedSet rendered = vigil::sim::renderSet(options);
  ASSERT_TRUE(rendered.sim.rig.lights.front().position.has_value());
  CapturedSet set;
  set.ambient = rendered.ambient;
  set.lit = rendered.lit;
  set.lights = rendered.sim.rig.lights;
  set.focalPx = rendered.sim.camera.intrinsics().fx;
  set.nearDistance = 6.0;
  vigil::PhotometricOptions whole = vigil::PhotometricOptions::policy();  // the workstation's solve
  whole.focalPx = set.focalPx;
  whole.nearDistance = set.nearDistance;
  const vigil::NormalMap full =
      vigil::PhotometricStereo(set.lights, whole).solveImages(set.lit, set.ambient);

  LiveMapsWorker worker;
  QThread thread;
  worker.moveToThread(&thread);
  thread.start();
  QSignalSpy ready(&worker, &LiveMapsWorker::mapReady);
  const QRect regions[] = {QRect(220, 150, 60, 50), QRect(10, 12, 40, 30), QRect(150, 100, 30, 60)};
  quint64 serial = 0;
  for (const QRect& roi : regions) {
    worker.setRoi(roi);
    worker.submit(set, ++serial);
    ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == int(serial); }, 20000));
    worker.acknowledge();
    const auto map = ready.back().at(0).value<LiveMap>();
    ASSERT_EQ(map.roi, roi);
    const cv::Rect r(roi.x(), roi.y(), roi.width(), roi.height());
    EXPECT_EQ(cv::norm(map.map.mask, full.mask(r), cv::NORM_INF), 0.0);
    EXPECT_LT(cv::norm(map.map.nx, full.nx(r), cv::NORM_INF), 1e-4);
    EXPECT_LT(cv::norm(map.map.nz, full.nz(r), cv::NORM_INF), 1e-4);
  }
  thread.quit();
  thread.wait();
}

}  // namespace
