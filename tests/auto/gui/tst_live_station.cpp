// LiveStation + CaptureWorker: frames arrive in the GUI thread from the capture thread,
// light commands go through the worker, stop() joins the thread and leaves every light off.
#include "station/live_station.h"
#include "station/zone_watch.h"
#include "zones_file.h"
#include "vigil/zones/zone.h"
#include "qt_test_application.h"
#include "sim_station_config.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMap>
#include <QThread>

namespace {

using vigil::gui::CaptureWorker;
using vigil::gui::LiveStation;

vigil::hw::StationConfig smallBoard(int cameras = 1) {
  return vigil::test::simStation("board", 5, 160, 120, 30.0, cameras);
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
  vigil::hw::StationConfig options = smallBoard();
  options.cameras[0].source.sim.scene = "no such scene";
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

namespace {

// The station's other cameras: previews of the ones not live, and a switch that makes
// another one live with its own scene and rig (the lights of the one before end off).
TEST(LiveStation, OtherCamerasSendPreviewsAndOneCanBeMadeLive) {
  vigil::test::ensureApplication();
  LiveStation station(smallBoard(3));
  CaptureWorker* worker = station.worker();
  QVector<vigil::widgets::StationInfo> opened;
  QMap<int, QSize> previews;
  QVector<bool> lights;
  int frames = 0;
  QImage lastImage;
  QString refused;
  QObject context;
  QObject::connect(worker, &CaptureWorker::opened, &context,
                   [&](const vigil::widgets::StationInfo& i) { opened.push_back(i); });
  QObject::connect(station.previews(), &vigil::gui::CameraPreviews::previewReady, &context,
                   [&](int camera, const QImage& image) { previews[camera] = image.size(); });
  QObject::connect(worker, &CaptureWorker::frameReady, &context, [&](const QImage& image, quint64, qint64) {
    lastImage = image;
    ++frames;
    station.acknowledgeFrame();
  });
  QObject::connect(worker, &CaptureWorker::lightsChanged, &context,
                   [&](const QVector<bool>& states) { lights = states; });
  QObject::connect(&station, &LiveStation::switchRefused, &context, [&](const QString& r) { refused = r; });

  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !opened.isEmpty() && frames >= 2; }, 30000));
  EXPECT_EQ(opened.front().cameras,
            (QStringList{QStringLiteral("simulated station"), QStringLiteral("simulated station (platform 2)"),
                         QStringLiteral("simulated station (platform 3)")}));
  EXPECT_EQ(opened.front().cameraIndex, 0);
  // Both other cameras send a preview (half size), the live one none.
  ASSERT_TRUE(vigil::test::waitUntil([&] { return previews.size() == 2; }, 20000));
  EXPECT_EQ(previews.value(1), QSize(80, 60));
  EXPECT_EQ(previews.value(2), QSize(80, 60));
  EXPECT_FALSE(previews.contains(0));

  // Light 1 on, then camera 3 made live: light 1 of camera 1 goes off first.
  station.setLight(1, true);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return lights == QVector<bool>{true, false}; }));
  const QImage before = lastImage;
  station.switchCamera(2);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return opened.size() == 2; }, 30000));
  EXPECT_EQ(opened.back().cameraIndex, 2);
  EXPECT_EQ(opened.back().sourceName, QStringLiteral("simulated station (platform 3)"));
  EXPECT_EQ(opened.back().seed, 7u) << "the next seeds: another platform";
  EXPECT_EQ(lights, (QVector<bool>{false, false}));
  const int framesAtSwitch = frames;
  ASSERT_TRUE(vigil::test::waitUntil([&] { return frames >= framesAtSwitch + 3; }, 20000)) << "live again";
  EXPECT_NE(lastImage, before) << "another scene";
  previews.clear();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return previews.contains(0); }, 20000))
      << "the camera before is a preview now";

  // Locked (the commissioning window is open): the camera stays, and says why.
  station.lockCamera(QStringLiteral("commissioning"));
  station.switchCamera(1);
  EXPECT_EQ(refused, QStringLiteral("commissioning"));
  vigil::test::processEventsFor(300);
  EXPECT_EQ(opened.size(), 2);
  station.unlockCamera();
  station.switchCamera(1);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return opened.size() == 3; }, 30000));
  EXPECT_EQ(opened.back().cameraIndex, 1);
  station.switchCamera(1);  // already live: nothing
  station.switchCamera(7);  // no such camera: nothing
  vigil::test::processEventsFor(300);
  EXPECT_EQ(opened.size(), 3);
  station.stop();
  EXPECT_EQ(worker->lightStates(), (QVector<bool>{false, false}));
}

}  // namespace

namespace {

// After a technician saves the live camera's zones, reloadZones() has the zone watch use
// them (read off the GUI thread, through preferSavedZones like at start).
TEST(LiveStation, SavedZonesReachTheWatchOnReload) {
  vigil::test::ensureApplication();
  // The station: its yellow band.
  LiveStation station(vigil::test::simStation("station", 1, 320, 240));
  QStringList names;
  QObject context;
  QObject::connect(station.zoneWatch(), &vigil::gui::ZoneWatch::statusChanged, &context,
                   [&](const vigil::gui::ZoneStatus& s) {
                     names = s.names;
                     station.zoneWatch()->acknowledgeStatus();
                   });
  const QString file = vigil::gui::zonesFilePath(QStringLiteral("simulated station"));
  QFile::remove(file);
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return names.contains(QStringLiteral("yellow band")); }, 30000));
  vigil::zones::CameraZones saved;
  saved.camera = "simulated station";
  saved.imageSize = cv::Size(640, 480);  // saved at another size: scaled to the frames
  vigil::zones::Zone zone;
  zone.name = "test zone";
  zone.polygon = {{10, 10}, {200, 10}, {200, 200}, {10, 200}};
  saved.zones.push_back(zone);
  ASSERT_TRUE(QDir().mkpath(QFileInfo(file).absolutePath()));
  vigil::zones::saveZones(saved, file.toStdString());
  station.reloadZones();
  EXPECT_TRUE(vigil::test::waitUntil([&] { return names == QStringList{QStringLiteral("test zone")}; }, 30000))
      << names.join(u',').toStdString();
  station.stop();
  QFile::remove(file);
}

}  // namespace

#include <QTemporaryDir>

namespace {

// A camera whose station entry names a zones file: the watch reads that file (relative to
// the station file's folder), not the default one. Named but corrupt or missing: the watch
// runs without zones, the station says why, and the file is left as it is.
TEST(LiveStation, TheZonesFileTheStationNamesIsWatchedAndItsFaultsAreSaid) {
  vigil::test::ensureApplication();
  QTemporaryDir dir;
  vigil::hw::StationConfig config = vigil::test::simStation("station", 1, 320, 240);
  config.path = dir.filePath(QStringLiteral("station.json")).toStdString();
  config.cameras[0].zonesFile = "zones/platform.json";
  const QString file = dir.filePath(QStringLiteral("zones/platform.json"));
  vigil::zones::CameraZones saved;
  saved.camera = "simulated station";
  saved.imageSize = cv::Size(320, 240);
  vigil::zones::Zone zone;
  zone.name = "named zone";
  zone.polygon = {{10, 10}, {200, 10}, {200, 200}, {10, 200}};
  saved.zones.push_back(zone);
  ASSERT_TRUE(QDir().mkpath(QFileInfo(file).absolutePath()));
  vigil::zones::saveZones(saved, file.toStdString());

  LiveStation station(config);
  QStringList names;
  bool status = false;
  QString summary, problem;
  int chosen = 0;
  QObject context;
  QObject::connect(station.zoneWatch(), &vigil::gui::ZoneWatch::statusChanged, &context,
                   [&](const vigil::gui::ZoneStatus& s) {
                     names = s.names;
                     status = true;
                     station.zoneWatch()->acknowledgeStatus();
                   });
  QObject::connect(&station, &LiveStation::zonesChosen, &context, [&](const QString&, const QString& s, const QString& p) {
    summary = s;
    problem = p;
    ++chosen;
  });
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return names == QStringList{QStringLiteral("named zone")}; }, 30000))
      << names.join(u',').toStdString();
  EXPECT_TRUE(problem.isEmpty()) << problem.toStdString();
  EXPECT_TRUE(summary.contains(QStringLiteral("1 zone")) && summary.contains(QStringLiteral("platform.json")))
      << summary.toStdString();

  QFile broken(file);
  ASSERT_TRUE(broken.open(QIODevice::WriteOnly | QIODevice::Truncate));
  broken.write("not json");
  broken.close();
  status = false;
  int before = chosen;
  station.reloadZones();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return chosen > before && status && names.isEmpty(); }, 30000))
      << names.join(u',').toStdString();
  EXPECT_TRUE(problem.contains(QStringLiteral("cannot be used")) && problem.contains(QStringLiteral("platform.json")))
      << problem.toStdString();
  QFile again(file);
  ASSERT_TRUE(again.open(QIODevice::ReadOnly));
  EXPECT_EQ(again.readAll(), QByteArray("not json"));  // left as it is

  // Missing: no zones either, never the source's own band.
  ASSERT_TRUE(QFile::remove(file));
  before = chosen;
  station.reloadZones();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return chosen > before; }, 30000));
  EXPECT_TRUE(problem.contains(QStringLiteral("does not exist"))) << problem.toStdString();
  EXPECT_TRUE(summary.contains(QStringLiteral("missing"))) << summary.toStdString();
  vigil::test::waitUntil([] { return false; }, 300);  // the watch's status after the choice
  EXPECT_FALSE(names.contains(QStringLiteral("yellow band")));

  // The station records another file (the commissioning's save): used from the next announcement.
  config.cameras[0].zonesFile = "zones/other.json";
  vigil::zones::saveZones(saved, dir.filePath(QStringLiteral("zones/other.json")).toStdString());
  station.setZonesFiles(config);
  station.reloadZones();
  EXPECT_TRUE(vigil::test::waitUntil([&] { return names == QStringList{QStringLiteral("named zone")}; }, 30000));
  EXPECT_TRUE(summary.contains(QStringLiteral("other.json"))) << summary.toStdString();
  station.stop();
}

}  // namespace
