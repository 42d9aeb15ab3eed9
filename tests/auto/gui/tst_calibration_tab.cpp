// The Calibration tab on a rendered station, with real widgets and a real station file: the
// detected VPs give the focal length within 2 % and the horizon; the ruler, clicked through
// the camera view (QTest), measures 1 m on the floor and a 1.8 m height within 3 % with the
// camera height, and a known floor length gives the camera height back; VPs that cannot be
// orthogonal are refused; accepting puts the calibration into the station (undoable) and
// saving writes it and audits it.
#include "calibration_tab.h"
#include "commissioning_window.h"
#include "station_document.h"
#include "vp_check.h"

#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/vp/vp_detector.h"
#include "vigil/widgets/camera/camera_view.h"

#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QTemporaryDir>
#include <QSignalSpy>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

namespace {

using vigil::gui::CalibrationTab;
using Mode = vigil::widgets::RulerTool::Mode;
namespace sim = vigil::sim;

// "1.02 m" -> 1.02 (the tests run in the C locale).
double labelMetres(const QString& label) { return label.section(u' ', 0, 0).toDouble(); }

class CalibrationTabTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vigil::test::ensureApplication();
    QLocale::setDefault(QLocale::c());
    options_.kind = sim::SceneKind::Station;
    // The still of a full-resolution stream, as the simulated station is commissioned.
    options_.seed = 1;
    options_.width = 1280;
    options_.height = 960;
    set_ = new sim::RenderedSet(sim::renderSet(options_));
    scene_ = new sim::SimScene(sim::buildScene(options_));
    detected_ = new vigil::VpResult(vigil::detectVanishingPoints(set_->ambient));
  }
  static void TearDownTestSuite() {
    delete set_;
    delete scene_;
    delete detected_;
  }
  // Where world point p is seen, in the view's continuous pixels.
  static QPointF seen(const Eigen::Vector3d& p) {
    const Eigen::Vector2d px = *scene_->camera.project(p);
    return {px.x() + 0.5, px.y() + 0.5};
  }
  // A floor point 10 m in front of the camera, well inside the picture.
  static Eigen::Vector3d floorAhead() {
    const Eigen::Vector3d c = scene_->camera.centre();
    Eigen::Vector3d forward = scene_->camera.cvFromWorld().transpose() * Eigen::Vector3d::UnitZ();
    forward.z() = 0;
    const Eigen::Vector3d p = c + 10.0 * forward.normalized();
    return {p.x(), p.y(), 0.0};
  }
  void showTab() {
    tab_.resize(1600, 1000);
    tab_.setPicture(set_->ambient, detected_->vps);
    tab_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&tab_));
  }

  static sim::SceneOptions options_;
  static sim::RenderedSet* set_;
  static sim::SimScene* scene_;
  static vigil::VpResult* detected_;
  CalibrationTab tab_;
  QTemporaryDir dir_;
};

sim::SceneOptions CalibrationTabTest::options_;
sim::RenderedSet* CalibrationTabTest::set_ = nullptr;
sim::SimScene* CalibrationTabTest::scene_ = nullptr;
vigil::VpResult* CalibrationTabTest::detected_ = nullptr;

TEST_F(CalibrationTabTest, DetectedVpsGiveTheFocalLengthAndTheRulerMeasuresTheFloor) {
  showTab();
  int ticked = 0;
  for (int i = 0; i < tab_.vpList()->count(); ++i) ticked += tab_.vpList()->item(i)->checkState() == Qt::Checked;
  EXPECT_EQ(ticked, 2);  // the best orthogonal pair, as the simulated station is commissioned
  ASSERT_TRUE(tab_.calibrate()) << tab_.resultText().toStdString();
  const double truthFocal = scene_->camera.intrinsics().fx;
  EXPECT_NEAR(tab_.intrinsics()->focal, truthFocal, 0.02 * truthFocal);
  EXPECT_TRUE(tab_.ruler()->horizon().has_value());
  EXPECT_TRUE(tab_.resultText().contains(QStringLiteral("Focal length"))) << tab_.resultText().toStdString();

  vigil::test::CameraToolDriver mouse(tab_.view());
  const Eigen::Vector3d a = floorAhead();
  // Without a scale the ruler says so.
  mouse.click(seen(a));
  mouse.click(seen(a + Eigen::Vector3d(0.6, 0.8, 0)));
  EXPECT_TRUE(tab_.measureText().contains(QStringLiteral("No metric scale"))) << tab_.measureText().toStdString();
  tab_.clearMeasurements();

  tab_.heightBox()->setValue(scene_->camera.centre().z());
  mouse.click(seen(a));
  mouse.click(seen(a + Eigen::Vector3d(0.6, 0.8, 0)));
  ASSERT_EQ(tab_.ruler()->measurements().size(), 1);
  EXPECT_NEAR(labelMetres(tab_.ruler()->measurements().back().label), 1.0, 0.03);
  EXPECT_TRUE(tab_.measureText().startsWith(QStringLiteral("Floor distance"))) << tab_.measureText().toStdString();

  tab_.setRulerMode(Mode::Height);
  mouse.click(seen(a));
  mouse.click(seen(a + Eigen::Vector3d(0, 0, 1.8)));
  ASSERT_EQ(tab_.ruler()->measurements().size(), 2);
  EXPECT_NEAR(labelMetres(tab_.ruler()->measurements().back().label), 1.8, 0.03 * 1.8);
  // A click above the horizon sees no floor, and says so.
  tab_.setRulerMode(Mode::FloorDistance);
  mouse.click(QPointF(320, 2));
  mouse.click(seen(a));
  EXPECT_TRUE(tab_.measureText().contains(QStringLiteral("horizon"))) << tab_.measureText().toStdString();
}

TEST_F(CalibrationTabTest, AKnownLengthOnTheFloorGivesTheCameraHeight) {
  showTab();
  ASSERT_TRUE(tab_.calibrate()) << tab_.resultText().toStdString();
  EXPECT_FALSE(tab_.cameraHeight().has_value());
  EXPECT_FALSE(tab_.scaleFromKnownLength());
  tab_.setRulerMode(Mode::KnownLength);
  vigil::test::CameraToolDriver mouse(tab_.view());
  const Eigen::Vector3d a = floorAhead();
  mouse.click(seen(a));
  mouse.click(seen(a + Eigen::Vector3d(2.0, 0, 0)));
  ASSERT_TRUE(tab_.ruler()->knownLength().has_value());
  tab_.knownLengthBox()->setValue(2.0);
  ASSERT_TRUE(tab_.scaleFromKnownLength()) << tab_.measureText().toStdString();
  const double truth = scene_->camera.centre().z();
  EXPECT_NEAR(*tab_.cameraHeight(), truth, 0.03 * truth);
}

TEST_F(CalibrationTabTest, VpsThatCannotBeOrthogonalAreRefused) {
  tab_.resize(1300, 800);
  tab_.setPicture(set_->ambient, {{500, 60, 1, vigil::VpLabel::Tracks}, {600, 90, 1, vigil::VpLabel::Vertical}});
  for (int i = 0; i < tab_.vpList()->count(); ++i) tab_.vpList()->item(i)->setCheckState(Qt::Checked);
  EXPECT_FALSE(tab_.calibrate());
  EXPECT_TRUE(tab_.resultText().contains(QStringLiteral("not of orthogonal directions"))) << tab_.resultText().toStdString();
  EXPECT_FALSE(tab_.intrinsics().has_value());
  EXPECT_FALSE(tab_.accept());
}

TEST_F(CalibrationTabTest, AcceptingPutsItIntoTheStationUndoablyAndSavingAuditsIt) {
  vigil::hw::SimulatedStationRequest r;
  r.cameras = 1;
  r.calibrate = false;
  const QString path = dir_.filePath(QStringLiteral("station.json"));
  vigil::hw::saveStationConfig(vigil::hw::simulatedStation(r), path.toStdString());
  vigil::gui::StationDocument doc;
  ASSERT_TRUE(doc.open(path));
  std::vector<std::string> audited;
  doc.setAuditSink([&](const std::string& what, const std::string&, const std::string& after) {
    audited.push_back(what + " = " + after);
  });
  vigil::gui::CommissioningWindow window;
  window.setStation(&doc, 0);
  window.setTechnician(QStringLiteral("tech"));
  CalibrationTab* tab = window.calibrationTab();
  tab->setPicture(set_->ambient, detected_->vps);
  ASSERT_TRUE(tab->calibrate());
  tab->heightBox()->setValue(3.0);
  ASSERT_TRUE(tab->accept()) << tab->resultText().toStdString();
  ASSERT_TRUE(doc.camera(0).calibration.has_value());
  EXPECT_EQ(doc.camera(0).calibration->acceptedBy, "tech");
  EXPECT_EQ(doc.camera(0).calibration->heightM, 3.0);
  EXPECT_EQ(doc.camera(0).calibration->acceptedVps.size(), 2u);
  EXPECT_NEAR(doc.camera(0).calibration->focalPx, tab->intrinsics()->focal, 1e-9);
  EXPECT_TRUE(window.stationStatus()->text().contains(QStringLiteral("1 unsaved change")))
      << window.stationStatus()->text().toStdString();
  doc.undoStack()->undo();
  EXPECT_FALSE(doc.camera(0).calibration.has_value());
  EXPECT_FALSE(tab->intrinsics().has_value());
  doc.undoStack()->redo();
  ASSERT_TRUE(doc.camera(0).calibration.has_value());
  EXPECT_TRUE(tab->resultText().startsWith(QStringLiteral("Stored calibration"))) << tab->resultText().toStdString();
  ASSERT_TRUE(doc.save()) << doc.lastError().toStdString();
  const vigil::hw::StationConfig reread = vigil::hw::loadStationConfig(path.toStdString());
  ASSERT_TRUE(reread.cameras[0].calibration.has_value());
  EXPECT_EQ(reread.cameras[0].calibration->acceptedBy, "tech");
  ASSERT_EQ(audited.size(), 1u);
  EXPECT_EQ(audited[0].rfind("cam " + doc.camera(0).name + ": calibration = f ", 0), 0u) << audited[0];
}

TEST_F(CalibrationTabTest, TheTechniciansStillFromAFileIsDetectedOnTheVpTabAndCalibratedHere) {
  const QString still = dir_.filePath(QStringLiteral("snapshot.png"));
  ASSERT_TRUE(cv::imwrite(still.toStdString(), set_->ambient));
  vigil::gui::CommissioningWindow window;
  window.resize(1600, 1000);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  vigil::gui::VpCheck* vps = window.vpCheck();
  EXPECT_FALSE(vps->openPicture(dir_.filePath(QStringLiteral("missing.png"))));
  EXPECT_TRUE(vps->resultText().contains(QStringLiteral("missing.png"))) << vps->resultText().toStdString();
  ASSERT_TRUE(vps->openPicture(still));
  QSignalSpy ready(vps, &vigil::gui::VpCheck::detectionReady);
  vps->detect();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == 1; }, 60000));
  CalibrationTab* tab = window.calibrationTab();
  ASSERT_TRUE(tab->hasPicture());
  ASSERT_TRUE(tab->calibrate()) << tab->resultText().toStdString();
  EXPECT_NEAR(tab->intrinsics()->focal, scene_->camera.intrinsics().fx, 0.02 * scene_->camera.intrinsics().fx);
  EXPECT_FALSE(tab->resultText().contains(QStringLiteral("only")));  // a full-resolution still
}

// On a 640×480 live frame the detected zenith is far off (seed 4: the focal length 37 % too
// long); lines drawn along the vertical edges at both sides of the picture give it back.
TEST_F(CalibrationTabTest, LinesDrawnAlongVerticalsReplaceAPoorlyDetectedZenith) {
  sim::SceneOptions o;
  o.seed = 4;
  o.width = 640;
  o.height = 480;
  const sim::RenderedSet small = sim::renderSet(o);
  const sim::SimScene world = sim::buildScene(o);
  vigil::VanishingPoint zenith;
  for (const vigil::VanishingPoint& v : world.vps)
    if (v.label == vigil::VpLabel::Vertical) zenith = v;
  ASSERT_FALSE(zenith.atInfinity());
  const double truth = world.camera.intrinsics().fx;

  vigil::gui::CommissioningWindow window;
  window.resize(1600, 1000);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  vigil::gui::VpCheck* vps = window.vpCheck();
  vps->setPicture(small.ambient);
  QSignalSpy ready(vps, &vigil::gui::VpCheck::detectionReady);
  vps->detect();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == 1; }, 60000));
  CalibrationTab* tab = window.calibrationTab();
  ASSERT_TRUE(tab->calibrate()) << tab->resultText().toStdString();
  EXPECT_GT(std::abs(tab->intrinsics()->focal / truth - 1), 0.05);  // the detection alone
  EXPECT_TRUE(tab->resultText().contains(QStringLiteral("only 640 px"))) << tab->resultText().toStdString();
  EXPECT_FALSE(tab->addManualVp(vigil::VpLabel::Vertical));  // no lines yet

  // Two lines towards the true zenith, near the left and right edges of the picture.
  window.tabs()->setCurrentWidget(vps);
  vigil::test::CameraToolDriver mouse(vps->view());
  const QPointF z(zenith.x + 0.5, zenith.y + 0.5);
  for (double x0 : {40.0, 600.0}) {
    const QPointF top(x0, 10.0);
    mouse.drag(top, top + (z - top) * ((470.0 - 10.0) / (z.y() - 10.0)));
  }
  ASSERT_TRUE(vps->check().has_value()) << vps->resultText().toStdString();
  const int before = tab->vpList()->count();
  ASSERT_TRUE(tab->addManualVp(vigil::VpLabel::Vertical));
  ASSERT_EQ(tab->vpList()->count(), before + 1);
  EXPECT_TRUE(tab->vpList()->item(before)->text().contains(QStringLiteral("your lines")));
  int ticked = 0;
  for (int i = 0; i < tab->vpList()->count(); ++i) ticked += tab->vpList()->item(i)->checkState() == Qt::Checked;
  EXPECT_EQ(ticked, 2);  // the detected tracks and your vertical
  ASSERT_TRUE(tab->calibrate()) << tab->resultText().toStdString();
  EXPECT_NEAR(tab->intrinsics()->focal, truth, 0.02 * truth);
}

}  // namespace
