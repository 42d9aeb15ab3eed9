// The technician's VP check on a rendered station: detection off the GUI thread, two lines
// dragged by hand (QTest) towards the true tracks VP meet within a fraction of a degree of
// the detected tracks VP, and the check is appended to a real log file as one JSON line;
// without two lines nothing is recorded. On a bench scene with a wall turned about the
// vertical (a secondary VP, not Manhattan) the table lists every detected VP best first, the
// secondary one marked and found where the wall's true VP is; selecting its row highlights
// its lines, and the log records each VP's support and whether it is secondary.
#include "vp_check.h"

#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/vp/manual_vp.h"
#include "vigil/vp/vp_bench_scenes.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/commissioning/line_tool.h"
#include "vigil/widgets/commissioning/vp_table.h"
#include "vigil/widgets/overlays/vp_overlay.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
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

}  // namespace
