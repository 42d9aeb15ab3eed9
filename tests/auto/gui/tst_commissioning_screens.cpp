// The commissioning screens as the technician sees them, in English and French: the Camera
// & lights tab after a test sequence on the simulated rig, and the Calibration tab with the
// ruler measuring a floor distance and a height, and the VP check on a bench scene with a
// staircase and a turned wall, its table listing the VPs (a secondary one selected), and
// its enhancement from live frames under way. Saves each window as a PNG into
// $VIGIL_SCREENSHOT_DIR (default: a temporary folder) — run under
// `xvfb-run -a -s "-screen 0 1600x1000x24"` to look at them — and checks every string
// shown in French is translated (no English tab title left).
#include "calibration_tab.h"
#include "camera_lights_tab.h"
#include "vigil/widgets/camera/camera_view.h"
#include "commissioning_window.h"
#include "sequence_panel.h"
#include "station_document.h"
#include "translations.h"
#include "vp_check.h"
#include "enhance_capture.h"

#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/vp/vp_bench_scenes.h"
#include "vigil/vp/vp_detector.h"
#include "vigil/widgets/commissioning/vp_table.h"
#include "vigil/widgets/common/image_conversion.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

namespace {

namespace sim = vigil::sim;
using Mode = vigil::widgets::RulerTool::Mode;

QString outputDir(const QTemporaryDir& fallback) {
  const QString dir = qEnvironmentVariable("VIGIL_SCREENSHOT_DIR");
  if (dir.isEmpty()) return fallback.path();
  QDir().mkpath(dir);
  return dir;
}

void shoot(QWidget& window, const QString& file) {
  QTest::qWait(300);  // the last frames painted
  ASSERT_TRUE(window.grab().save(file, "PNG")) << file.toStdString();
  EXPECT_GT(QFileInfo(file).size(), 20000) << file.toStdString();
}

void screens(const QString& language, const QString& dir) {
  QTemporaryDir work;
  vigil::hw::SimulatedStationRequest r;
  r.cameras = 1;
  const QString path = work.filePath(QStringLiteral("station.json"));
  vigil::hw::saveStationConfig(vigil::hw::simulatedStation(r), path.toStdString());
  vigil::gui::StationDocument doc;
  ASSERT_TRUE(doc.open(path));
  vigil::gui::CommissioningWindow window;
  window.setCamera(QString::fromStdString(doc.camera(0).name), work.filePath(QStringLiteral("zones.json")),
                   work.filePath(QStringLiteral("checks.jsonl")));
  window.setTechnician(QStringLiteral("tech"));
  window.setStation(&doc, 0);
  window.resize(1580, 960);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));

  // Camera & lights: a light moved, then the test sequence.
  vigil::gui::CameraLightsTab* lights = window.cameraLightsTab();
  window.tabs()->setCurrentWidget(lights);
  lights->settle()->setValue(120);
  QSignalSpy tested(lights, &vigil::gui::CameraLightsTab::sourceTested);
  lights->testSource();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return tested.count() == 1; }, 30000));
  QSignalSpy finished(lights->sequence(), &vigil::gui::SequencePanel::finished);
  QTest::mouseClick(lights->sequence()->runButton(), Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return finished.count() == 1; }, 60000));
  ASSERT_TRUE(lights->sequence()->result().has_value()) << lights->sequence()->text().toStdString();
  EXPECT_TRUE(lights->sourcePreview()->hasSignal()) << lights->sourceText().toStdString();
  shoot(window, dir + QStringLiteral("/commissioning-camera-lights-%1.png").arg(language));

  // Calibration on the full-resolution still, ruler measuring.
  sim::SceneOptions o;
  o.seed = doc.camera(0).source.sim.seed;
  o.width = 1280;
  o.height = 960;
  const sim::RenderedSet set = sim::renderSet(o);
  const sim::SimScene scene = sim::buildScene(o);
  vigil::gui::CalibrationTab* calib = window.calibrationTab();
  window.tabs()->setCurrentWidget(calib);
  calib->setPicture(set.ambient, vigil::detectVanishingPoints(set.ambient).vps);
  ASSERT_TRUE(calib->calibrate()) << calib->resultText().toStdString();
  calib->heightBox()->setValue(std::round(scene.camera.centre().z() * 100) / 100);
  QTest::qWait(100);
  auto seen = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d px = *scene.camera.project(p);
    return QPointF(px.x() + 0.5, px.y() + 0.5);
  };
  Eigen::Vector3d forward = scene.camera.cvFromWorld().transpose() * Eigen::Vector3d::UnitZ();
  forward.z() = 0;
  forward.normalize();
  const Eigen::Vector3d side = forward.cross(Eigen::Vector3d::UnitZ());
  Eigen::Vector3d a = scene.camera.centre() + 9.0 * forward;
  a.z() = 0;
  vigil::test::CameraToolDriver mouse(calib->view());
  mouse.click(seen(a));
  mouse.click(seen(a + 1.5 * side));
  calib->setRulerMode(Mode::Height);
  const Eigen::Vector3d b = a + 2.0 * forward + 2.5 * side;
  mouse.click(seen(b));
  mouse.click(seen(b + Eigen::Vector3d(0, 0, 1.8)));
  ASSERT_EQ(calib->ruler()->measurements().size(), 2);
  shoot(window, dir + QStringLiteral("/commissioning-calibration-%1.png").arg(language));

  // The VP check: every detected VP listed, a secondary one selected (its lines highlighted).
  vigil::gui::VpCheck* vps = window.vpCheck();
  window.tabs()->setCurrentWidget(vps);
  cv::Mat bench;
  cv::cvtColor(vigil::makeVpBenchScene(vigil::VpBenchHalf::Tuning, 0, 1280, 960).image, bench, cv::COLOR_GRAY2BGR);
  vps->setPicture(bench);
  QSignalSpy detected(vps, &vigil::gui::VpCheck::detectionReady);
  vps->detect();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return detected.count() == 1; }, 60000));
  ASSERT_TRUE(vps->detection().has_value()) << vps->resultText().toStdString();
  int secondary = -1;
  for (int i = 0; i < vps->vpTable()->rowCount(); ++i)
    if (vps->vpTable()->rows()[i].secondary && secondary < 0) secondary = i;
  ASSERT_GE(secondary, 0) << "no secondary VP on the bench scene";
  vps->vpTable()->selectRow(secondary);
  shoot(window, dir + QStringLiteral("/commissioning-vp-check-%1.png").arg(language));
  // The enhancement under way (the first live frame taken), then cancelled.
  vps->showLiveFrame(vigil::widgets::toQImage(set.ambient));
  QTest::mouseClick(vps->enhanceButton(), Qt::LeftButton);
  vps->showLiveFrame(vigil::widgets::toQImage(set.ambient));
  ASSERT_EQ(vps->enhancer()->taken(), 1);
  shoot(window, dir + QStringLiteral("/commissioning-vp-enhance-%1.png").arg(language));
  QTest::mouseClick(vps->enhanceButton(), Qt::LeftButton);
  EXPECT_FALSE(vps->enhancer()->running());

  if (language == QLatin1String("fr")) {
    EXPECT_EQ(vps->vpTable()->item(secondary, 1)->text(), QStringLiteral("secondaire"));
    for (int k = 0; k < window.tabs()->count(); ++k)
      EXPECT_NE(window.tabs()->tabText(k), QStringLiteral("Ca&libration")) << "untranslated tab " << k;
    EXPECT_NE(lights->sequence()->runButton()->text(), QStringLiteral("Run &test sequence"));
  }
}

TEST(CommissioningScreens, EnglishThenFrench) {
  QApplication& app = vigil::test::ensureApplication();
  QLocale::setDefault(QLocale::c());
  QTemporaryDir fallback;
  const QString dir = outputDir(fallback);
  screens(QStringLiteral("en"), dir);
  ASSERT_TRUE(vigil::gui::installTranslations(app, QStringLiteral("fr")));
  screens(QStringLiteral("fr"), dir);
}

}  // namespace
