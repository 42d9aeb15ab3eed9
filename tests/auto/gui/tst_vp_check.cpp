// The technician's VP check on a rendered station: detection off the GUI thread, two lines
// dragged by hand (QTest) towards the true tracks VP meet within a fraction of a degree of
// the detected tracks VP, and the check is appended to a real log file as one JSON line;
// without two lines nothing is recorded. On a bench scene with a wall turned about the
// vertical (a secondary VP, not Manhattan) the table lists every detected VP best first, the
// secondary one marked and found where the wall's true VP is; selecting its row highlights
// its lines, and the log records each VP's support and whether it is secondary. "Enhance
// from 6 frames" on shaken, down-sampled live frames gives a picture of twice the size closer
// to the scene than bicubic up-scaling and detects on it; a camera that stops gives a reason,
// and a cancel leaves the picture as it was.
#include "vp_check.h"

#include "enhance_capture.h"
#include "still_picture.h"

#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/vp/manual_vp.h"
#include "vigil/vp/vp_bench_scenes.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/commissioning/line_tool.h"
#include "vigil/widgets/commissioning/vp_table.h"
#include "vigil/widgets/overlays/vp_overlay.h"
#include "vigil/enhance/multi_frame.h"
#include "vigil/widgets/common/image_conversion.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QPushButton>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <random>
#include <filesystem>

namespace {

using vigil::gui::VpCheck;

class VpCheckTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  QTemporaryDir dir_;
};

TEST_F(VpCheckTest, HandDrawnRailsMeetTheDetectedTracksVpAndTheCheckIsLogged) {
  vigil::sim::SceneOptions o;
  o.kind = vigil::sim::SceneKind::Station;
  o.seed = 4;
  o.width = 640;
  o.height = 480;
  const vigil::sim::RenderedSet set = vigil::sim::renderSet(o);
  double tx = 0, ty = 0;
  bool found = false;
  for (const auto& v : set.truth["vps"])
    if (v["label"] == "tracks" && v["w"].get<double>() == 1.0) tx = v["x"], ty = v["y"], found = true;
  ASSERT_TRUE(found);

  VpCheck check;
  check.resize(1200, 700);
  const QString log = dir_.filePath(QStringLiteral("checks.jsonl"));
  check.setCamera(QStringLiteral("platform 1"), log);
  check.setTechnician(QStringLiteral("tech"));
  check.setPicture(set.ambient);
  check.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&check));
  QSignalSpy ready(&check, &VpCheck::detectionReady);
  check.detect();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == 1; }, 60000));
  ASSERT_TRUE(check.detection().has_value()) << check.resultText().toStdString();
  EXPECT_FALSE(check.recordCheck());  // no lines yet

  // Two lines from the bottom of the picture towards the true VP (engine pixel centres are
  // at +0.5 in the tool's continuous coordinates).
  vigil::test::CameraToolDriver driver(check.view());
  for (double x0 : {120.0, 520.0}) {
    const QPointF a(x0, 470.0), vp(tx + 0.5, ty + 0.5);
    driver.drag(a, a + (vp - a) * 0.6);
  }
  ASSERT_EQ(check.lineTool()->lines().size(), 2);
  ASSERT_TRUE(check.check().has_value()) << check.resultText().toStdString();
  const auto& r = *check.check();
  ASSERT_GE(r.nearest, 0);
  EXPECT_EQ(check.detection()->vps[static_cast<size_t>(r.nearest)].label, vigil::VpLabel::Tracks);
  EXPECT_LT(r.angleDeg, 0.5) << check.resultText().toStdString();
  EXPECT_NEAR(r.manual.vp.x, tx, 6.0);
  EXPECT_NEAR(r.manual.vp.y, ty, 6.0);

  ASSERT_TRUE(check.recordCheck()) << check.resultText().toStdString();
  ASSERT_TRUE(check.recordCheck());
  QFile f(log);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = f.readAll().split('\n');
  ASSERT_EQ(lines.size(), 3);  // two entries and the final newline
  EXPECT_EQ(std::filesystem::status(log.toStdString()).permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);  // mode 600
  const QJsonObject e = QJsonDocument::fromJson(lines[0]).object();
  EXPECT_EQ(e.value(QStringLiteral("camera")).toString(), QStringLiteral("platform 1"));
  EXPECT_EQ(e.value(QStringLiteral("technician")).toString(), QStringLiteral("tech"));
  EXPECT_TRUE(e.contains(QStringLiteral("angle_deg")));
  EXPECT_EQ(e.value(QStringLiteral("lines")).toArray().size(), 2);
}

TEST_F(VpCheckTest, LinesOnOneLineGiveAReasonAndAnUnwritableLogAnError) {
  VpCheck check;
  check.setCamera(QStringLiteral("cam"), QStringLiteral("/proc/vigil-no-such/checks.jsonl"));
  check.setPicture(cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90)));
  vigil::widgets::CameraToolEvent e;
  e.button = Qt::LeftButton;
  auto line = [&](QPointF a, QPointF b) {
    e.imagePos = a, e.widgetPos = a * 2.0;
    check.lineTool()->mousePress(e);
    e.imagePos = b, e.widgetPos = b * 2.0;
    check.lineTool()->mouseRelease(e);
  };
  line({10, 10}, {50, 50});
  line({60, 60}, {100, 100});
  EXPECT_FALSE(check.check().has_value());
  EXPECT_TRUE(check.resultText().contains(QStringLiteral("one line"))) << check.resultText().toStdString();
  line({10, 100}, {100, 10});
  ASSERT_TRUE(check.check().has_value());
  EXPECT_FALSE(check.recordCheck());
  EXPECT_TRUE(check.resultText().contains(QStringLiteral("not recorded"))) << check.resultText().toStdString();
}


TEST_F(VpCheckTest, TheTableListsEveryVpBestFirstWithTheSecondaryOnesMarked) {
  // Tuning scene 0: tracks, horizontal, vertical, a staircase and a turned wall.
  const vigil::VpBenchScene scene = vigil::makeVpBenchScene(vigil::VpBenchHalf::Tuning, 0, 640, 480);
  const vigil::VanishingPoint* wall = nullptr;
  for (const auto& t : scene.truth)
    if (t.name == "turned-wall" && t.scorable) wall = &t.vp;
  ASSERT_NE(wall, nullptr);
  cv::Mat bgr;
  cv::cvtColor(scene.image, bgr, cv::COLOR_GRAY2BGR);

  VpCheck check;
  check.resize(1200, 800);
  const QString log = dir_.filePath(QStringLiteral("checks.jsonl"));
  check.setCamera(QStringLiteral("concourse"), log);
  check.setPicture(bgr);
  check.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&check));
  EXPECT_EQ(check.vpTable()->rowCount(), 0);
  QSignalSpy ready(&check, &VpCheck::detectionReady);
  check.detect();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == 1; }, 60000));
  ASSERT_TRUE(check.detection().has_value()) << check.resultText().toStdString();
  const vigil::VpResult& d = *check.detection();

  vigil::widgets::VpTable* table = check.vpTable();
  ASSERT_EQ(table->rowCount(), static_cast<int>(d.vps.size()));
  ASSERT_EQ(d.support.size(), d.vps.size());
  std::vector<vigil::VanishingPoint> secondary;
  int secondaryRow = -1;
  for (int i = 0; i < table->rowCount(); ++i) {
    const vigil::VanishingPoint& v = d.vps[static_cast<size_t>(i)];
    const bool other = v.label == vigil::VpLabel::Other;
    EXPECT_EQ(table->item(i, 0)->text(), QString::number(i + 1));
    EXPECT_EQ(table->item(i, 1)->text(),
              other ? QStringLiteral("secondary") : QString::fromLatin1(vigil::toString(v.label)));
    EXPECT_EQ(table->item(i, 1)->font().italic(), other);
    EXPECT_EQ(table->item(i, 2)->text().contains(QStringLiteral("at infinity")), v.atInfinity());
    EXPECT_TRUE(table->item(i, 3)->text().startsWith(QStringLiteral("%1 line").arg(d.support[static_cast<size_t>(i)])))
        << table->item(i, 3)->text().toStdString();
    EXPECT_EQ(table->rows()[i].secondary, other);
    if (other) secondary.push_back(v), secondaryRow = i;
    if (i > 0 && !other && d.vps[static_cast<size_t>(i - 1)].label == vigil::VpLabel::Other)
      ADD_FAILURE() << "a Manhattan VP listed after a secondary one at row " << i;
  }
  // The wall's VP is among the secondary ones, where the scene puts it.
  ASSERT_FALSE(secondary.empty());
  EXPECT_LT(vigil::nearestVp(*wall, secondary, scene.focal, 640, 480).second, 1.0);

  // Selecting a row highlights that VP in the overlay; clearing the selection, none.
  table->selectRow(secondaryRow);
  EXPECT_EQ(check.overlay()->highlighted(), secondaryRow);
  table->clearSelection();
  EXPECT_EQ(check.overlay()->highlighted(), -1);

  // Two lines by hand and the check recorded: each VP with its support and secondary flag.
  vigil::widgets::CameraToolEvent e;
  e.button = Qt::LeftButton;
  for (const auto& [a, b] : {std::pair{QPointF(100, 400), QPointF(200, 300)}, std::pair{QPointF(500, 400), QPointF(420, 300)}}) {
    e.imagePos = a, e.widgetPos = a * 2.0;
    check.lineTool()->mousePress(e);
    e.imagePos = b, e.widgetPos = b * 2.0;
    check.lineTool()->mouseRelease(e);
  }
  ASSERT_TRUE(check.recordCheck()) << check.resultText().toStdString();
  QFile f(log);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QJsonArray vps = QJsonDocument::fromJson(f.readAll().split('\n')[0]).object().value(QStringLiteral("detected_vps")).toArray();
  ASSERT_EQ(vps.size(), static_cast<int>(d.vps.size()));
  for (int i = 0; i < vps.size(); ++i) {
    const QJsonObject o = vps[i].toObject();
    EXPECT_EQ(o.value(QStringLiteral("support")).toInt(-1), d.support[static_cast<size_t>(i)]);
    EXPECT_EQ(o.value(QStringLiteral("secondary")).toBool(), d.vps[static_cast<size_t>(i)].label == vigil::VpLabel::Other);
  }

  // A new picture empties the table.
  check.setPicture(bgr);
  EXPECT_EQ(check.vpTable()->rowCount(), 0);
}


// Live frames of a fixed camera whose mount shakes: a 1280×960 station render shifted by up
// to ±2 px once `shaking` (the enhancement registers to its first frame: that one steady),
// area-averaged down to 640×480, with sensor noise σ = 2.
struct ShakenCamera {
  cv::Mat scene;  // 1280×960 BGR
  bool shaking = true;
  std::mt19937 rng{7};
  ShakenCamera() {
    vigil::sim::SceneOptions o;
    o.kind = vigil::sim::SceneKind::Station;
    o.seed = 4;
    o.width = 1280;
    o.height = 960;
    scene = vigil::sim::renderSet(o).ambient;
  }
  QImage frame() {
    std::uniform_real_distribution<double> shift(-2.0, 2.0);
    const double dx = shaking ? shift(rng) : 0.0, dy = shaking ? shift(rng) : 0.0;
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::Mat shifted, small, noise(480, 640, CV_32FC3);
    cv::warpAffine(scene, shifted, m, scene.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
    cv::resize(shifted, small, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
    cv::randn(noise, 0.0, 2.0);
    small.convertTo(small, CV_32FC3);
    cv::Mat noisy;
    cv::Mat(small + noise).convertTo(noisy, CV_8UC3);
    return vigil::widgets::toQImage(noisy);
  }
};

TEST_F(VpCheckTest, EnhanceFromSixLiveFramesDetectsOnAPictureSharperThanBicubic) {
  ShakenCamera camera;
  camera.shaking = false;
  VpCheck check;
  check.resize(1200, 800);
  check.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&check));
  check.enhancer()->setTiming(60, 3000);
  QImage first;
  QTimer live;
  QObject::connect(&live, &QTimer::timeout, &check, [&] {
    camera.shaking = check.enhancer()->taken() >= 1;
    const QImage f = camera.frame();
    if (first.isNull()) first = f;
    check.showLiveFrame(f);
  });
  live.start(20);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !first.isNull(); }));
  QSignalSpy progressed(check.enhancer(), &vigil::gui::EnhanceCapture::progressed);
  QSignalSpy ready(&check, &VpCheck::detectionReady);
  QTest::mouseClick(check.enhanceButton(), Qt::LeftButton);
  EXPECT_TRUE(check.enhanceButton()->text().contains(QStringLiteral("Cancel")));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return ready.count() == 1; }, 90000)) << check.resultText().toStdString();
  live.stop();
  EXPECT_GE(progressed.count(), vigil::gui::EnhanceCapture::kFrames);
  ASSERT_EQ(check.picture().cols, 1280);
  ASSERT_EQ(check.picture().rows, 960);
  EXPECT_TRUE(check.resultText().contains(QStringLiteral("Enhanced picture"))) << check.resultText().toStdString();
  ASSERT_TRUE(check.detection().has_value());
  bool tracks = false;
  for (const auto& v : check.detection()->vps) tracks = tracks || v.label == vigil::VpLabel::Tracks;
  EXPECT_TRUE(tracks) << check.resultText().toStdString();
  // Closer to the scene than one steady live frame up-scaled (offered before the click).
  cv::Mat bicubic;
  cv::resize(vigil::gui::bgrCopy(first), bicubic, cv::Size(1280, 960), 0, 0, cv::INTER_CUBIC);
  const double gain = vigil::psnr(camera.scene, check.picture()) - vigil::psnr(camera.scene, bicubic);
  std::printf("enhanced picture against bicubic: %+.2f dB PSNR\n", gain);
  EXPECT_GT(gain, 0.5) << "dB over bicubic";
  EXPECT_FALSE(check.enhanceButton()->text().contains(QStringLiteral("Cancel")));
}

TEST_F(VpCheckTest, ACameraThatStopsOrACancelLeavesThePictureAsItWas) {
  ShakenCamera camera;
  VpCheck check;
  check.enhancer()->setTiming(200, 300);
  QSignalSpy failed(check.enhancer(), &vigil::gui::EnhanceCapture::failed);
  QSignalSpy cancelled(check.enhancer(), &vigil::gui::EnhanceCapture::cancelled);
  // No live frame at all: a reason, nothing started.
  QTest::mouseClick(check.enhanceButton(), Qt::LeftButton);
  EXPECT_FALSE(check.enhancer()->running());
  EXPECT_TRUE(check.resultText().contains(QStringLiteral("No live frame"))) << check.resultText().toStdString();

  // Two frames, then the camera stops.
  check.showLiveFrame(camera.frame());
  QTest::mouseClick(check.enhanceButton(), Qt::LeftButton);
  check.showLiveFrame(camera.frame());
  QTest::qWait(250);
  check.showLiveFrame(camera.frame());
  check.showLiveFrame(camera.frame());  // too soon after the last: not taken
  EXPECT_EQ(check.enhancer()->taken(), 2);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return failed.count() == 1; }, 5000));
  EXPECT_TRUE(check.resultText().contains(QStringLiteral("camera stopped"))) << check.resultText().toStdString();
  EXPECT_TRUE(check.resultText().contains(QStringLiteral("2 of 6"))) << check.resultText().toStdString();
  EXPECT_FALSE(check.hasPicture());
  EXPECT_FALSE(check.enhancer()->running());

  // Started again and cancelled during the capture.
  QTest::mouseClick(check.enhanceButton(), Qt::LeftButton);
  check.showLiveFrame(camera.frame());
  ASSERT_TRUE(check.enhancer()->running());
  QTest::mouseClick(check.enhanceButton(), Qt::LeftButton);
  EXPECT_EQ(cancelled.count(), 1);
  EXPECT_FALSE(check.enhancer()->running());
  EXPECT_TRUE(check.resultText().contains(QStringLiteral("cancelled"))) << check.resultText().toStdString();
  EXPECT_FALSE(check.hasPicture());
  QTest::qWait(700);  // no late failure from the stopped capture
  EXPECT_EQ(failed.count(), 1);

  // Cancelled once the six frames are being fused: the fusion's result is dropped.
  check.enhancer()->setTiming(0, 3000);
  QObject::connect(check.enhancer(), &vigil::gui::EnhanceCapture::progressed, &check, [&](double fraction) {
    if (fraction >= 0.5 && check.enhanceButton()->text().contains(QStringLiteral("Cancel")))
      QTest::mouseClick(check.enhanceButton(), Qt::LeftButton);
  });
  QTest::mouseClick(check.enhanceButton(), Qt::LeftButton);
  for (int k = 0; k < vigil::gui::EnhanceCapture::kFrames; ++k) check.showLiveFrame(camera.frame());
  ASSERT_TRUE(vigil::test::waitUntil([&] { return cancelled.count() == 2; }, 60000)) << check.resultText().toStdString();
  EXPECT_FALSE(check.enhancer()->running());
  EXPECT_FALSE(check.hasPicture());
  EXPECT_TRUE(check.resultText().contains(QStringLiteral("cancelled"))) << check.resultText().toStdString();
  EXPECT_EQ(failed.count(), 1);
}

}  // namespace
