// Illuminate & analyse through the real capture thread on the simulated knife scene: the
// sequence runs in the capture worker (live frames pause meanwhile), the solve off the GUI
// thread, and the maps come back inside the region; cancel ends with the lights off.
#include "analysis/analysis_run.h"
#include "camera_tool_driver.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "workstation.h"
#include "vigil/widgets/analysis/normal_map_view.h"
#include "vigil/widgets/tools/roi_tool.h"
#include "vigil/widgets/analysis/verdict_panel.h"
#include "qt_test_application.h"
#include "sim_station_config.h"
#include "vigil/hw/sim/sim_scene.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QAction>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

namespace {

using vigil::gui::AnalysisResult;
using vigil::gui::AnalysisRun;
using vigil::gui::LiveStation;

vigil::hw::StationConfig knifeScene() { return vigil::test::simStation("knife", 3); }

class AnalysisRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
};

TEST_F(AnalysisRunTest, CapturesThenSolvesInsideTheRegion) {
  LiveStation station(knifeScene());
  AnalysisRun analysis(station.worker());
  QRect item;
  QVector<bool> lastLights;
  int lightReports = 0;
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::heldItemFound,
                   [&](const QRect& box) { item = box; });
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::lightsChanged,
                   [&](const QVector<bool>& s) { lastLights = s, ++lightReports; });
  bool opened = false;
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::opened, [&] { opened = true; });
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return opened; }, 60000));
  QMetaObject::invokeMethod(station.worker(), &vigil::gui::CaptureWorker::findHeldItem,
                            Qt::QueuedConnection);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !item.isNull(); }, 10000));
  EXPECT_GE(item.width(), 8);
  EXPECT_GE(item.height(), 40);

  QSignalSpy finished(&analysis, &AnalysisRun::finished);
  QSignalSpy failed(&analysis, &AnalysisRun::failed);
  QSignalSpy progress(&analysis, &AnalysisRun::progress);
  const int reportsBefore = lightReports;
  analysis.start(item);
  EXPECT_TRUE(analysis.busy());
  analysis.start(QRect(0, 0, 50, 50));  // ignored while busy
  ASSERT_TRUE(vigil::test::waitUntil([&] { return finished.count() + failed.count() > 0; }, 20000));
  ASSERT_EQ(failed.count(), 0) << failed.at(0).at(0).toString().toStdString();
  EXPECT_FALSE(analysis.busy());
  EXPECT_GE(progress.count(), 3);
  // The lights were reported at each step and end off.
  EXPECT_GE(lightReports - reportsBefore, 3);
  ASSERT_EQ(lastLights.size(), 2);
  EXPECT_FALSE(lastLights[0]);
  EXPECT_FALSE(lastLights[1]);

  const auto result = finished.at(0).at(0).value<AnalysisResult>();
  EXPECT_EQ(result.roi, item);
  EXPECT_EQ(result.map.width(), item.width());
  EXPECT_EQ(result.map.height(), item.height());
  EXPECT_GT(result.validFraction, 0.5);
  // The knife's blade faces the camera: N_z near 1 where measured.
  EXPECT_GT(cv::mean(result.map.nz, result.map.mask)[0], 0.9);
  ASSERT_TRUE(result.hasVerdict());
  {
    EXPECT_EQ(result.analysis->verdict.label, vigil::VerdictLabel::Knife);
    // The maps shown are the ones the verdict used.
    const vigil::NormalMap used = result.analysis->regionNormals();
    EXPECT_EQ(cv::norm(used.nx, result.map.nx, cv::NORM_INF), 0.0);
    // The profile across the blade, with the three templates at the same samples.
    const vigil::CrossProfile& profile = result.analysis->fit.profile;
    ASSERT_GE(profile.offset.size(), 8u);
    EXPECT_EQ(profile.measuredNx.size(), profile.offset.size());
    EXPECT_EQ(profile.measuredNz.size(), profile.offset.size());
    EXPECT_EQ(profile.templateNx.size(), 3u);
    EXPECT_EQ(profile.templateNx.at(vigil::ShapeKind::Cuboid).size(), profile.offset.size());
    const vigil::widgets::ProfileSet set = vigil::gui::profileSetOf(result);
    EXPECT_EQ(static_cast<std::size_t>(set.measuredNx.size()), profile.offset.size());
    EXPECT_EQ(set.templateNz.size(), 3);
    EXPECT_DOUBLE_EQ(set.measuredNz.front().x(), profile.offset.front());
  }
  station.stop();
}

TEST_F(AnalysisRunTest, CancelEndsWithTheLightsOff) {
  LiveStation station(knifeScene());
  AnalysisRun analysis(station.worker());
  analysis.setSettleMs(400);  // a long sequence, to cancel in the middle
  QVector<bool> lastLights;
  bool opened = false;
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::opened, [&] { opened = true; });
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::lightsChanged,
                   [&](const QVector<bool>& s) { lastLights = s; });
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return opened; }, 60000));
  QSignalSpy failed(&analysis, &AnalysisRun::failed);
  QSignalSpy finished(&analysis, &AnalysisRun::finished);
  QSignalSpy progress(&analysis, &AnalysisRun::progress);
  analysis.start(QRect(300, 200, 40, 80));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return progress.count() >= 3; }, 10000));
  analysis.cancel();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return failed.count() > 0; }, 10000));
  EXPECT_TRUE(failed.at(0).at(1).toBool());
  EXPECT_EQ(finished.count(), 0);
  vigil::test::processEventsFor(100);
  ASSERT_EQ(lastLights.size(), 2);
  EXPECT_FALSE(lastLights[0]);
  EXPECT_FALSE(lastLights[1]);
  EXPECT_FALSE(analysis.busy());
  station.stop();
}

// The window's running flag is the run's busy(): it follows started / finished / failed,
// through a cancelled analysis and a finished one, and starts no analysis of its own.
TEST_F(AnalysisRunTest, TheWindowRunsWhenTheRunIsBusy) {
  QTemporaryDir settingsDir;
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  vigil::gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  LiveStation station(knifeScene());
  AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  int checks = 0;
  QStringList mismatches;
  auto check = [&](const char* when) {
    ++checks;
    if (window.analysisRunning() != analysis.busy())
      mismatches << QStringLiteral("%1: window %2, run %3")
                        .arg(QLatin1String(when))
                        .arg(window.analysisRunning())
                        .arg(analysis.busy());
  };
  // Connected after the window's slots: checked once the window has taken each signal.
  QObject::connect(&analysis, &AnalysisRun::started, [&] { check("started"); });
  QObject::connect(&analysis, &AnalysisRun::progress, [&] { check("progress"); });
  QObject::connect(&analysis, &AnalysisRun::finished, [&] { check("finished"); });
  QObject::connect(&analysis, &AnalysisRun::failed, [&] { check("failed"); });
  QSignalSpy shown(&window, &vigil::gui::MainWindow::analysisShown);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->framesShown() >= 2; }, 60000));
  window.roiTool()->setRoi(QRect(300, 200, 40, 80));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.analyseAction()->isEnabled(); }, 10000));

  analysis.setSettleMs(400);  // long enough to cancel in the middle
  window.analyse();
  ASSERT_TRUE(window.analysisRunning());
  window.cancelAnalysisAction()->trigger();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return shown.count() >= 1; }, 10000));
  EXPECT_FALSE(shown.at(0).at(0).toBool()) << "cancelled";
  EXPECT_FALSE(window.analysisRunning());
  EXPECT_FALSE(analysis.busy());

  analysis.setSettleMs(100);
  window.analyse();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return shown.count() >= 2; }, 20000));
  EXPECT_TRUE(shown.at(1).at(0).toBool()) << "finished";
  EXPECT_FALSE(window.analysisRunning());
  EXPECT_FALSE(analysis.busy());
  EXPECT_GE(checks, 6);
  EXPECT_TRUE(mismatches.isEmpty()) << mismatches.join(QLatin1Char('\n')).toStdString();
  station.stop();
}

// The operator's flow through the real window: drag a region on the live picture, press
// Space on the picture, and the maps (and the verdict, or its absence) appear.
TEST_F(AnalysisRunTest, DragThenSpaceShowsTheMaps) {
  QTemporaryDir settingsDir;
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  vigil::gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.resize(1280, 800);
  LiveStation station(knifeScene());
  AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->framesShown() >= 2; },
                                     60000));
  EXPECT_FALSE(window.analyseAction()->isEnabled());

  window.cameraView()->setZoom(1.5);
  vigil::test::CameraToolDriver driver(window.cameraView());
  driver.drag({290, 180}, {340, 300});
  EXPECT_EQ(window.roiTool()->roi(), QRect(290, 180, 50, 120));
  EXPECT_TRUE(window.analyseAction()->isEnabled());

  QSignalSpy shown(&window, &vigil::gui::MainWindow::analysisShown);
  window.cameraView()->setFocus();
  QTest::keyClick(window.cameraView(), Qt::Key_Space);
  EXPECT_TRUE(window.analysisRunning());
  EXPECT_FALSE(window.analyseAction()->isEnabled());
  ASSERT_TRUE(vigil::test::waitUntil([&] { return shown.count() > 0; }, 20000));
  EXPECT_TRUE(shown.at(0).at(0).toBool());
  EXPECT_TRUE(window.normalMapView()->hasMaps());
  EXPECT_EQ(window.normalMapView()->panelImage(0).size(), QSize(50, 120));
  EXPECT_EQ(window.verdictPanel()->state(), vigil::widgets::VerdictPanel::State::Shown);
  // The live picture carries on afterwards.
  const quint64 before = window.cameraView()->framesShown();
  ASSERT_TRUE(vigil::test::waitUntil(
      [&] { return window.cameraView()->framesShown() >= before + 2; }, 10000));
  station.stop();
}

// The soak (issue 19) found a run without its object tree crashing in the constructor (the
// reason was written into a member not yet constructed); it must say why instead.
TEST_F(AnalysisRunTest, AMissingObjectTreeIsSaidNotACrash) {
  LiveStation station(knifeScene());
  qputenv("VIGIL_OBJECT_TREE", "/nonexistent/object_tree.yml");
  {
    AnalysisRun analysis(station.worker());
    EXPECT_TRUE(analysis.objectTreeProblem().contains(QStringLiteral("object tree")))
        << analysis.objectTreeProblem().toStdString();
  }
  qunsetenv("VIGIL_OBJECT_TREE");
  AnalysisRun analysis(station.worker());
  EXPECT_TRUE(analysis.objectTreeProblem().isEmpty()) << analysis.objectTreeProblem().toStdString();
}

TEST_F(AnalysisRunTest, ARegionOutsideThePictureIsAClearFailure) {
  vigil::gui::CapturedSet set;
  const AnalysisResult result = vigil::gui::analyseCapture(set, QRect(0, 0, 10, 10), nullptr, vigil::Progress::none());
  EXPECT_FALSE(result.error.isEmpty());
}

}  // namespace
