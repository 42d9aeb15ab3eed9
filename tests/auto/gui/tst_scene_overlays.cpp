// The scene overlays of the main window: each is toggled from View > Overlays (action,
// shortcut, overlay shown or hidden) and its state survives a restart through the settings;
// then through the real threads on the simulated station: the zone watch learns the empty
// platform, the walkers step onto the yellow band (from t = 22 s: the test steps the
// simulated world's clock there instead of waiting for it) and the alarm reaches the window
// (list, status line, red zone), and the VPs and clusters come back when asked.
#include "analysis/analysis_run.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "window/scene_overlays.h"
#include "workstation.h"
#include "qt_test_application.h"
#include "sim_station_config.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/overlays/cluster_overlay.h"
#include "vigil/widgets/overlays/needle_overlay.h"
#include "vigil/widgets/overlays/vp_overlay.h"
#include "vigil/widgets/alarms/zone_alarm_list.h"
#include "vigil/widgets/overlays/zone_overlay.h"

#include <gtest/gtest.h>

#include "vigil/hw/sim/sim_clock.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/record/scene_evidence.h"

#include <QAction>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <atomic>

namespace {

using vigil::gui::MainWindow;
using vigil::gui::SceneOverlays;

class SceneOverlaysTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vigil::test::ensureApplication();
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
  }
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.path());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QCoreApplication::setOrganizationName(QStringLiteral("VigilTest"));
    QCoreApplication::setApplicationName(QStringLiteral("scene-overlays-test"));
  }
  QSettings settings() const {
    return QSettings(QSettings::IniFormat, QSettings::UserScope, QStringLiteral("VigilTest"),
                     QStringLiteral("scene-overlays-test"));
  }
  QTemporaryDir dir_;
};

TEST_F(SceneOverlaysTest, EachOverlayIsToggledFromTheOverlaysMenuByItsShortcut) {
  MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  SceneOverlays* o = window.sceneOverlays();
  const QList<QAction*> inMenu = window.overlaysMenu()->actions();
  struct Case {
    QAction* action;
    vigil::widgets::CameraOverlay* overlay;
    QKeySequence keys;
  };
  const Case cases[] = {
      {window.needlesAction(), window.needleOverlay(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N)},
      {o->vanishingPointsAction(), o->vpOverlay(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V)},
      {o->clustersAction(), o->clusterOverlay(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C)},
      {o->zonesAction(), o->zoneOverlay(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_D)},
  };
  QList<vigil::widgets::CameraOverlay*> onView = window.cameraView()->overlays().toList();
  for (const Case& c : cases) {
    SCOPED_TRACE(c.action->text().toStdString());
    EXPECT_TRUE(inMenu.contains(c.action));
    EXPECT_TRUE(onView.contains(c.overlay));
    EXPECT_EQ(c.action->shortcut(), c.keys);
    EXPECT_FALSE(c.action->text().isEmpty());
    const bool before = c.action->isChecked();
    EXPECT_EQ(c.overlay->isVisible(), before);
    QTest::keySequence(&window, c.keys);
    EXPECT_EQ(c.action->isChecked(), !before);
    EXPECT_EQ(c.overlay->isVisible(), !before);
    QTest::keySequence(&window, c.keys);
    EXPECT_EQ(c.overlay->isVisible(), before);
  }
  EXPECT_TRUE(inMenu.contains(o->refreshAction()));
  EXPECT_EQ(o->refreshAction()->shortcut(), QKeySequence(Qt::Key_F5));
  // Defaults: zones and needles on, VPs and clusters off.
  EXPECT_TRUE(o->zonesAction()->isChecked());
  EXPECT_FALSE(o->vanishingPointsAction()->isChecked());
}

TEST_F(SceneOverlaysTest, OverlayStatesSurviveARestart) {
  {
    MainWindow window;
    window.setSavesSettingsOnClose(false);
    window.sceneOverlays()->vanishingPointsAction()->setChecked(true);
    window.sceneOverlays()->zonesAction()->setChecked(false);
    window.needlesAction()->setChecked(false);
    QSettings s = settings();
    window.saveSettings(s);
  }
  MainWindow window;
  window.setSavesSettingsOnClose(false);
  QSettings s = settings();
  window.restoreSettings(s);
  EXPECT_TRUE(window.sceneOverlays()->vanishingPointsAction()->isChecked());
  EXPECT_TRUE(window.sceneOverlays()->vpOverlay()->isVisible());
  EXPECT_FALSE(window.sceneOverlays()->clustersAction()->isChecked());
  EXPECT_FALSE(window.sceneOverlays()->zonesAction()->isChecked());
  EXPECT_FALSE(window.sceneOverlays()->zoneOverlay()->isVisible());
  EXPECT_FALSE(window.needlesAction()->isChecked());
  EXPECT_FALSE(window.needleOverlay()->isVisible());
}

TEST_F(SceneOverlaysTest, AZoneAlarmReachesTheWindowInASimulatedRun) {
  MainWindow window;
  window.setSavesSettingsOnClose(false);
  auto clock = std::make_shared<vigil::hw::SteppedSimClock>();
  vigil::hw::RigDevices devices;
  devices.simClock = clock;
  vigil::gui::LiveStation station{vigil::test::simStation("station", 1, 640, 480, 15.0, 3), devices};  // the station scene
  // The live stream's time (s since its start, without the clock's steps), from the capture thread.
  std::atomic<double> streamSeconds{0.0};
  QObject::connect(station.worker(), &vigil::gui::CaptureWorker::sceneFrame,
                   [&](const cv::Mat&, double seconds) { streamSeconds.store(seconds); });
  vigil::gui::AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  SceneOverlays* o = window.sceneOverlays();
  bool sawRed = false;
  QObject::connect(o->zoneOverlay(), &vigil::widgets::CameraOverlay::changed, &window, [&] {
    for (bool occupied : o->zoneOverlay()->drawing().occupied) sawRed |= occupied;
  });
  window.show();
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->hasSignal(); }, 60000));

  // The band is watched, learnt, clear, then entered (walker 0 at t = 22 s).
  ASSERT_TRUE(vigil::test::waitUntil(
      [&] { return o->alarmList()->state() == vigil::widgets::ZoneAlarmList::State::Clear; }, 30000))
      << o->alarmList()->statusText().toStdString();
  ASSERT_EQ(o->zoneOverlay()->drawing().polygons.size(), 1);
  EXPECT_GE(o->zoneOverlay()->drawing().polygons[0].size(), 3);
  EXPECT_EQ(o->zoneOverlay()->drawing().names, QStringList{QStringLiteral("yellow band")});
  EXPECT_EQ(o->alarmsShown(), 0u) << "no alarm while the band is empty";
  EXPECT_EQ(o->zoneStatusLabel()->text(), QStringLiteral("Zones: clear"));

  // The world steps to 2 s before walker 0's first visit of the band (the simulator's truth
  // for this scene and seed): the watch sees it walk there and step on.
  vigil::sim::SceneOptions scene;
  scene.kind = vigil::sim::SceneKind::Station;
  scene.seed = 1;
  const std::vector<vigil::sim::BandVisit> visits = vigil::sim::bandVisits(scene, 60.0, 15.0);
  ASSERT_FALSE(visits.empty());
  clock->step(std::max(0.0, visits.front().enter - 2.0 - (streamSeconds.load() + clock->stepped())));

  // Meanwhile the VPs and clusters, asked for by switching their overlays on (their thread
  // runs at idle priority: on a loaded machine it waits for a free core).
  o->vanishingPointsAction()->setChecked(true);
  o->clustersAction()->setChecked(true);
  ASSERT_TRUE(vigil::test::waitUntil(
      [&] { return o->vpResultsShown() >= 1 && o->clusterResultsShown() >= 1; }, 60000));
  EXPECT_FALSE(o->vpOverlay()->result().vps.empty()) << "the platform has VPs";
  EXPECT_EQ(o->clusterOverlay()->clusterCount(), vigil::gui::FrameStudies::kClusters);
  EXPECT_EQ(o->clusterOverlay()->tint().size(), QSize(640, 480));
  EXPECT_NE(vigil::vanishingPointsJson(o->vpOverlay()->result().vps), "[]");

  ASSERT_TRUE(vigil::test::waitUntil([&] { return o->alarmsShown() >= 1; }, 40000))
      << "no alarm by t = " << station.zoneWatch()->processed() << " frames";
  ASSERT_GE(o->alarmList()->entryCount(), 1);
  const QString entry = o->alarmList()->entryText(o->alarmList()->entryCount() - 1);
  EXPECT_TRUE(entry.contains(QLatin1String("yellow band: person"))) << entry.toStdString();
  EXPECT_TRUE(entry.contains(QLatin1String("entered"))) << entry.toStdString();
  EXPECT_TRUE(QRegularExpression(QStringLiteral("^\\d\\d:\\d\\d:\\d\\d ")).match(entry).hasMatch())
      << entry.toStdString();
  EXPECT_TRUE(vigil::test::waitUntil([&] { return sawRed; }, 5000));
  station.stop();
}

}  // namespace
