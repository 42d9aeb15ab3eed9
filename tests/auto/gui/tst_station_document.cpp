// The station open for commissioning, on real files in a temporary folder: an edit is
// undoable until saved, the save writes the file and puts each changed field (old -> new)
// into the audit sink; a save that cannot be written loses nothing; an audit trail that
// refuses a change gets it again with the next save.
#include "station_document.h"

#include "vigil/hw/station/simulated_station.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <stdexcept>

namespace {

using vigil::gui::StationDocument;
namespace hw = vigil::hw;

struct Audited {
  std::string what, before, after;
};

class StationDocumentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    hw::SimulatedStationRequest r;
    r.cameras = 2;
    r.calibrate = false;
    path_ = dir_.filePath(QStringLiteral("station.json"));
    hw::saveStationConfig(hw::simulatedStation(r), path_.toStdString());
    ASSERT_TRUE(doc_.open(path_)) << doc_.lastError().toStdString();
    doc_.setAuditSink([this](const std::string& w, const std::string& b, const std::string& a) {
      if (refuse_) throw std::runtime_error("the incident log is locked");
      audited_.push_back({w, b, a});
    });
  }
  // Light 2 of camera 1 moved by 10 cm to the right.
  void moveLight() {
    hw::CameraConfig cam = doc_.camera(1);
    cam.placements[1].position.x() += 0.1;
    ASSERT_TRUE(doc_.editCamera(1, cam, QStringLiteral("light 2 position")));
  }

  QTemporaryDir dir_;
  QString path_;
  StationDocument doc_;
  std::vector<Audited> audited_;
  bool refuse_ = false;
};

TEST_F(StationDocumentTest, EditUndoRedoThenSaveWritesTheFileAndAuditsEachChange) {
  const Eigen::Vector3d before = doc_.camera(1).placements[1].position;
  QSignalSpy changed(&doc_, &StationDocument::cameraChanged);
  QSignalSpy saved(&doc_, &StationDocument::saved);
  moveLight();
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.at(0).at(0).toInt(), 1);
  EXPECT_TRUE(doc_.isModified());
  doc_.undoStack()->undo();
  EXPECT_EQ(doc_.camera(1).placements[1].position, before);
  EXPECT_FALSE(doc_.isModified());
  doc_.undoStack()->redo();
  EXPECT_NEAR(doc_.camera(1).placements[1].position.x(), before.x() + 0.1, 1e-12);
  hw::CameraConfig cam = doc_.camera(1);
  cam.settleMs = 240;
  doc_.editCamera(1, cam, QStringLiteral("settle time"));

  ASSERT_TRUE(doc_.save()) << doc_.lastError().toStdString();
  EXPECT_EQ(saved.count(), 1);
  EXPECT_FALSE(doc_.undoStack()->canUndo());  // undo lasts until the save
  EXPECT_FALSE(doc_.isModified());
  const hw::StationConfig reread = hw::loadStationConfig(path_.toStdString());
  EXPECT_NEAR(reread.cameras[1].placements[1].position.x(), before.x() + 0.1, 1e-12);
  EXPECT_EQ(reread.cameras[1].settleMs, 240);
  ASSERT_EQ(audited_.size(), 2u);
  const std::string cam1 = "cam " + doc_.camera(1).name + ": ";
  EXPECT_EQ(audited_[0].what, cam1 + "light 2 position");
  EXPECT_EQ(audited_[0].before, hw::vectorText(before));
  EXPECT_EQ(audited_[0].after, hw::vectorText(before + Eigen::Vector3d(0.1, 0, 0)));
  EXPECT_EQ(audited_[1].what, cam1 + "settle time");
  EXPECT_EQ(audited_[1].after, "240 ms");
  // Saving again records nothing new.
  ASSERT_TRUE(doc_.save());
  EXPECT_EQ(audited_.size(), 2u);
}

TEST_F(StationDocumentTest, TurningOneFieldIsOneUndoStep) {
  const int start = doc_.camera(0).settleMs;
  for (int ms : {start + 10, start + 20, start + 30}) {
    hw::CameraConfig cam = doc_.camera(0);
    cam.settleMs = ms;
    doc_.editCamera(0, cam, QStringLiteral("settle time"), 7);
  }
  EXPECT_EQ(doc_.undoStack()->count(), 1);
  doc_.undoStack()->undo();
  EXPECT_EQ(doc_.camera(0).settleMs, start);
  // An edit that changes nothing is no step.
  doc_.editCamera(0, doc_.camera(0), QStringLiteral("nothing"));
  EXPECT_EQ(doc_.undoStack()->count(), 1);
  EXPECT_EQ(doc_.undoStack()->index(), 0);
  // A change below the audit's six digits is still a change.
  hw::CameraConfig fine = doc_.camera(0);
  fine.placements[0].position.x() += 1e-9;
  doc_.editCamera(0, fine, QStringLiteral("light 1 position"));
  EXPECT_TRUE(doc_.isModified());
  EXPECT_EQ(doc_.undoStack()->index(), 1);
  EXPECT_FALSE(doc_.editCamera(5, doc_.camera(0), QStringLiteral("no such camera")));
}

TEST_F(StationDocumentTest, ASaveThatCannotBeWrittenLosesNothing) {
  moveLight();
  // A folder that is a file: the write fails even for root.
  QFile blocker(dir_.filePath(QStringLiteral("not-a-folder")));
  ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  const QByteArray original = [&] {
    QFile f(path_);
    f.open(QIODevice::ReadOnly);
    return f.readAll();
  }();
  QSignalSpy failed(&doc_, &StationDocument::saveFailed);
  EXPECT_FALSE(doc_.saveAs(dir_.filePath(QStringLiteral("not-a-folder/station.json"))));
  EXPECT_EQ(failed.count(), 1);
  EXPECT_TRUE(doc_.lastError().contains(QStringLiteral("not saved"))) << doc_.lastError().toStdString();
  EXPECT_EQ(doc_.path(), path_);
  EXPECT_TRUE(doc_.isModified());
  EXPECT_TRUE(doc_.undoStack()->canUndo());
  EXPECT_TRUE(audited_.empty());
  // A configuration that would not load back (two cameras of one name) is not written.
  hw::CameraConfig cam = doc_.camera(1);
  cam.name = doc_.camera(0).name;
  doc_.editCamera(1, cam, QStringLiteral("name"));
  EXPECT_FALSE(doc_.save());
  QFile f(path_);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll(), original);
  doc_.undoStack()->undo();
  EXPECT_TRUE(doc_.save()) << doc_.lastError().toStdString();
  EXPECT_EQ(audited_.size(), 1u);
}

TEST_F(StationDocumentTest, AnAuditTrailThatRefusesGetsTheChangeWithTheNextSave) {
  moveLight();
  refuse_ = true;
  EXPECT_FALSE(doc_.save());
  EXPECT_TRUE(doc_.lastError().contains(QStringLiteral("locked"))) << doc_.lastError().toStdString();
  EXPECT_EQ(doc_.unrecorded().size(), 1u);
  EXPECT_FALSE(doc_.isModified());  // the file has it
  refuse_ = false;
  EXPECT_TRUE(doc_.save());
  ASSERT_EQ(audited_.size(), 1u);
  EXPECT_NE(audited_[0].what.find("light 2 position"), std::string::npos);
  EXPECT_TRUE(doc_.unrecorded().empty());
}

// The commissioning's first save of a camera's zones: the file names them at once, audited,
// while the other unsaved edits stay unsaved and undoable (and undoing them keeps the
// zones file).
TEST_F(StationDocumentTest, AZonesFileIsRecordedAloneAndUndoKeepsIt) {
  moveLight();
  QSignalSpy recorded(&doc_, &StationDocument::zonesFileRecorded);
  QSignalSpy saved(&doc_, &StationDocument::saved);
  ASSERT_TRUE(doc_.recordZonesFile(1, "station.zones/p2.json")) << doc_.lastError().toStdString();
  EXPECT_EQ(recorded.count(), 1);
  EXPECT_EQ(saved.count(), 0);  // not a save of the edits
  const hw::StationConfig reread = hw::loadStationConfig(path_.toStdString());
  EXPECT_EQ(reread.cameras[1].zonesFile, "station.zones/p2.json");
  EXPECT_EQ(reread.cameras[1].placements[1].position, doc_.savedConfig().cameras[1].placements[1].position);
  EXPECT_NE(reread.cameras[1].placements[1].position, doc_.camera(1).placements[1].position);  // still unsaved
  ASSERT_EQ(audited_.size(), 1u);
  EXPECT_EQ(audited_[0].what, "cam " + doc_.camera(1).name + ": zones file");
  EXPECT_EQ(audited_[0].before, "none");
  EXPECT_EQ(audited_[0].after, "station.zones/p2.json");
  EXPECT_TRUE(doc_.isModified());
  EXPECT_EQ(doc_.changesSinceSave().size(), 1u);  // the light only
  doc_.undoStack()->undo();
  EXPECT_EQ(doc_.camera(1).zonesFile, "station.zones/p2.json");
  EXPECT_FALSE(doc_.isModified());
  doc_.undoStack()->redo();
  ASSERT_TRUE(doc_.save());
  EXPECT_EQ(hw::loadStationConfig(path_.toStdString()).cameras[1].zonesFile, "station.zones/p2.json");
  EXPECT_EQ(audited_.size(), 2u);  // the light; the zones file only once
}

TEST_F(StationDocumentTest, AZonesFileThatCannotBeRecordedWaitsForTheNextSave) {
  const QString readOnly = dir_.filePath(QStringLiteral("not-a-folder"));
  QFile blocker(readOnly);
  ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  // A station whose file cannot be written (its folder is a file).
  StationDocument lost;
  hw::SimulatedStationRequest r;
  r.cameras = 1;
  lost.setConfig(hw::simulatedStation(r), dir_.filePath(QStringLiteral("not-a-folder/station.json")));
  QSignalSpy failed(&lost, &StationDocument::saveFailed);
  EXPECT_FALSE(lost.recordZonesFile(0, "z.json"));
  EXPECT_EQ(failed.count(), 1);
  EXPECT_TRUE(lost.lastError().contains(QStringLiteral("not saved"))) << lost.lastError().toStdString();
  EXPECT_EQ(lost.camera(0).zonesFile, "z.json");  // an unsaved, undoable edit
  EXPECT_TRUE(lost.isModified());
  EXPECT_TRUE(lost.undoStack()->canUndo());
}

TEST(StationDocumentOpen, ACorruptFileIsRefusedAndNothingChanges) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("bad.json"));
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("{\"version\": 1, \"cameras\": [");
  f.close();
  StationDocument doc;
  QSignalSpy reset(&doc, &StationDocument::reset);
  EXPECT_FALSE(doc.open(path));
  EXPECT_TRUE(doc.lastError().contains(QStringLiteral("bad.json"))) << doc.lastError().toStdString();
  EXPECT_EQ(doc.cameraCount(), 0);
  EXPECT_EQ(reset.count(), 0);
}

}  // namespace
