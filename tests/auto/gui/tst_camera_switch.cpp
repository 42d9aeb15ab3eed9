// Switching the live camera through the whole workstation (real window, threads and
// simulated station with three cameras): the previews fill the strip, a click on a tile
// makes that camera live (status, title, strip, picture from its own scene), the region of
// the camera before is gone, and Illuminate & analyse then runs on the new camera's rig.
#include "analysis/analysis_run.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "workstation.h"
#include "qt_test_application.h"
#include "sim_station_config.h"
#include "vigil/widgets/camera/camera_strip.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/tools/roi_tool.h"

#include <gtest/gtest.h>

#include <QStatusBar>

#include <QAction>
#include <QLocale>
#include <QTest>
#include <QToolButton>

namespace {

using vigil::gui::MainWindow;

TEST(CameraSwitch, AClickOnATileMakesThatCameraLiveAndItsRigAnalyses) {
  vigil::test::ensureApplication();
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
  MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.resize(1400, 900);
  vigil::gui::LiveStation station{vigil::test::simStation("station", 1, 640, 480, 15.0, 3, true)};
  vigil::gui::AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  station.start();
  vigil::widgets::CameraStrip* strip = window.cameraStrip();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->hasSignal(); }, 60000));
  ASSERT_EQ(strip->cameraCount(), 3);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return strip->hasThumbnail(1) && strip->hasThumbnail(2); }, 30000));
  const QImage first = window.cameraView()->image();
  window.roiTool()->setRoi(QRect(300, 200, 40, 80));

  QTest::mouseClick(strip->findChild<QToolButton*>(QStringLiteral("cameraTile1")), Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil(
      [&] { return window.statusText(QStringLiteral("source")) == QLatin1String("Camera: simulated station (platform 2)"); },
      30000));
  EXPECT_EQ(strip->current(), 1);
  EXPECT_TRUE(window.windowTitle().contains(QLatin1String("platform 2")));
  EXPECT_FALSE(window.roiTool()->hasRoi()) << "the region was drawn on the first camera's picture";
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->hasSignal(); }, 30000));
  vigil::test::processEventsFor(500);
  // Another platform: another picture (people, textures), not the first camera's.
  const QImage second = window.cameraView()->image();
  ASSERT_EQ(second.size(), first.size());
  int differing = 0;
  for (int y = 0; y < second.height(); y += 8)
    for (int x = 0; x < second.width(); x += 8) differing += second.pixel(x, y) != first.pixel(x, y);
  EXPECT_GT(differing, (second.width() / 8) * (second.height() / 8) / 4);

  // Illuminate & analyse on the new camera, on its held item (where its lights are aimed:
  // elsewhere a light frame may not show its light well enough, and the sequence refuses).
  QRect item;
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::heldItemFound, &window,
                   [&](const QRect& box) { item = box; });
  QMetaObject::invokeMethod(station.worker(), &vigil::gui::CaptureWorker::findHeldItem, Qt::QueuedConnection);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !item.isEmpty(); }, 10000));
  window.roiTool()->setRoi(item.adjusted(-item.width() / 5 - 2, -item.height() / 5 - 2, item.width() / 5 + 2,
                                         item.height() / 5 + 2));
  bool shown = false, ok = false;
  QObject::connect(&window, &MainWindow::analysisShown, &window, [&](bool succeeded) {
    shown = true;
    ok = succeeded;
  });
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.analyseAction()->isEnabled(); }, 10000));
  window.analyseAction()->trigger();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return shown; }, 30000));
  EXPECT_TRUE(ok) << window.statusBar()->currentMessage().toStdString();
  station.stop();
}

}  // namespace
