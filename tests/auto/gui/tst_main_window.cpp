// MainWindow: settings round trip (in a private folder), default size, what it shows of the
// station, frames and lights, and the requests it sends.
#include "window/main_window.h"
#include "window/text_size.h"
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_strip.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/station/light_panel.h"
#include "vigil/widgets/analysis/normal_map_view.h"
#include "vigil/widgets/tools/roi_tool.h"
#include "vigil/widgets/station/station_panel.h"
#include "vigil/widgets/analysis/verdict_panel.h"

#include <gtest/gtest.h>

#include <cmath>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

namespace {

using vigil::gui::MainWindow;

class MainWindowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vigil::test::ensureApplication();
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
  }
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    // Every QSettings of this test lives in dir_, never in the user's configuration.
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.path());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QCoreApplication::setOrganizationName(QStringLiteral("VigilTest"));
    QCoreApplication::setApplicationName(QStringLiteral("main-window-test"));
  }
  QSettings settings() const {
    return QSettings(QSettings::IniFormat, QSettings::UserScope, QStringLiteral("VigilTest"),
                     QStringLiteral("main-window-test"));
  }
  QTemporaryDir dir_;
};

vigil::widgets::StationInfo stationInfo() {
  vigil::widgets::StationInfo info;
  info.sourceName = QStringLiteral("simulated station");
  info.scene = QStringLiteral("station");
  info.seed = 3;
  info.frameSize = QSize(64, 48);
  info.nominalFps = 15.0;
  info.lightCount = 2;
  info.calibrated = true;  // commissioned
  info.focalPx = 500.0;
  info.cameraHeightM = 3.0;
  return info;
}

// A camera without a calibration says so in the status bar and the station panel.
TEST_F(MainWindowTest, AnUncalibratedCameraSaysSo) {
  MainWindow window;
  vigil::widgets::StationInfo info = stationInfo();
  info.calibrated = false;
  window.showStation(info);
  EXPECT_EQ(window.statusText(QStringLiteral("source")), QStringLiteral("Camera: simulated station (uncalibrated)"));
  info.calibrated = true;
  window.showStation(info);
  EXPECT_EQ(window.statusText(QStringLiteral("source")), QStringLiteral("Camera: simulated station"));
}

// The zones the live camera watches are in the station panel; a zones file that cannot be
// used is said in the status bar too, and in red in the panel.
TEST_F(MainWindowTest, TheWatchedZonesAndAZonesFileFaultAreShown) {
  MainWindow window;
  window.showStation(stationInfo());
  window.showZonesChoice(QStringLiteral("simulated station"), QStringLiteral("2 zones from platform.json"), QString());
  EXPECT_EQ(window.stationPanel()->fieldText(QStringLiteral("zones")), QStringLiteral("2 zones from platform.json"));
  EXPECT_FALSE(window.stationPanel()->zonesProblem());
  const QString problem = QStringLiteral("The zones file platform.json of camera simulated station cannot be used");
  window.showZonesChoice(QStringLiteral("simulated station"), QStringLiteral("none: platform.json cannot be used"),
                         problem);
  EXPECT_EQ(window.stationPanel()->fieldText(QStringLiteral("zones")), QStringLiteral("none: platform.json cannot be used"));
  EXPECT_TRUE(window.stationPanel()->zonesProblem());
  EXPECT_EQ(window.statusBar()->currentMessage(), problem);
}

TEST_F(MainWindowTest, DefaultSizeWithoutSettings) {
  MainWindow window;
  EXPECT_EQ(window.size(), MainWindow::defaultSize());
  EXPECT_EQ(MainWindow::defaultSize(), QSize(1280, 800));
  QSettings empty = settings();
  EXPECT_FALSE(window.restoreSettings(empty));
  EXPECT_EQ(window.size(), QSize(1280, 800));
}

TEST_F(MainWindowTest, SettingsRoundTrip) {
  // The offscreen screen is 800×600: restoreGeometry() keeps windows on screen, so use a
  // size that fits.
  {
    MainWindow window;
    window.resize(760, 520);
    window.show();
    window.stationDock()->hide();
    window.removeDockWidget(window.lightsDock());
    window.addDockWidget(Qt::LeftDockWidgetArea, window.lightsDock());
    window.lightsDock()->show();
    QCoreApplication::processEvents();
    QSettings s = settings();
    window.saveSettings(s);
  }
  EXPECT_TRUE(QFileInfo::exists(dir_.filePath(QStringLiteral("VigilTest/main-window-test.ini"))));
  {
    QSettings s = settings();
    EXPECT_TRUE(s.contains(MainWindow::kGeometryKey));
    EXPECT_TRUE(s.contains(MainWindow::kStateKey));
    MainWindow window;
    EXPECT_TRUE(window.restoreSettings(s));
    window.show();
    QCoreApplication::processEvents();
    EXPECT_EQ(window.size(), QSize(760, 520));
    EXPECT_TRUE(window.stationDock()->isHidden());
    EXPECT_FALSE(window.lightsDock()->isHidden());
    EXPECT_EQ(window.dockWidgetArea(window.lightsDock()), Qt::LeftDockWidgetArea);
  }
}

// View > Larger / Smaller / Normal text: the application's font scales in steps of 10 %
// within 80 … 200 %, the scale is saved and applied again at the next start.
TEST_F(MainWindowTest, TextSizeScalesTheFontAndIsKept) {
  using vigil::gui::TextSize;
  TextSize::setScale(1.0);
  // Points where the platform gives them, else pixels (the offscreen platform), rounded.
  const bool points = QApplication::font().pointSizeF() > 0;
  auto size = [points] {
    const QFont f = QApplication::font();
    return points ? f.pointSizeF() : static_cast<double>(f.pixelSize());
  };
  const double tol = points ? 0.05 : 0.6;
  const double base = size();
  ASSERT_GT(base, 0.0);
  vigil::gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  QAction* larger = window.findChild<QAction*>(QStringLiteral("largerTextAction"));
  QAction* smaller = window.findChild<QAction*>(QStringLiteral("smallerTextAction"));
  QAction* normal = window.findChild<QAction*>(QStringLiteral("normalTextAction"));
  ASSERT_TRUE(larger && smaller && normal);
  larger->trigger();
  larger->trigger();
  EXPECT_NEAR(size(), base * 1.2, tol);
  EXPECT_NEAR(TextSize::kScale.value(), 1.2, 1e-9);
  for (int i = 0; i < 20; ++i) larger->trigger();
  EXPECT_NEAR(TextSize::scale(), TextSize::kMax, 1e-9);
  EXPECT_FALSE(larger->isEnabled());
  for (int i = 0; i < 30; ++i) smaller->trigger();
  EXPECT_NEAR(TextSize::scale(), TextSize::kMin, 1e-9);
  TextSize::kScale.setValue(1.5);
  TextSize::applySaved();  // the next start
  EXPECT_NEAR(size(), base * 1.5, tol);
  normal->trigger();
  EXPECT_NEAR(size(), base, 1e-6);
  TextSize::kScale.setValue(std::nan(""));  // a corrupt value: the normal size
  TextSize::applySaved();
  EXPECT_NEAR(TextSize::scale(), 1.0, 1e-9);
}

TEST_F(MainWindowTest, ClosingSavesToTheApplicationSettings) {
  {
    MainWindow window;
    window.resize(700, 500);
    window.show();
    window.close();
  }
  QSettings s = settings();
  EXPECT_TRUE(s.contains(MainWindow::kGeometryKey));

  s.clear();
  s.sync();
  {
    MainWindow window;
    window.setSavesSettingsOnClose(false);
    window.show();
    window.close();
  }
  QSettings after = settings();
  EXPECT_FALSE(after.contains(MainWindow::kGeometryKey));
}

TEST_F(MainWindowTest, CorruptSettingsFallBackOnTheDefaults) {
  QSettings s = settings();
  s.setValue(MainWindow::kGeometryKey, QByteArray("not a geometry"));
  s.setValue(MainWindow::kStateKey, QByteArray("nor a state"));
  MainWindow window;
  EXPECT_FALSE(window.restoreSettings(s));
  EXPECT_EQ(window.size(), QSize(1280, 800));
}

TEST_F(MainWindowTest, ShowsTheStationFramesAndLights) {
  MainWindow window;
  window.show();
  EXPECT_TRUE(window.statusText(QStringLiteral("source")).contains(QLatin1String("connecting")));
  window.showStation(stationInfo());
  EXPECT_EQ(window.statusText(QStringLiteral("source")),
            QStringLiteral("Camera: simulated station"));
  EXPECT_TRUE(window.windowTitle().contains(QLatin1String("simulated station")));
  EXPECT_EQ(window.stationPanel()->fieldText(QStringLiteral("seed")), QStringLiteral("3"));

  QSignalSpy accepted(&window, &MainWindow::frameAccepted);
  QImage frame(64, 48, QImage::Format_RGB32);
  frame.fill(QColor(200, 40, 40));
  const qint64 second = 1000000000;
  for (int k = 1; k <= 5; ++k) window.showFrame(frame, static_cast<quint64>(k), k * second / 10);
  EXPECT_EQ(accepted.count(), 5);
  EXPECT_EQ(window.statusText(QStringLiteral("frame")), QStringLiteral("Frame 5"));
  EXPECT_EQ(window.statusText(QStringLiteral("fps")), QStringLiteral("10.0 fps"));
  EXPECT_TRUE(window.cameraView()->hasSignal());

  window.showLightStates({true, false});
  EXPECT_EQ(window.statusText(QStringLiteral("lights")), QStringLiteral("Lights: 1 on · 2 off"));
  EXPECT_EQ(window.lightPanel()->lightCount(), 2);

  window.showSourceError(QStringLiteral("stream lost"));
  EXPECT_FALSE(window.cameraView()->hasSignal());
  EXPECT_EQ(window.statusText(QStringLiteral("fps")), QStringLiteral("— fps"));
}

QAction* findAction(QMenuBar* bar, const QString& text) {
  for (QAction* menu : bar->actions())
    if (menu->menu())
      for (QAction* action : menu->menu()->actions())
        if (action->text().remove(QLatin1Char('&')) == text) return action;
  return nullptr;
}

TEST_F(MainWindowTest, MenusAndShortcuts) {
  MainWindow window;
  QStringList menus;
  for (QAction* menu : window.menuBar()->actions()) menus << menu->text().remove(QLatin1Char('&'));
  EXPECT_EQ(menus, (QStringList{QStringLiteral("File"), QStringLiteral("Edit"),
                                QStringLiteral("View"), QStringLiteral("Lights"),
                                QStringLiteral("Analysis"), QStringLiteral("Help")}));
  QAction* quit = findAction(window.menuBar(), QStringLiteral("Quit"));
  ASSERT_NE(quit, nullptr);
  EXPECT_EQ(quit->shortcut(), QKeySequence(QStringLiteral("Ctrl+Q")));
  QAction* shot = findAction(window.menuBar(), QStringLiteral("Save screenshot…"));
  ASSERT_NE(shot, nullptr);
  EXPECT_EQ(shot->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+S")));
  QAction* fullScreen = findAction(window.menuBar(), QStringLiteral("Full screen"));
  ASSERT_NE(fullScreen, nullptr);
  EXPECT_EQ(fullScreen->shortcut(), QKeySequence(QStringLiteral("F11")));
  QAction* allOff = findAction(window.menuBar(), QStringLiteral("All off"));
  ASSERT_NE(allOff, nullptr);
  EXPECT_EQ(allOff->shortcut(), QKeySequence(QStringLiteral("Ctrl+0")));
  EXPECT_FALSE(allOff->isEnabled());  // no lights yet
  EXPECT_NE(findAction(window.menuBar(), QStringLiteral("Lights panel")), nullptr);
  EXPECT_NE(findAction(window.menuBar(), QStringLiteral("Station panel")), nullptr);
  EXPECT_NE(findAction(window.menuBar(), QStringLiteral("About Vigil")), nullptr);
}

TEST_F(MainWindowTest, LightActionsAskAndShowTheConfirmedState) {
  MainWindow window;
  window.showLightStates({false, false});
  QSignalSpy toggles(&window, &MainWindow::lightToggleRequested);
  QSignalSpy allOff(&window, &MainWindow::allLightsOffRequested);
  QAction* light2 = findAction(window.menuBar(), QStringLiteral("Light 2"));
  ASSERT_NE(light2, nullptr);
  EXPECT_EQ(light2->shortcut(), QKeySequence(QStringLiteral("Ctrl+2")));
  light2->trigger();
  ASSERT_EQ(toggles.count(), 1);
  EXPECT_EQ(toggles.at(0).at(0).toInt(), 2);
  EXPECT_TRUE(toggles.at(0).at(1).toBool());
  EXPECT_FALSE(light2->isChecked());  // not confirmed yet
  window.showLightStates({false, true});
  EXPECT_TRUE(light2->isChecked());
  findAction(window.menuBar(), QStringLiteral("All off"))->trigger();
  EXPECT_EQ(allOff.count(), 1);
}

TEST_F(MainWindowTest, ScreenshotIsTheWholeWindow) {
  MainWindow window;
  window.resize(1100, 700);
  window.show();
  QImage frame(64, 48, QImage::Format_RGB32);
  frame.fill(QColor(0, 200, 0));
  window.showFrame(frame, 1, 0);
  const QImage shot = window.screenshot();
  EXPECT_EQ(shot.size(), QSize(1100, 700) * shot.devicePixelRatio());
  // The green frame is in the centre of the camera view.
  const QWidget* view = window.cameraView();
  const QPoint centre = view->mapTo(&window, view->rect().center());
  EXPECT_EQ(shot.pixel(centre), qRgb(0, 200, 0));

  QString error;
  EXPECT_FALSE(window.saveScreenshot(dir_.filePath(QStringLiteral("missing/x.png")), &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_TRUE(window.saveScreenshot(dir_.filePath(QStringLiteral("x.png")), &error));
  EXPECT_EQ(QImage(dir_.filePath(QStringLiteral("x.png"))).width(), 1100);
}

}  // namespace

namespace {

// Illuminate & analyse waits for a region; results and failures show in the docks.
TEST_F(MainWindowTest, AnalyseNeedsARegionAndShowsResultsAndFailures) {
  MainWindow window;
  window.resize(1280, 800);
  vigil::widgets::StationInfo info;
  info.sourceName = QStringLiteral("simulated station");
  info.frameSize = QSize(640, 480);
  info.lightCount = 2;
  info.calibrated = true;
  window.showStation(info);
  QImage frame(640, 480, QImage::Format_RGB32);
  frame.fill(Qt::gray);
  window.showFrame(frame, 1, 0);
  EXPECT_FALSE(window.analyseAction()->isEnabled());
  QSignalSpy requested(&window, &MainWindow::analysisRequested);
  window.analyse();
  EXPECT_EQ(requested.count(), 0);

  window.roiTool()->setRoi(QRect(100, 120, 40, 60));
  EXPECT_TRUE(window.analyseAction()->isEnabled());
  EXPECT_TRUE(window.analyseAction()->shortcuts().contains(QKeySequence(QStringLiteral("Ctrl+I"))));
  window.analyseAction()->trigger();
  ASSERT_EQ(requested.count(), 1);
  EXPECT_EQ(requested.at(0).at(0).toRect(), QRect(100, 120, 40, 60));

  window.showAnalysisStarted();
  EXPECT_FALSE(window.analyseAction()->isEnabled());
  EXPECT_TRUE(window.cancelAnalysisAction()->isEnabled());

  // Normal maps alone (no analysis behind them): the maps, and no verdict.
  vigil::gui::AnalysisResult result;
  result.roi = QRect(100, 120, 40, 60);
  result.map.nx = cv::Mat(60, 40, CV_32F, cv::Scalar(0.5f));
  result.map.nz = cv::Mat(60, 40, CV_32F, cv::Scalar(0.8f));
  result.map.albedo = cv::Mat(60, 40, CV_32F, cv::Scalar(0.6f));
  result.map.mask = cv::Mat(60, 40, CV_8U, cv::Scalar(255));
  result.validFraction = 1.0;
  QSignalSpy shown(&window, &MainWindow::analysisShown);
  window.showAnalysisResult(result);
  ASSERT_EQ(shown.count(), 1);
  EXPECT_TRUE(shown.at(0).at(0).toBool());
  EXPECT_TRUE(window.normalMapView()->hasMaps());
  EXPECT_EQ(window.normalMapView()->panelCount(), 3);
  EXPECT_NE(window.verdictPanel()->state(), vigil::widgets::VerdictPanel::State::Shown);
  EXPECT_NE(window.verdictPanel()->verdictText(), QStringLiteral("KNIFE"));
  EXPECT_TRUE(window.analyseAction()->isEnabled());

  // With the engine's analysis, the verdict in its colour.
  auto analysis = std::make_shared<vigil::RegionAnalysis>();
  analysis->verdict.label = vigil::VerdictLabel::Knife;
  analysis->verdict.confidence = 0.9;
  analysis->verdict.reasonCode = vigil::VerdictReason::Decided;
  analysis->fit.best = vigil::ShapeKind::Cuboid;
  result.analysis = analysis;
  window.showAnalysisResult(result);
  EXPECT_EQ(window.verdictPanel()->verdictText(), QStringLiteral("KNIFE"));
  EXPECT_EQ(window.verdictPanel()->verdictColour(),
            vigil::widgets::VerdictPanel::colourFor(vigil::VerdictLabel::Knife));
  EXPECT_TRUE(window.verdictPanel()->detailText().contains(QStringLiteral("flat like a blade")));
  EXPECT_FALSE(window.verdictPanel()->profileChart()->hasProfiles());
  // With the profile across the item: the measured curves and the templates' on the chart.
  vigil::CrossProfile& profile = analysis->fit.profile;
  profile.offset = {-1.0, 0.0, 1.0};
  profile.measuredNx = {-0.5, 0.0, 0.5};
  profile.measuredNz = {0.8, 1.0, 0.8};
  profile.templateNx[vigil::ShapeKind::Prism] = {-0.7, 0.7, 0.7};
  profile.templateNz[vigil::ShapeKind::Prism] = {0.7, 0.7, 0.7};
  window.showAnalysisResult(result);
  EXPECT_TRUE(window.verdictPanel()->profileChart()->hasProfiles());
  EXPECT_EQ(window.verdictPanel()->profileChart()->seriesCount(0), 2);

  // A failure clears the maps and says why.
  window.showAnalysisFailure(QStringLiteral("Capture failed: light 2 stuck"), false);
  EXPECT_FALSE(window.normalMapView()->hasMaps());
  EXPECT_EQ(window.normalMapView()->placeholder(), QStringLiteral("Capture failed: light 2 stuck"));
  EXPECT_EQ(window.verdictPanel()->state(), vigil::widgets::VerdictPanel::State::Failed);
  EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("light 2 stuck")));
}

}  // namespace

namespace {

// The strip of the station's cameras: a tile per camera, a click on another asks for it
// (not while an analysis runs), and when it is live the region and overlays of the camera
// before are gone while the other tiles show previews.
TEST_F(MainWindowTest, TheCameraStripSwitchesTheLiveCamera) {
  MainWindow window;
  window.resize(1280, 800);
  window.show();
  vigil::widgets::StationInfo info = stationInfo();
  info.frameSize = QSize(640, 480);
  info.cameras = {QStringLiteral("simulated station"), QStringLiteral("simulated station (platform 2)"),
                  QStringLiteral("simulated station (platform 3)")};
  window.showStation(info);
  vigil::widgets::CameraStrip* strip = window.cameraStrip();
  ASSERT_EQ(strip->cameraCount(), 3);
  EXPECT_EQ(strip->current(), 0);
  EXPECT_TRUE(strip->tileText(1).contains(QLatin1String("waiting for a preview")));
  QImage preview(80, 60, QImage::Format_RGB32);
  preview.fill(Qt::darkGreen);
  window.showPreview(2, preview);
  EXPECT_TRUE(strip->hasThumbnail(2));
  EXPECT_TRUE(strip->tileText(2).contains(QLatin1String("preview")));
  window.showPreview(0, preview);  // the live camera's tile shows its live frames instead
  EXPECT_FALSE(strip->hasThumbnail(0));

  QImage frame(640, 480, QImage::Format_RGB32);
  frame.fill(Qt::gray);
  window.showFrame(frame, 1, 0);
  window.roiTool()->setRoi(QRect(100, 120, 40, 60));
  QSignalSpy switchRequested(&window, &MainWindow::cameraSwitchRequested);
  auto* tile = strip->findChildren<QToolButton*>().value(2);
  ASSERT_NE(tile, nullptr);
  QTest::mouseClick(tile, Qt::LeftButton);
  ASSERT_EQ(switchRequested.count(), 1);
  EXPECT_EQ(switchRequested.front().front().toInt(), 2);
  EXPECT_FALSE(window.analyseAction()->isEnabled()) << "the region lies on the old camera's picture";
  QSignalSpy analysisRequested(&window, &MainWindow::analysisRequested);
  window.analyse();
  EXPECT_EQ(analysisRequested.count(), 0);

  // The worker reports camera 3 live.
  info.sourceName = info.cameras[2];
  info.cameraIndex = 2;
  window.showStation(info);
  EXPECT_EQ(strip->current(), 2);
  EXPECT_FALSE(window.roiTool()->hasRoi()) << "the region was drawn on the camera before";
  EXPECT_EQ(window.statusText(QStringLiteral("source")), QStringLiteral("Camera: simulated station (platform 3)"));
  EXPECT_TRUE(strip->tileText(0).contains(QLatin1String("preview")));

  // Refused by the station (the commissioning window has it): the strip marks the live one.
  QTest::mouseClick(strip->findChildren<QToolButton*>().value(1), Qt::LeftButton);
  EXPECT_EQ(switchRequested.count(), 2);
  window.showCameraSwitchRefused(QStringLiteral("the commissioning window is open"));
  EXPECT_EQ(strip->current(), 2);

  // The keyboard's way: View > Live camera, Alt+N.
  QMenu* cameras = window.findChild<QMenu*>(QStringLiteral("camerasMenu"));
  ASSERT_NE(cameras, nullptr);
  ASSERT_EQ(cameras->actions().size(), 3);
  EXPECT_EQ(cameras->actions()[0]->shortcut(), QKeySequence(QStringLiteral("Alt+1")));
  EXPECT_EQ(cameras->actions()[1]->text().remove(u'&'), QStringLiteral("Camera 2: simulated station (platform 2)"));
  EXPECT_TRUE(cameras->actions()[2]->isChecked());
  cameras->actions()[0]->trigger();
  ASSERT_EQ(switchRequested.count(), 3);
  EXPECT_EQ(switchRequested.back().front().toInt(), 0);
  EXPECT_TRUE(cameras->actions()[2]->isChecked()) << "the live one until the worker reports another";
  EXPECT_FALSE(cameras->actions()[0]->isChecked());

  // While an analysis runs, no switch is asked for.
  window.showAnalysisStarted();  // as AnalysisRun reports it
  ASSERT_TRUE(window.analysisRunning());
  QTest::mouseClick(strip->findChildren<QToolButton*>().value(0), Qt::LeftButton);
  EXPECT_EQ(switchRequested.count(), 3);
  EXPECT_EQ(strip->current(), 2);
}

}  // namespace

namespace {

// The Camera health dock lists what the cameras reported (the live rig and the previews).
TEST_F(MainWindowTest, CameraHealthRecordsFillTheTable) {
  MainWindow window;
  window.show();
  window.findChild<QDockWidget*>(QStringLiteral("cameraHealthDock"))->raise();
  QCoreApplication::processEvents();
  vigil::hw::CameraHealth offline;
  offline.camera = "IP camera 1";
  offline.offlineSince = std::chrono::system_clock::now();
  window.showCameraHealthRecord(1, offline);
  auto* table = window.findChild<vigil::widgets::CameraHealthTable*>();
  ASSERT_NE(table, nullptr);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return table->rowCount() == 2; }, 5000));
  ASSERT_NE(table->item(1, vigil::widgets::CameraHealthTable::Camera), nullptr);
  EXPECT_EQ(table->item(1, vigil::widgets::CameraHealthTable::Camera)->text(), QStringLiteral("IP camera 1"));
  window.showCameraHealthRecord(99, offline);  // beyond any station: ignored
  EXPECT_EQ(table->rowCount(), 2);
}

}  // namespace
