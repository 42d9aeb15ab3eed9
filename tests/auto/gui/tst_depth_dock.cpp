// The operator's 3D dock in the real window: Illuminate & analyse on the held item of a
// camera with a recorded depth sensor shows the region's depth points with the normals as
// needles, and says they come from the depth sensor; the View menu shows and hides it. Under
// Xvfb (gui/depth_dock_xvfb) the view draws them; VIGIL_DEPTH_DOCK_SCREENSHOT=FILE.png saves
// the window.
#include "analysis/analysis_run.h"
#include "depth_station_fixture.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "qt_test_application.h"
#include "workstation.h"

#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/depth/cloud_view_3d.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

namespace vigil {
namespace {

TEST(DepthDock, TheAnalysedRegionInThreeDimensions) {
  test::ensureApplication();
  QTemporaryDir dir;
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  hw::StationConfig config = test::commissionedStation();
  test::recordDepth(config.cameras[0], dir.filePath(QStringLiteral("depth")), 3);
  gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  gui::LiveStation station(config);
  gui::AnalysisRun analysis(station.worker());
  gui::connectWorkstation(window, station, analysis);
  QDockWidget* dock = window.analysisCloudDock()->dock();
  EXPECT_EQ(window.analysisCloudDock()->cloud().source, gui::AnalysisPointsSource::None);
  EXPECT_EQ(dock->toggleViewAction()->text(), QStringLiteral("&3D view panel"));
  window.resize(1600, 1000);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  EXPECT_TRUE(dock->isVisible());
  QSignalSpy shown(&window, &gui::MainWindow::analysisShown);
  station.start();
  ASSERT_TRUE(test::waitUntil([&] { return window.cameraView()->framesShown() >= 2; }, 60000));
  gui::startDemo(window, station);
  ASSERT_TRUE(test::waitUntil([&] { return shown.count() >= 1; }, 60000));
  ASSERT_TRUE(shown.at(0).at(0).toBool());
  const gui::AnalysisCloud& cloud = window.analysisCloudDock()->cloud();
  EXPECT_EQ(cloud.source, gui::AnalysisPointsSource::Depth);
  EXPECT_GE(cloud.scene.points.size(), 10u);
  EXPECT_GT(cloud.needles, 0);
  EXPECT_TRUE(window.analysisCloudDock()->sourceText().contains(QStringLiteral("depth sensor")))
      << window.analysisCloudDock()->sourceText().toStdString();
  if (widgets::CloudView3D* view = window.analysisCloudDock()->view(); view && view->renderingAvailable()) {
    // Under Xvfb: the points are drawn, and the picture is not one flat colour.
    const QImage image = view->renderedImage();
    EXPECT_EQ(view->drawnPoints(), static_cast<int>(cloud.scene.points.size()));
    ASSERT_FALSE(image.isNull());
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 4)
      for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
    EXPECT_GT(colours.size(), 20);
  }
  for (int k = 0; k < 5; ++k) QTest::qWait(50);  // the live picture and the dock painted
  if (const QString path = qEnvironmentVariable("VIGIL_DEPTH_DOCK_SCREENSHOT"); !path.isEmpty()) {
    EXPECT_TRUE(window.grab().save(path));
  }
  // View > 3D view panel hides and shows it.
  dock->toggleViewAction()->trigger();
  EXPECT_FALSE(dock->isVisible());
  dock->toggleViewAction()->trigger();
  EXPECT_TRUE(dock->isVisible());
  station.stop();
}

}  // namespace
}  // namespace vigil
