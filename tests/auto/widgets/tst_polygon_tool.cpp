// PolygonTool, tested like the ROI tool: the handlers with hand-built events, then QTest
// clicks and keys through a real CameraView at two zoom levels, asserting the vertices in
// image pixels.
#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/widgets/camera_view.h"
#include "vigil/widgets/polygon_tool.h"

#include <gtest/gtest.h>

#include <QKeyEvent>
#include <QSignalSpy>
#include <QTest>

namespace {

using vigil::widgets::CameraToolEvent;
using vigil::widgets::CameraView;
using vigil::widgets::PolygonTool;

CameraToolEvent at(double x, double y) {
  CameraToolEvent e;
  e.widgetPos = e.imagePos = QPointF(x, y);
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
