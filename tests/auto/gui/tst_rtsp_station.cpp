// An IP camera in the workstation, against a real RTSP server (GStreamer's, serving a
// picture of the simulated station at 15 fps): the station file's rtsp:// camera is live
// through the OpenCV source; the server is killed: the camera's tile goes red ("offline
// since …") and an offline event with its time is raised for the audit trail; the server
// comes back on the same port: the camera reconnects on its own, its tile is green again and
// an online event follows.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <QTest>

#include "analysis/analysis_run.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "qt_test_application.h"
#include "rtsp_fixture.h"
#include "temp_dir.h"
#include "workstation.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/widgets/camera/camera_strip.h"
#include "vigil/widgets/camera/camera_view.h"

namespace {

TEST(RtspStation, TheIpCameraGoesRedWhenTheServerDiesAndComesBackOnItsOwn) {
  vigil::test::ensureApplication();
  vigil::test::TempDir dir;
  {
    vigil::sim::SceneOptions o;
    o.width = 640;
    o.height = 480;
    ASSERT_TRUE(cv::imwrite(dir.file("frame.png"), vigil::sim::renderSet(o).ambient));
  }
  vigil::test::RtspFixture server(dir.path(), 15);
  server.start();
  vigil::hw::StationConfig config;
  vigil::hw::CameraConfig ip;
  ip.name = "platform 4 (IP camera)";
  ip.source.kind = vigil::hw::SourceKind::Url;
  ip.source.location = server.url();
  ip.lights.kind = vigil::hw::LightsKind::None;
  config.cameras.push_back(ip);

  vigil::gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  vigil::gui::LiveStation station(config);
  vigil::gui::AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  QStringList events;
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::cameraEvent, &window,
                   [&](const QString& camera, const QString& event, const QString& atUtc, const QString&) {
                     events << camera + QLatin1Char(' ') + event + QLatin1Char(' ') + atUtc;
                   });
  window.show();
  station.start();
  vigil::widgets::CameraStrip* strip = window.cameraStrip();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->hasSignal(); }, 20000));
  EXPECT_EQ(window.cameraView()->image().size(), QSize(640, 480));

  server.kill();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return strip->tileText(0).contains(QLatin1String("offline since")); }, 10000))
      << strip->tileText(0).toStdString();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !events.isEmpty(); }, 5000));
  EXPECT_TRUE(events.front().startsWith(QLatin1String("platform 4 (IP camera) offline 20"))) << events.front().toStdString();

  server.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return events.size() >= 2; }, 15000));
  EXPECT_TRUE(events[1].contains(QLatin1String(" online "))) << events[1].toStdString();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !strip->tileText(0).contains(QLatin1String("offline")); }, 10000))
      << strip->tileText(0).toStdString();
  station.stop();
}

}  // namespace
