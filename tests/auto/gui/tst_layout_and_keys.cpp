// The operator's layout and keyboard: every dock's place and visibility (the zone alarms
// and the cameras' strip included) and the overlays come back after a restart, as main()
// restores them on start; every menu and every action in it is reachable from the
// keyboard (a menu mnemonic, unique in its menu, or a shortcut), and no two actions of the
// window share a shortcut.
#include "window/main_window.h"
#include "window/scene_overlays.h"
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_strip.h"
#include "vigil/widgets/camera/camera_view.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMap>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

namespace {

using vigil::gui::MainWindow;

class LayoutAndKeysTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.path());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QCoreApplication::setOrganizationName(QStringLiteral("VigilTest"));
    QCoreApplication::setApplicationName(QStringLiteral("layout-test"));
  }
  QTemporaryDir dir_;
};

TEST_F(LayoutAndKeysTest, EveryDockAndOverlayComesBackAfterARestart) {
  {
    MainWindow window;
    window.resize(780, 560);  // the offscreen screen is 800×600
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    window.camerasDock()->hide();
    window.removeDockWidget(window.alarmsDock());
    window.addDockWidget(Qt::LeftDockWidgetArea, window.alarmsDock());
    window.alarmsDock()->show();
    window.mapsDock()->hide();
    window.analysisCloudDock()->dock()->hide();
    window.sceneOverlays()->clustersAction()->setChecked(true);
    QCoreApplication::processEvents();
    window.close();  // closing writes the application's settings
  }
  MainWindow window;
  QSettings settings;
  EXPECT_TRUE(window.restoreSettings(settings));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  EXPECT_EQ(window.size(), QSize(780, 560));
  EXPECT_TRUE(window.camerasDock()->isHidden());
  EXPECT_TRUE(window.mapsDock()->isHidden());
  EXPECT_TRUE(window.analysisCloudDock()->dock()->isHidden());
  EXPECT_FALSE(window.alarmsDock()->isHidden());
  EXPECT_EQ(window.dockWidgetArea(window.alarmsDock()), Qt::LeftDockWidgetArea);
  EXPECT_FALSE(window.verdictDock()->isHidden());
  EXPECT_TRUE(window.sceneOverlays()->clustersAction()->isChecked());
  window.setSavesSettingsOnClose(false);
}

void collect(QMenu* menu, QList<QAction*>* all, QStringList* problems) {
  QMap<QChar, QString> mnemonics;
  for (QAction* action : menu->actions()) {
    if (action->isSeparator()) continue;
    all->push_back(action);
    const QString text = action->text();
    const int amp = text.indexOf(QLatin1Char('&'));
    const bool hasMnemonic = amp >= 0 && amp + 1 < text.size() && text[amp + 1] != QLatin1Char('&');
    if (hasMnemonic) {
      const QChar key = text[amp + 1].toLower();
      if (mnemonics.contains(key) && action->shortcut().isEmpty())
        *problems << QStringLiteral("%1 > %2: mnemonic '%3' also used by %4")
                         .arg(menu->title(), text, QString(key), mnemonics[key]);
      mnemonics[key] = text;
    }
    if (!hasMnemonic && action->shortcut().isEmpty())
      *problems << QStringLiteral("%1 > %2: no mnemonic, no shortcut").arg(menu->title(), text);
    if (action->menu()) collect(action->menu(), all, problems);
  }
}

TEST_F(LayoutAndKeysTest, EveryActionIsReachableByKeyboard) {
  MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.showLightStates({false, false});  // the light actions exist once the rig is known
  QList<QAction*> all;
  QStringList problems;
  QMap<QChar, QString> menuKeys;
  for (QAction* top : window.menuBar()->actions()) {
    const QString title = top->text();
    const int amp = title.indexOf(QLatin1Char('&'));
    if (amp < 0) {
      problems << QStringLiteral("menu %1 has no mnemonic").arg(title);
    } else {
      const QChar key = title[amp + 1].toLower();
      if (menuKeys.contains(key))
        problems << QStringLiteral("menus %1 and %2 share Alt+%3").arg(title, menuKeys[key], QString(key));
      menuKeys[key] = title;
    }
    if (top->menu()) collect(top->menu(), &all, &problems);
  }
  EXPECT_GE(all.size(), 25);
  // Every action of the window (toolbar-only ones included) with a shortcut: unique.
  QMap<QString, QString> shortcuts;
  for (QAction* action : window.findChildren<QAction*>()) {
    for (const QKeySequence& keys : action->shortcuts()) {
      const QString k = keys.toString();
      if (shortcuts.contains(k) && shortcuts[k] != action->text())
        problems << QStringLiteral("%1 is both %2 and %3").arg(k, shortcuts[k], action->text());
      shortcuts[k] = action->text();
    }
  }
  EXPECT_TRUE(problems.isEmpty()) << problems.join(QLatin1Char('\n')).toStdString();
}

TEST_F(LayoutAndKeysTest, KeysTakeTheFocusToTheCameraPictureAndTheAlarms) {
  MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QApplication::setActiveWindow(&window);
  QTest::keyClick(&window, Qt::Key_F9);
  EXPECT_TRUE(window.alarmsDock()->isAncestorOf(QApplication::focusWidget()));
  QTest::keyClick(&window, Qt::Key_F6);
  EXPECT_EQ(QApplication::focusWidget(), window.cameraView());
}

TEST_F(LayoutAndKeysTest, TheCameraStripShowsTheStationsCameraAndItsHealth) {
  MainWindow window;
  window.setSavesSettingsOnClose(false);
  vigil::widgets::CameraStrip* strip = window.cameraStrip();
  EXPECT_EQ(strip->cameraCount(), 0);
  vigil::widgets::StationInfo info;
  info.sourceName = QStringLiteral("simulated station");
  info.frameSize = QSize(64, 48);
  info.nominalFps = 15;
  info.lightCount = 2;
  window.showStation(info);
  ASSERT_EQ(strip->cameraCount(), 1) << "the simulated station has one camera";
  EXPECT_TRUE(strip->tileText(0).startsWith(QLatin1String("simulated station\n")));
  QImage frame(64, 48, QImage::Format_RGB32);
  frame.fill(Qt::gray);
  for (int k = 1; k <= 3; ++k) window.showFrame(frame, k, k * 100000000LL);
  EXPECT_TRUE(strip->hasThumbnail(0));
  // The frame's texts are written at most 4 times a second; reading one writes them all.
  EXPECT_EQ(window.statusText(QStringLiteral("fps")), QStringLiteral("10.0 fps"));
  EXPECT_TRUE(strip->tileText(0).endsWith(QStringLiteral("OK · 10.0 fps"))) << strip->tileText(0).toStdString();
  window.showSourceError(QStringLiteral("stream lost"));
  EXPECT_FALSE(strip->hasThumbnail(0));
  EXPECT_TRUE(strip->tileText(0).endsWith(QLatin1String("failed: stream lost")));
  window.showStation(info);  // reconnected: still one tile
  EXPECT_EQ(strip->cameraCount(), 1);
}

}  // namespace
