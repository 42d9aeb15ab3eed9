// The commissioning tools of the camera view (polygon tool for zones, line tool for VP
// checks), tested like the ROI tool: the handlers with hand-built events, then QTest clicks,
// drags and keys through a real CameraView, asserting the geometry in image pixels.
#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/commissioning/polygon_tool.h"

#include <gtest/gtest.h>

#include <QKeyEvent>
#include <QSignalSpy>
#include <QTest>

namespace {

using vigil::widgets::CameraToolEvent;
using vigil::widgets::CameraView;
using vigil::widgets::PolygonTool;

// A left-button event at image (x, y), widget position scaled by `widgetScale`.
CameraToolEvent at(double x, double y, double widgetScale = 1.0) {
  CameraToolEvent e;
  e.imagePos = QPointF(x, y);
  e.widgetPos = QPointF(x, y) * widgetScale;
  e.button = Qt::LeftButton;
  e.buttons = Qt::LeftButton;
  return e;
}

bool key(PolygonTool& tool, int k) {
  QKeyEvent e(QEvent::KeyPress, k, Qt::NoModifier);
  return tool.keyPress(&e);
}

TEST(PolygonTool, ClicksThenEnterGiveThePolygonClampedToTheImage) {
  vigil::test::ensureApplication();
  PolygonTool tool;
  tool.setImageSize(QSize(100, 80));
  QSignalSpy done(&tool, &PolygonTool::polygonFinished);
  tool.mousePress(at(10, 10));
  tool.mousePress(at(90, 12));
  tool.mousePress(at(130, 95));  // outside: clamped to the corner
  EXPECT_TRUE(tool.drawing());
  EXPECT_TRUE(key(tool, Qt::Key_Return));
  ASSERT_EQ(done.count(), 1);
  const QPolygonF p = done.at(0).at(0).value<QPolygonF>();
  ASSERT_EQ(p.size(), 3);
  EXPECT_EQ(p[0], QPointF(10, 10));
  EXPECT_EQ(p[2], QPointF(100, 80));
  EXPECT_FALSE(tool.drawing());
}

TEST(PolygonTool, FewerThanThreeCornersDoNotCloseBackspaceAndEscEdit) {
  vigil::test::ensureApplication();
  PolygonTool tool;
  tool.setImageSize(QSize(100, 80));
  QSignalSpy done(&tool, &PolygonTool::polygonFinished);
  EXPECT_FALSE(key(tool, Qt::Key_Escape));  // nothing drawn: the view may use the key
  tool.mousePress(at(10, 10));
  tool.mousePress(at(50, 10));
  tool.finish();
  EXPECT_EQ(done.count(), 0);
  EXPECT_EQ(tool.vertices().size(), 2);
  EXPECT_TRUE(key(tool, Qt::Key_Backspace));
  EXPECT_EQ(tool.vertices().size(), 1);
  EXPECT_TRUE(key(tool, Qt::Key_Escape));
  EXPECT_FALSE(tool.drawing());
  EXPECT_EQ(done.count(), 0);
}

TEST(PolygonTool, AClickOnTheFirstCornerOrADoubleClickCloses) {
  vigil::test::ensureApplication();
  PolygonTool tool;
  tool.setImageSize(QSize(100, 80));
  QSignalSpy done(&tool, &PolygonTool::polygonFinished);
  tool.mousePress(at(10, 10));
  tool.mousePress(at(60, 10));
  tool.mousePress(at(60, 60));
  tool.mousePress(at(12, 12));  // within kCloseDistance of the first corner
  ASSERT_EQ(done.count(), 1);
  EXPECT_EQ(done.at(0).at(0).value<QPolygonF>().size(), 3);
  tool.mousePress(at(10, 10));
  tool.mousePress(at(60, 10));
  tool.mousePress(at(30, 50));
  tool.mousePress(at(30, 50));  // the double click's second press
  ASSERT_EQ(done.count(), 2);
  EXPECT_EQ(done.at(1).at(0).value<QPolygonF>().size(), 3);
}

TEST(PolygonTool, ANewPictureSizeAbandonsThePolygon) {
  vigil::test::ensureApplication();
  PolygonTool tool;
  tool.setImageSize(QSize(100, 80));
  tool.mousePress(at(10, 10));
  tool.setImageSize(QSize(200, 160));
  EXPECT_FALSE(tool.drawing());
}

class PolygonToolInView : public ::testing::TestWithParam<double> {};

TEST_P(PolygonToolInView, QTestClicksLandOnTheImagePixels) {
  vigil::test::ensureApplication();
  CameraView view;
  view.resize(640, 480);
  QImage picture(320, 240, QImage::Format_RGB32);
  picture.fill(Qt::darkGray);
  view.setImage(picture);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setZoom(GetParam());
  PolygonTool tool;
  view.setTool(&tool);
  QSignalSpy done(&tool, &PolygonTool::polygonFinished);
  vigil::test::CameraToolDriver driver(&view);
  const QVector<QPointF> corners = {{120, 100}, {200, 110}, {150, 160}};
  for (const QPointF& c : corners) {
    driver.press(c);
    driver.release(c);
  }
  QTest::keyClick(&view, Qt::Key_Return);
  ASSERT_EQ(done.count(), 1);
  const QPolygonF p = done.at(0).at(0).value<QPolygonF>();
  ASSERT_EQ(p.size(), 3);
  // One widget pixel is 1 / (2 zoom) image pixels here.
  const double tolerance = 1.0 / GetParam();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(p[i].x(), corners[i].x(), tolerance) << i;
    EXPECT_NEAR(p[i].y(), corners[i].y(), tolerance) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Zoom, PolygonToolInView, ::testing::Values(1.0, 2.5));

}  // namespace

#include "vigil/widgets/commissioning/line_tool.h"

namespace {

using vigil::widgets::LineTool;


TEST(LineTool, DragsDrawLinesClicksDoNotBackspaceRemovesEscAbandons) {
  vigil::test::ensureApplication();
  LineTool tool;
  tool.setImageSize(QSize(200, 100));
  QSignalSpy changed(&tool, &LineTool::linesChanged);
  tool.mousePress(at(10, 90));
  tool.mouseMove(at(50, 60));
  tool.mouseRelease(at(300, 20));  // outside: clamped
  ASSERT_EQ(tool.lines().size(), 1);
  EXPECT_EQ(tool.lines()[0].p2(), QPointF(200, 20));
  tool.mousePress(at(40, 40));
  tool.mouseRelease(at(41, 41));  // a click
  EXPECT_EQ(tool.lines().size(), 1);
  tool.mousePress(at(40, 40));
  tool.mouseMove(at(80, 40));
  QKeyEvent esc(QEvent::KeyPress, Qt::Key_Escape, Qt::NoModifier);
  EXPECT_TRUE(tool.keyPress(&esc));
  EXPECT_FALSE(tool.dragging());
  tool.mouseRelease(at(80, 40));
  EXPECT_EQ(tool.lines().size(), 1);
  QKeyEvent back(QEvent::KeyPress, Qt::Key_Backspace, Qt::NoModifier);
  EXPECT_TRUE(tool.keyPress(&back));
  EXPECT_TRUE(tool.lines().isEmpty());
  EXPECT_FALSE(tool.keyPress(&back));
  EXPECT_EQ(changed.count(), 2);
}

TEST(LineTool, QTestDragsThroughTheViewLandOnImagePixels) {
  vigil::test::ensureApplication();
  CameraView view;
  view.resize(640, 480);
  QImage picture(320, 240, QImage::Format_RGB32);
  picture.fill(Qt::darkGray);
  view.setImage(picture);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  LineTool tool;
  view.setTool(&tool);
  vigil::test::CameraToolDriver driver(&view);
  driver.drag(QPointF(20, 200), QPointF(150, 100));
  ASSERT_EQ(tool.lines().size(), 1);
  EXPECT_NEAR(tool.lines()[0].x1(), 20, 0.5);
  EXPECT_NEAR(tool.lines()[0].y2(), 100, 0.5);
}

}  // namespace
