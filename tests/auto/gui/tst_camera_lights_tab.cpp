// The Camera & lights tab with real widgets on a real station file: the camera is tested off
// the GUI thread (frames, rate, size; a missing file in one line), relay boards are found on
// an emulated USB bus with a test button per relay, relay and position edits land in the
// station (undoable), the settle time too; the test sequence on the simulated rig shows the
// ambient and both light frames with each light's rise; Calibrate timing waits, disabled.
#include "camera_lights_tab.h"
#include "commissioning_window.h"
#include "sequence_panel.h"
#include "station_document.h"

#include "../hw/usb/fake_relay_transport.h"
#include "qt_test_application.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/widgets/camera/camera_view.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

namespace {

using vigil::gui::CameraLightsTab;
namespace hw = vigil::hw;

class CameraLightsTabTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vigil::test::ensureApplication();
    QLocale::setDefault(QLocale::c());
  }
  void SetUp() override {
    hw::SimulatedStationRequest r;
    r.cameras = 1;
    r.calibrate = false;
    r.width = 320;
    r.height = 240;
    path_ = dir_.filePath(QStringLiteral("station.json"));
    hw::saveStationConfig(hw::simulatedStation(r), path_.toStdString());
    ASSERT_TRUE(doc_.open(path_)) << doc_.lastError().toStdString();
    tab_.setStation(&doc_, 0);
    tab_.resize(1500, 900);
    tab_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&tab_));
  }
  // As the technician picks an entry of a combo box.
  static void choose(QComboBox* box, int data) {
    const int index = box->findData(data);
    ASSERT_GE(index, 0);
    box->setCurrentIndex(index);
    emit box->activated(index);
  }

  QTemporaryDir dir_;
  QString path_;
  vigil::gui::StationDocument doc_;
  CameraLightsTab tab_;
};

TEST_F(CameraLightsTabTest, TheCameraIsTestedOffTheGuiThread) {
  QSignalSpy tested(&tab_, &CameraLightsTab::sourceTested);
  QTest::mouseClick(tab_.testSourceButton(), Qt::LeftButton);
  EXPECT_TRUE(tab_.testingSource());
  ASSERT_TRUE(vigil::test::waitUntil([&] { return tested.count() == 1; }, 30000));
  EXPECT_TRUE(tab_.sourceText().contains(QStringLiteral("320×240"))) << tab_.sourceText().toStdString();
  EXPECT_TRUE(tab_.sourceText().contains(QStringLiteral(" frames in "))) << tab_.sourceText().toStdString();
  EXPECT_TRUE(tab_.sourcePreview()->hasSignal());

  // A video file that is not there: one line, and the station keeps the choice.
  choose(tab_.sourceKind(), static_cast<int>(hw::SourceKind::VideoFile));
  EXPECT_EQ(doc_.camera(0).source.kind, hw::SourceKind::VideoFile);
  EXPECT_EQ(doc_.camera(0).lights.kind, hw::LightsKind::None);  // simulated lights go with the simulator
  tab_.location()->setText(dir_.filePath(QStringLiteral("missing.mp4")));
  emit tab_.location()->editingFinished();
  EXPECT_EQ(doc_.camera(0).source.location, dir_.filePath(QStringLiteral("missing.mp4")).toStdString());
  QTest::mouseClick(tab_.testSourceButton(), Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return tested.count() == 2; }, 30000));
  EXPECT_TRUE(tab_.sourceText().startsWith(QStringLiteral("The camera does not answer"))) << tab_.sourceText().toStdString();
  EXPECT_FALSE(tab_.sourceText().contains(u'\n'));
  EXPECT_FALSE(tab_.sourcePreview()->hasSignal());
  doc_.undoStack()->undo();
  doc_.undoStack()->undo();
  EXPECT_EQ(doc_.camera(0).source.kind, hw::SourceKind::Sim);
  EXPECT_EQ(tab_.sourceKind()->currentData().toInt(), static_cast<int>(hw::SourceKind::Sim));
}

TEST_F(CameraLightsTabTest, RelayBoardsAreFoundTestedAndAssigned) {
  auto usb = std::make_shared<hw::test::FakeRelayTransport>();
  const auto board = usb->add("AB12C", 4, "1-2");
  tab_.setUsbFactory([usb] { return usb; });
  choose(tab_.lightsKind(), static_cast<int>(hw::LightsKind::Dcttech));
  ASSERT_EQ(doc_.camera(0).lights.kind, hw::LightsKind::Dcttech);
  EXPECT_EQ(doc_.camera(0).lights.relays, (std::vector<int>{1, 2}));
  QSignalSpy found(&tab_, &CameraLightsTab::boardsFound);
  tab_.findBoards();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return found.count() == 1; }, 10000));
  ASSERT_EQ(tab_.boards()->count(), 1) << tab_.boardsText().toStdString();
  EXPECT_TRUE(tab_.boards()->itemText(0).contains(QStringLiteral("AB12C")));
  ASSERT_EQ(tab_.relayButtons().size(), 4);

  QSignalSpy relayed(&tab_, &CameraLightsTab::relayTested);
  const int before = board->transfers;
  QTest::mouseClick(tab_.relayButtons()[1], Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return relayed.count() == 1; }, 10000));
  EXPECT_TRUE(tab_.relayText().startsWith(QStringLiteral("Relay 2 of AB12C"))) << tab_.relayText().toStdString();
  EXPECT_GT(board->transfers, before);
  EXPECT_EQ(board->state, 0);  // off again
  // Unplugged: the test says so.
  board->plugged = false;
  QTest::mouseClick(tab_.relayButtons()[0], Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return relayed.count() == 2; }, 10000));
  EXPECT_TRUE(tab_.relayText().startsWith(QStringLiteral("Relay test failed"))) << tab_.relayText().toStdString();

  // Relay 4 is light 1; light 2 is moved 10 cm; both undoable.
  tab_.relayBox(0)->setValue(4);
  EXPECT_EQ(doc_.camera(0).lights.relays, (std::vector<int>{4, 2}));
  const double x = doc_.camera(0).placements[1].position.x();
  tab_.coordinate(1, CameraLightsTab::PosX)->setValue(x + 0.1);
  EXPECT_NEAR(doc_.camera(0).placements[1].position.x(), x + 0.1, 1e-9);
  doc_.undoStack()->undo();
  EXPECT_NEAR(doc_.camera(0).placements[1].position.x(), x, 1e-9);
  EXPECT_NEAR(tab_.coordinate(1, CameraLightsTab::PosX)->value(), x, 0.005);
  // A relay given to two lights: the configuration's problem is shown.
  tab_.relayBox(1)->setValue(4);
  EXPECT_FALSE(doc_.cameraProblems(0).isEmpty());
}

TEST_F(CameraLightsTabTest, TimingEditsAndTheTestSequenceOnTheSimulatedRig) {
  tab_.settle()->setValue(150);
  EXPECT_EQ(doc_.camera(0).settleMs, 150);
  tab_.watchdog()->setValue(2500);
  EXPECT_EQ(doc_.camera(0).watchdogMs, 2500);
  EXPECT_FALSE(tab_.calibrateTimingButton()->toolTip().isEmpty());
  // Calibrate timing on the simulated rig (no delivery delay): it sets the settle time from
  // what it found, as an undoable edit.
  ASSERT_TRUE(tab_.calibrateTimingButton()->isEnabled());
  QTest::mouseClick(tab_.calibrateTimingButton(), Qt::LeftButton);
  auto* timing = tab_.findChild<QLabel*>(QStringLiteral("timingResult"));
  ASSERT_NE(timing, nullptr);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return timing->text().contains(QLatin1String("ms")); }, 60000));
  EXPECT_TRUE(timing->text().contains(QLatin1String("0 frame(s)"))) << timing->text().toStdString();
  EXPECT_LT(doc_.camera(0).settleMs, 150);
  EXPECT_GT(doc_.camera(0).settleMs, 0);
  doc_.undoStack()->undo();
  EXPECT_EQ(doc_.camera(0).settleMs, 150);

  vigil::gui::SequencePanel* sequence = tab_.sequence();
  QSignalSpy finished(sequence, &vigil::gui::SequencePanel::finished);
  QTest::mouseClick(sequence->runButton(), Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return finished.count() == 1; }, 60000));
  ASSERT_TRUE(sequence->result().has_value()) << sequence->text().toStdString();
  ASSERT_EQ(sequence->result()->lit.size(), 2u);
  ASSERT_EQ(sequence->result()->rises.size(), 2u);
  for (const vigil::LightRise& r : sequence->result()->rises) EXPECT_GT(r.rise, 2.0);
  ASSERT_GE(sequence->views().size(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(sequence->views()[k]->hasSignal());
  EXPECT_TRUE(sequence->captions()[1]->text().startsWith(QStringLiteral("Light 1: +"))) << sequence->captions()[1]->text().toStdString();
  EXPECT_TRUE(sequence->text().contains(QStringLiteral("settle time 150 ms"))) << sequence->text().toStdString();

  // A rig that cannot open: the reason, no frames.
  choose(tab_.lightsKind(), static_cast<int>(hw::LightsKind::Dcttech));
  QTest::mouseClick(sequence->runButton(), Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return finished.count() == 2; }, 60000));
  EXPECT_TRUE(sequence->text().startsWith(QStringLiteral("The sequence failed"))) << sequence->text().toStdString();
}

TEST(CommissioningWindowStation, SaveStationWritesTheFileOrSaysWhyAndKeepsTheChanges) {
  vigil::test::ensureApplication();
  QTemporaryDir dir;
  hw::SimulatedStationRequest r;
  r.cameras = 2;
  r.calibrate = false;
  const QString path = dir.filePath(QStringLiteral("station.json"));
  hw::saveStationConfig(hw::simulatedStation(r), path.toStdString());
  vigil::gui::StationDocument doc;
  ASSERT_TRUE(doc.open(path));
  vigil::gui::CommissioningWindow window;
  auto* save = window.findChild<QPushButton*>(QStringLiteral("saveStation"));
  ASSERT_NE(save, nullptr);
  EXPECT_FALSE(save->isEnabled());  // no station yet
  window.setStation(&doc, 1);
  EXPECT_FALSE(save->isEnabled());  // nothing to save
  window.cameraLightsTab()->settle()->setValue(230);
  EXPECT_EQ(doc.camera(1).settleMs, 230);
  EXPECT_EQ(doc.camera(0).settleMs, hw::loadStationConfig(path.toStdString()).cameras[0].settleMs);
  ASSERT_TRUE(save->isEnabled());
  // The file's place taken by a folder: the save fails, says why, keeps the change.
  ASSERT_TRUE(QFile::remove(path));
  ASSERT_TRUE(QDir().mkdir(path));
  QTest::mouseClick(save, Qt::LeftButton);
  EXPECT_TRUE(window.stationStatus()->text().contains(QStringLiteral("not saved"))) << window.stationStatus()->text().toStdString();
  EXPECT_TRUE(window.stationStatus()->text().contains(QStringLiteral("1 unsaved change")));
  EXPECT_EQ(doc.camera(1).settleMs, 230);
  ASSERT_TRUE(QDir().rmdir(path));
  QTest::mouseClick(save, Qt::LeftButton);
  EXPECT_TRUE(window.stationStatus()->text().startsWith(QStringLiteral("Saved "))) << window.stationStatus()->text().toStdString();
  EXPECT_EQ(hw::loadStationConfig(path.toStdString()).cameras[1].settleMs, 230);
  EXPECT_FALSE(save->isEnabled());
}

}  // namespace
