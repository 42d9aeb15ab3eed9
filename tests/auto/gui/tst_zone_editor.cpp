// The technician's zone editor through its real widgets: outline a zone with QTest clicks,
// undo and redo it, refuse a self-intersecting outline with the engine's reason, cluster a
// picture's colours off the GUI thread and make a zone of the band's cluster, save to a real
// file the engine reads back, and start clean from a corrupt file without overwriting it.
#include "zone_editor.h"

#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/commissioning/polygon_tool.h"
#include "vigil/zones/zone.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QListWidget>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <opencv2/imgproc.hpp>

namespace {

using vigil::gui::ZoneEditor;

// A platform picture: grey floor, a yellow band across it, dark track bed below.
cv::Mat platformPicture() {
  cv::Mat bgr(240, 320, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::rectangle(bgr, cv::Rect(0, 150, 320, 30), cv::Scalar(0, 210, 240), cv::FILLED);
  cv::rectangle(bgr, cv::Rect(0, 180, 320, 60), cv::Scalar(40, 45, 50), cv::FILLED);
  cv::Mat noise(bgr.size(), CV_8UC3);
  cv::randn(noise, cv::Scalar(0, 0, 0), cv::Scalar(4, 4, 4));
  cv::Mat out;
  cv::add(bgr, noise, out, cv::noArray(), CV_8UC3);
  return out;
}

class ZoneEditorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  QString file(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }
  QTemporaryDir dir_;
};

void outline(ZoneEditor& editor, const QVector<QPointF>& corners) {
  editor.startOutline();
  vigil::test::CameraToolDriver driver(editor.view());
  for (const QPointF& c : corners) {
    driver.press(c);
    driver.release(c);
  }
  QTest::keyClick(editor.view(), Qt::Key_Return);
}

TEST_F(ZoneEditorTest, OutlineUndoRedoSaveAndReadBackByTheEngine) {
  ZoneEditor editor;
  editor.resize(1000, 600);
  editor.setCamera(QStringLiteral("platform 2 north"), file("zones.json"));
  editor.setPicture(platformPicture());
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  EXPECT_FALSE(editor.modified());

  outline(editor, {{20, 150}, {300, 150}, {300, 178}, {20, 178}});
  ASSERT_EQ(editor.zones().zones.size(), 1u) << editor.statusText().toStdString();
  const auto& poly = editor.zones().zones[0].polygon;
  ASSERT_EQ(poly.size(), 4u);
  EXPECT_NEAR(poly[1].x, 300, 1.0);
  EXPECT_NEAR(poly[2].y, 178, 1.0);
  EXPECT_TRUE(editor.modified());
  editor.undoStack()->undo();
  EXPECT_TRUE(editor.zones().zones.empty());
  EXPECT_FALSE(editor.modified());
  editor.undoStack()->redo();
  ASSERT_EQ(editor.zones().zones.size(), 1u);

  editor.zoneList()->setCurrentRow(0);
  editor.renameSelectedZone(QStringLiteral("yellow band"));
  ASSERT_TRUE(editor.save()) << editor.statusText().toStdString();
  EXPECT_FALSE(editor.modified());
  const auto loaded = vigil::zones::loadZones(file("zones.json").toStdString());
  EXPECT_EQ(loaded.camera, "platform 2 north");
  EXPECT_EQ(loaded.imageSize, cv::Size(320, 240));
  ASSERT_EQ(loaded.zones.size(), 1u);
  EXPECT_EQ(loaded.zones[0].name, "yellow band");

  ZoneEditor again;
  again.setCamera(QStringLiteral("platform 2 north"), file("zones.json"));
  ASSERT_EQ(again.zones().zones.size(), 1u);
  EXPECT_FALSE(again.modified());
}

TEST_F(ZoneEditorTest, SelfIntersectingOutlineAndDuplicateNamesAreRefusedWithTheReason) {
  ZoneEditor editor;
  editor.setCamera(QStringLiteral("cam"), file("z.json"));
  editor.setPicture(platformPicture());
  QSignalSpy done(editor.polygonTool(), &vigil::widgets::PolygonTool::polygonFinished);
  editor.startOutline();
  for (QPointF p : {QPointF(10, 10), QPointF(100, 100), QPointF(100, 10), QPointF(10, 100)}) {
    vigil::widgets::CameraToolEvent e;
    e.widgetPos = p * 3.0;  // no corner near the first: no early close
    e.imagePos = p;
    e.button = Qt::LeftButton;
    editor.polygonTool()->mousePress(e);
  }
  editor.polygonTool()->finish();
  ASSERT_EQ(done.count(), 1);
  EXPECT_TRUE(editor.zones().zones.empty());
  EXPECT_TRUE(editor.statusText().contains(QStringLiteral("crosses itself"), Qt::CaseInsensitive))
      << editor.statusText().toStdString();

  vigil::zones::CameraZones two = editor.zones();
  vigil::zones::Zone z;
  z.name = "a";
  z.polygon = {{10, 10}, {50, 10}, {50, 50}};
  two.zones = {z, z};
  EXPECT_FALSE(editor.change(two, QStringLiteral("two")));
  EXPECT_TRUE(editor.zones().zones.empty());
}

TEST_F(ZoneEditorTest, BandClusterBecomesAZoneInsideTheSelectedOutline) {
  ZoneEditor editor;
  editor.setCamera(QStringLiteral("cam"), file("band.json"));
  editor.setPicture(platformPicture());
  vigil::zones::CameraZones withOutline = editor.zones();
  vigil::zones::Zone outlineZone;
  outlineZone.name = "platform edge";
  outlineZone.polygon = {{0, 140}, {320, 140}, {320, 190}, {0, 190}};
  withOutline.zones.push_back(outlineZone);
  ASSERT_TRUE(editor.change(withOutline, QStringLiteral("outline")));

  QSignalSpy ready(&editor, &ZoneEditor::clustersReady);
  editor.clusterColours();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == 1; }, 30000));
  const auto& fcm = editor.clusters();
  ASSERT_GE(fcm.centres.size(), 3u) << editor.statusText().toStdString();
  EXPECT_EQ(editor.clusterList()->count(), static_cast<int>(fcm.centres.size()));
  int band = -1;
  for (size_t i = 0; i < fcm.centres.size(); ++i)
    if (fcm.centres[i][2] > 200 && fcm.centres[i][0] < 50) band = static_cast<int>(i);
  ASSERT_GE(band, 0);
  editor.zoneList()->setCurrentRow(0);
  editor.clusterList()->setCurrentRow(band);
  editor.addClusterZone();
  ASSERT_EQ(editor.zones().zones.size(), 2u) << editor.statusText().toStdString();
  const auto& z = editor.zones().zones[1];
  EXPECT_EQ(z.kind, vigil::zones::ZoneKind::ColourCluster);
  EXPECT_EQ(z.cluster, band);
  EXPECT_EQ(z.polygon.size(), 4u);  // restricted to the selected outline
  const cv::Mat mask = vigil::zones::zoneMask(z, cv::Size(320, 240), platformPicture());
  EXPECT_GT(cv::countNonZero(mask(cv::Rect(0, 152, 320, 26))), 0.9 * 320 * 26);
  EXPECT_LT(cv::countNonZero(mask(cv::Rect(0, 0, 320, 140))), 10);
  ASSERT_TRUE(editor.save()) << editor.statusText().toStdString();
}

TEST_F(ZoneEditorTest, ACorruptFileIsReportedAndLeftAloneUntilSaved) {
  QFile f(file("bad.json"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("{\"format\": \"vigil-zones\", \"version\": 1, \"zones\": [");
  f.close();
  ZoneEditor editor;
  editor.setCamera(QStringLiteral("cam"), file("bad.json"));
  EXPECT_TRUE(editor.zones().zones.empty());
  EXPECT_TRUE(editor.statusText().contains(QStringLiteral("cannot be used"))) << editor.statusText().toStdString();
  QFile again(file("bad.json"));
  ASSERT_TRUE(again.open(QIODevice::ReadOnly));
  EXPECT_TRUE(again.readAll().endsWith("["));  // untouched
  EXPECT_FALSE(editor.save());  // no picture yet: nothing written
}

TEST_F(ZoneEditorTest, TheLiveFrameBecomesTheStillPictureInBgr) {
  ZoneEditor editor;
  editor.setCamera(QStringLiteral("cam"), file("live.json"));
  QImage frame(64, 48, QImage::Format_RGB32);
  frame.fill(QColor(250, 200, 10));  // RGB
  editor.showLiveFrame(frame);
  editor.takePicture();
  ASSERT_TRUE(editor.hasPicture());
  EXPECT_EQ(editor.zones().imageSize, cv::Size(64, 48));
  outline(editor, {{5, 5}, {60, 5}, {60, 40}});
  ASSERT_EQ(editor.zones().zones.size(), 1u);
  EXPECT_TRUE(editor.save());
}

}  // namespace

#include "zones_file.h"

#include <QStandardPaths>

namespace {

// The live alarms take the technician's saved zones over the source's own, scaled to the
// stream, and ignore a broken file (keeping the source's zones).
TEST_F(ZoneEditorTest, SavedZonesReplaceTheSourcesOwnForTheLiveAlarms) {
  QStandardPaths::setTestModeEnabled(true);
  const QString camera = QStringLiteral("test camera %1").arg(QCoreApplication::applicationPid());
  vigil::zones::CameraZones source;
  source.camera = camera.toStdString();
  source.imageSize = cv::Size(640, 480);
  vigil::zones::Zone band;
  band.name = "yellow band";
  band.polygon = {{0, 300}, {640, 300}, {640, 340}, {0, 340}};
  source.zones.push_back(band);
  EXPECT_EQ(vigil::gui::preferSavedZones(source).zones[0].name, "yellow band");  // no file yet

  ZoneEditor editor;
  editor.setCamera(camera);  // the default file
  editor.setPicture(platformPicture());  // 320 x 240
  vigil::zones::CameraZones mine = editor.zones();
  vigil::zones::Zone edge;
  edge.name = "platform edge";
  edge.polygon = {{0, 150}, {320, 150}, {320, 180}, {0, 180}};
  mine.zones.push_back(edge);
  ASSERT_TRUE(editor.change(mine, QStringLiteral("edge")));
  ASSERT_TRUE(editor.save()) << editor.statusText().toStdString();
  const vigil::zones::CameraZones used = vigil::gui::preferSavedZones(source);
  ASSERT_EQ(used.zones.size(), 1u);
  EXPECT_EQ(used.zones[0].name, "platform edge");
  EXPECT_EQ(used.imageSize, cv::Size(640, 480));
  EXPECT_NEAR(used.zones[0].polygon[2].y, 360, 1e-9);  // scaled x2

  QFile broken(vigil::gui::zonesFilePath(camera));
  ASSERT_TRUE(broken.open(QIODevice::WriteOnly | QIODevice::Truncate));
  broken.write("not json");
  broken.close();
  QString problem;
  EXPECT_EQ(vigil::gui::preferSavedZones(source, &problem).zones[0].name, "yellow band");
  EXPECT_FALSE(problem.isEmpty());
  QFile::remove(vigil::gui::zonesFilePath(camera));
}

}  // namespace

#include "commissioning_window.h"
#include "station_document.h"
#include "vigil/hw/station/simulated_station.h"

#include <QDir>
#include <QLabel>

namespace {

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void drawEdge(ZoneEditor& editor) {
  editor.setPicture(platformPicture());
  vigil::zones::CameraZones mine = editor.zones();
  vigil::zones::Zone edge;
  edge.name = "platform edge";
  edge.polygon = {{0, 150}, {320, 150}, {320, 180}, {0, 180}};
  mine.zones.push_back(edge);
  ASSERT_TRUE(editor.change(mine, QStringLiteral("edge")));
}

// A corrupt file is never overwritten silently: the save sets it aside, says where, and the
// bytes are all there.
TEST_F(ZoneEditorTest, SavingOverACorruptFileKeepsItAside) {
  const QByteArray corrupt("{\"format\": \"vigil-zones\", \"version\": 1, \"zones\": [");
  QFile f(file("bad.json"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(corrupt);
  f.close();
  ZoneEditor editor;
  editor.setCamera(QStringLiteral("cam"), file("bad.json"));
  drawEdge(editor);
  ASSERT_TRUE(editor.save()) << editor.statusText().toStdString();
  ASSERT_FALSE(editor.keptAside().isEmpty());
  EXPECT_TRUE(editor.keptAside().startsWith(file("bad.json") + QStringLiteral(".kept-")));
  EXPECT_EQ(readAll(editor.keptAside()), corrupt);
  EXPECT_TRUE(editor.statusText().contains(QDir::toNativeSeparators(editor.keptAside()))) << editor.statusText().toStdString();
  EXPECT_EQ(vigil::zones::loadZones(file("bad.json").toStdString()).zones.size(), 1u);
  // Its own good file is saved over as usual.
  vigil::zones::CameraZones none = editor.zones();
  none.zones.clear();
  ASSERT_TRUE(editor.change(none, QStringLiteral("one less")));
  ASSERT_TRUE(editor.save());
  EXPECT_TRUE(editor.keptAside().isEmpty());
  // Saving elsewhere onto a file that is there already (not the one loaded) keeps it too.
  vigil::zones::saveZones(vigil::zones::loadZones(file("bad.json").toStdString()), file("other.json").toStdString());
  const QByteArray other = readAll(file("other.json"));
  editor.setCamera(QStringLiteral("cam"), file("bad.json"), file("other.json"));
  drawEdge(editor);
  ASSERT_TRUE(editor.save());
  EXPECT_EQ(readAll(editor.keptAside()), other);
  EXPECT_EQ(editor.filePath(), file("other.json"));
}

// The commissioning window on a station file: a camera that names no zones file reads the
// default one and its first save goes beside the station file, which names it at once
// (audited, the other unsaved edits left unsaved); a named file that is missing says so.
TEST_F(ZoneEditorTest, TheFirstSaveOfACamerasZonesIsRecordedInTheStationFile) {
  QStandardPaths::setTestModeEnabled(true);
  vigil::hw::SimulatedStationRequest r;
  r.cameras = 2;
  r.calibrate = false;
  const QString path = file("station.json");
  vigil::hw::saveStationConfig(vigil::hw::simulatedStation(r), path.toStdString());
  vigil::gui::StationDocument doc;
  ASSERT_TRUE(doc.open(path));
  std::vector<std::string> audited;
  doc.setAuditSink([&](const std::string& what, const std::string& before, const std::string& after) {
    audited.push_back(what + ": " + before + " -> " + after);
  });
  vigil::hw::CameraConfig settled = doc.camera(0);
  settled.settleMs += 50;
  doc.editCamera(0, settled, QStringLiteral("settle time"));  // unsaved
  const QString name = QString::fromStdString(doc.camera(0).name);
  QFile::remove(vigil::gui::zonesFilePath(name));

  vigil::gui::CommissioningWindow window;
  window.setCamera(name);
  window.setStation(&doc, 0);
  ZoneEditor* editor = window.zoneEditor();
  EXPECT_EQ(editor->filePath(), vigil::gui::zonesFilePath(name));
  const QString beside = editor->saveFilePath();
  EXPECT_TRUE(beside.startsWith(dir_.path() + QStringLiteral("/station.zones/"))) << beside.toStdString();
  QSignalSpy saved(&window, &vigil::gui::CommissioningWindow::zonesSaved);
  drawEdge(*editor);
  ASSERT_TRUE(editor->save()) << editor->statusText().toStdString();
  ASSERT_EQ(saved.count(), 1);
  EXPECT_EQ(saved.at(0).at(1).toString(), beside);
  const QString recorded = QStringLiteral("station.zones/") + QFileInfo(beside).fileName();
  const vigil::hw::StationConfig reread = vigil::hw::loadStationConfig(path.toStdString());
  EXPECT_EQ(reread.cameras[0].zonesFile, recorded.toStdString());
  EXPECT_EQ(reread.cameras[0].settleMs, settled.settleMs - 50);  // the other edit is not saved by it
  ASSERT_EQ(audited.size(), 1u);
  EXPECT_EQ(audited[0], "cam " + doc.camera(0).name + ": zones file: none -> " + recorded.toStdString());
  EXPECT_TRUE(window.stationStatus()->text().contains(recorded)) << window.stationStatus()->text().toStdString();
  EXPECT_TRUE(window.stationStatus()->text().contains(QStringLiteral("1 unsaved change")))
      << window.stationStatus()->text().toStdString();
  // The second save writes the same file, records nothing more.
  vigil::zones::CameraZones more = editor->zones();
  more.zones[0].name = "edge";
  ASSERT_TRUE(editor->change(more, QStringLiteral("renamed")));
  ASSERT_TRUE(editor->save());
  EXPECT_EQ(editor->filePath(), beside);
  EXPECT_EQ(audited.size(), 1u);
  EXPECT_FALSE(QFileInfo::exists(vigil::gui::zonesFilePath(name)));  // the default file is not written

  // Camera 2 names a file that is not there: the editor says so and saving creates it.
  vigil::hw::CameraConfig second = doc.camera(1);
  second.zonesFile = "zones/p2.json";
  doc.editCamera(1, second, QStringLiteral("zones file"));
  window.setStation(&doc, 1);
  EXPECT_EQ(editor->filePath(), file("zones/p2.json"));
  EXPECT_EQ(editor->saveFilePath(), file("zones/p2.json"));
  EXPECT_TRUE(editor->statusText().contains(QStringLiteral("does not exist yet"))) << editor->statusText().toStdString();
  drawEdge(*editor);
  ASSERT_TRUE(editor->save());
  EXPECT_EQ(vigil::zones::loadZones(file("zones/p2.json").toStdString()).zones.size(), 1u);
  EXPECT_EQ(audited.size(), 1u);  // named already: nothing to record
}

}  // namespace
