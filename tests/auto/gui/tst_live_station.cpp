// LiveStation + CaptureWorker: frames arrive in the GUI thread from the capture thread,
// light commands go through the worker, stop() joins the thread and leaves every light off.
#include "live_station.h"
#include "qt_test_application.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QThread>

namespace {

using vigil::gui::CaptureWorker;
using vigil::gui::LiveStation;

vigil::hw::SimStationOptions smallBoard() {
  vigil::hw::SimStationOptions options;
  options.scene.kind = vigil::sim::SceneKind::Board;
  options.scene.seed = 5;
  options.scene.width = 160;
  options.scene.height = 120;
  options.fps = 30.0;
  return options;
}

TEST(LiveStation, FramesLightsAndCleanShutdown) {
  vigil::test::ensureApplication();
  LiveStation station(smallBoard());
  CaptureWorker* worker = station.worker();

  vigil::widgets::StationInfo info;
  bool opened = false;
  int frames = 0;
  quint64 lastSequence = 0;
  bool framesInGuiThread = true;
  QImage lastImage;
  QVector<bool> lights;
  QObject context;
  QObject::connect(worker, &CaptureWorker::opened, &context,
                   [&](const vigil::widgets::StationInfo& i) {
                     info = i;
                     opened = true;
                   });
  QObject::connect(worker, &CaptureWorker::frameReady, &context,
                   [&](const QImage& image, quint64 sequence, qint64) {
                     framesInGuiThread &= QThread::currentThread() == qApp->thread();
                     EXPECT_GT(sequence, lastSequence);
                     lastSequence = sequence;
                     lastImage = image;
                     ++frames;
                     station.acknowledgeFrame();
                   });
  QObject::connect(worker, &CaptureWorker::lightsChanged, &context,
                   [&](const QVector<bool>& states) { lights = states; });

  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return opened && frames >= 3; }, 30000));
  EXPECT_TRUE(framesInGuiThread);
  EXPECT_EQ(info.sourceName, QStringLiteral("simulated station"));
  EXPECT_EQ(info.scene, QStringLiteral("board"));
  EXPECT_EQ(info.seed, 5u);
  EXPECT_EQ(info.frameSize, QSize(160, 120));
  EXPECT_EQ(info.lightCount, 2);
  EXPECT_EQ(lastImage.size(), QSize(160, 120));
  EXPECT_EQ(lights, (QVector<bool>{false, false}));

  station.setLight(2, true);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return lights == QVector<bool>{false, true}; }));
  station.setLight(1, true);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return lights == QVector<bool>{true, true}; }));
  station.allOff();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return lights == QVector<bool>{false, false}; }));

  station.setLight(1, true);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return lights == QVector<bool>{true, false}; }));
  station.stop();
  EXPECT_FALSE(station.isRunning());
  EXPECT_EQ(worker->lightStates(), (QVector<bool>{false, false}));
  station.stop();  // idempotent
}

TEST(LiveStation, ABadLightNumberIsReportedNotFatal) {
  vigil::test::ensureApplication();
  LiveStation station(smallBoard());
  QString error;
  bool opened = false;
  QObject context;
  QObject::connect(station.worker(), &CaptureWorker::opened, &context, [&] { opened = true; });
  QObject::connect(station.worker(), &CaptureWorker::lightError, &context,
                   [&](const QString& message) { error = message; });
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return opened; }, 30000));
  station.setLight(9, true);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !error.isEmpty(); }));
  EXPECT_TRUE(error.contains(QLatin1String("9"))) << error.toStdString();
  EXPECT_TRUE(station.isRunning());
}

TEST(LiveStation, AnInvalidSceneFails) {
  vigil::test::ensureApplication();
  vigil::hw::SimStationOptions options = smallBoard();
  options.scene.width = -5;
  LiveStation station(options);
  QString error;
  QObject context;
  QObject::connect(station.worker(), &CaptureWorker::failed, &context,
                   [&](const QString& message) { error = message; });
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !error.isEmpty(); }, 30000));
  station.stop();
}

}  // namespace
