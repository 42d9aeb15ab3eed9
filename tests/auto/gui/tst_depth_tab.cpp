// The commissioning Depth tab on the simulated station's depth camera: the floor's normal
// agrees with the vertical VP within a degree and the camera height comes within 2 cm of the
// truth; VPs that are off are flagged "VP or calibration suspect"; a frame that is not depth
// and a camera without a depth sensor are said in the panel. Under Xvfb (xcb) it also draws
// the planes in 3D, and with VIGIL_DEPTH_SCREENSHOT=FILE saves the commissioning window.
#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QTabWidget>

#include "commissioning_window.h"
#include "depth_tab.h"
#include "station_document.h"
#include "vigil/hw/station/simulated_station.h"
#include "qt_test_application.h"
#include "vigil/hw/depth_source.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/widgets/depth/cloud_view_3d.h"

namespace {

using namespace vigil;

std::shared_ptr<hw::SimStation> depthStation() {
  hw::SimStationOptions o;
  o.scene.seed = 2;
  o.depthMount = true;
  return std::make_shared<hw::SimStation>(o);
}

std::shared_ptr<hw::DepthSource> depthOf(const std::shared_ptr<hw::SimStation>& station) {
  hw::DepthSourceSpec spec;
  spec.kind = "sim";
  spec.station = station;
  return hw::openDepthSource(spec);
}

bool waitForPlanes(gui::DepthTab& tab) {
  bool ready = false;
  const auto c = QObject::connect(&tab, &gui::DepthTab::planesReady, [&] { ready = true; });
  const bool ok = test::waitUntil([&] { return ready; }, 30000);
  QObject::disconnect(c);
  return ok;
}

TEST(DepthTab, TheStationsFloorConfirmsTheVerticalVpAndGivesTheHeight) {
  test::ensureApplication();
  const auto station = depthStation();
  gui::CommissioningWindow window;
  window.resize(1600, 1000);
  gui::DepthTab& tab = *window.depthTab();
  window.tabs()->setCurrentWidget(&tab);
  window.show();
  tab.setDepthSource(depthOf(station));
  tab.setColourCalibration(station->world().camera.intrinsics().K(), station->world().vps);
  tab.capture();
  ASSERT_TRUE(waitForPlanes(tab));
  ASSERT_TRUE(tab.result().has_value());
  const gui::DepthTabResult& r = *tab.result();
  ASSERT_TRUE(r.error.isEmpty()) << r.error.toStdString();
  ASSERT_TRUE(r.agreement && r.agreement->floor && r.agreement->cameraHeight);
  EXPECT_LT(r.agreement->angles.front().angleDeg, 1.0);
  const double truth = station->world().camera.centre().z() - 1.1;  // the platform top at 1.1 m
  EXPECT_NEAR(*r.agreement->cameraHeight, truth, 0.02);
  EXPECT_FALSE(r.agreement->suspect);
  EXPECT_TRUE(tab.resultText().contains(QStringLiteral("Camera height")));
  EXPECT_FALSE(tab.resultText().contains(QStringLiteral("suspect")));
  if (tab.view() && tab.view()->renderingAvailable()) {
    tab.view()->renderedImage();
    EXPECT_GT(tab.view()->drawnPoints(), 100000) << "the cloud is drawn";
  }
  if (const QByteArray path = qgetenv("VIGIL_DEPTH_SCREENSHOT"); !path.isEmpty()) {
    if (tab.view()) {  // a three-quarter view: the planes, their normals, the camera's frustum
      tab.view()->setViewpoint(widgets::CloudViewpoint::Front);
      tab.view()->rotate(35, 25);
    }
    test::processEventsFor(300);
    EXPECT_TRUE(window.grab().save(QString::fromLocal8Bit(path), "PNG"));
  }
}

TEST(DepthTab, VpsThatAreOffAreSuspect) {
  test::ensureApplication();
  const auto station = depthStation();
  gui::DepthTab tab;
  tab.setDepthSource(depthOf(station));
  std::vector<VanishingPoint> vps = station->world().vps;
  for (VanishingPoint& v : vps)
    if (v.label == VpLabel::Vertical && v.w == 1.0) v.x += 50;  // a "vertical" leaning about 3.5°
  tab.setColourCalibration(station->world().camera.intrinsics().K(), vps);
  tab.capture();
  ASSERT_TRUE(waitForPlanes(tab));
  ASSERT_TRUE(tab.result()->agreement.has_value());
  EXPECT_TRUE(tab.result()->agreement->suspect);
  EXPECT_TRUE(tab.resultText().contains(QStringLiteral("VP or calibration suspect")));
}

TEST(DepthTab, BadFramesAndNoSensorAreSaidAndNothingStops) {
  test::ensureApplication();
  gui::DepthTab tab;
  tab.capture();
  EXPECT_TRUE(tab.resultText().contains(QStringLiteral("no depth sensor")));
  hw::DepthFrame eightBit;
  eightBit.depthMm = cv::Mat(480, 640, CV_8U, cv::Scalar(9));
  eightBit.intrinsics = {525, 525, 319.5, 239.5, 640, 480};
  tab.showDepthFrame(eightBit);
  ASSERT_TRUE(waitForPlanes(tab));
  EXPECT_FALSE(tab.result()->error.isEmpty());
  EXPECT_TRUE(tab.resultText().contains(QStringLiteral("goes on without depth")));
  hw::DepthFrame absurd;
  absurd.depthMm = cv::Mat(480, 640, CV_16U, cv::Scalar(2000));
  absurd.intrinsics = {5, 5, 319.5, 239.5, 640, 480};
  tab.showDepthFrame(absurd);
  ASSERT_TRUE(waitForPlanes(tab));
  EXPECT_TRUE(tab.resultText().contains(QStringLiteral("absurd")));
}

// The station file's depth sensor reaches the Depth tab when the window is given the station:
// a camera hung for its simulated Kinect-class sensor gives planes; a camera without one says so.
TEST(DepthTab, TheStationFilesDepthSensorIsUsed) {
  test::ensureApplication();
  hw::SimulatedStationRequest r;
  r.cameras = 2;
  r.calibrate = false;
  hw::StationConfig config = hw::simulatedStation(r);
  config.cameras[0].source.sim.depthMount = true;
  config.cameras[0].depth = hw::DepthConfig{};
  gui::StationDocument document;
  document.setConfig(config);
  gui::CommissioningWindow window;
  window.setStation(&document, 1);
  window.depthTab()->capture();
  EXPECT_TRUE(window.depthTab()->resultText().contains(QLatin1String("no depth sensor"))) << window.depthTab()->resultText().toStdString();
  window.setStation(&document, 0);
  window.depthTab()->capture();
  ASSERT_TRUE(waitForPlanes(*window.depthTab()));
  ASSERT_TRUE(window.depthTab()->result().has_value());
  EXPECT_TRUE(window.depthTab()->result()->error.isEmpty()) << window.depthTab()->result()->error.toStdString();
}

}  // namespace
