// The commissioning ruler: two clicks pick a pair (clamped to the image) in the chosen mode,
// Esc abandons a first click, Backspace removes the last measurement, a new picture size
// clears what was measured on the old one; through a real CameraView it draws.
#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/commissioning/ruler_tool.h"

#include <gtest/gtest.h>

#include <QKeyEvent>
#include <QSignalSpy>
#include <QTest>

namespace {

using vigil::widgets::CameraToolEvent;
using vigil::widgets::RulerTool;

CameraToolEvent at(double x, double y) {
  CameraToolEvent e;
  e.imagePos = e.widgetPos = QPointF(x, y);
  e.button = Qt::LeftButton;
  e.buttons = Qt::LeftButton;
  return e;
}

bool key(RulerTool& tool, int k) {
  QKeyEvent e(QEvent::KeyPress, k, Qt::NoModifier);
  return tool.keyPress(&e);
}

TEST(RulerTool, TwoClicksPickAPairInTheMode) {
  vigil::test::ensureApplication();
  RulerTool tool;
  tool.setImageSize(QSize(200, 100));
  QSignalSpy picked(&tool, &RulerTool::pointsPicked);
  tool.setMode(RulerTool::Mode::Height);
  tool.mousePress(at(50, 90));
  EXPECT_TRUE(tool.hasFirstPoint());
  tool.mousePress(at(52, -20));  // above the picture: clamped
  ASSERT_EQ(picked.count(), 1);
  EXPECT_EQ(picked.at(0).at(0).value<RulerTool::Mode>(), RulerTool::Mode::Height);
  EXPECT_EQ(picked.at(0).at(1).toPointF(), QPointF(50, 90));
  EXPECT_EQ(picked.at(0).at(2).toPointF(), QPointF(52, 0));
  EXPECT_FALSE(tool.hasFirstPoint());
  // Esc abandons the first click; nothing is picked.
  tool.mousePress(at(10, 10));
  EXPECT_TRUE(key(tool, Qt::Key_Escape));
  EXPECT_FALSE(tool.hasFirstPoint());
  tool.mousePress(at(20, 20));
  EXPECT_EQ(picked.count(), 1);
  EXPECT_TRUE(tool.hasFirstPoint());
}

TEST(RulerTool, MeasurementsAreKeptUntilRemovedOrThePictureChanges) {
  vigil::test::ensureApplication();
  RulerTool tool;
  tool.setImageSize(QSize(200, 100));
  tool.addMeasurement({RulerTool::Mode::FloorDistance, {1, 1}, {5, 5}, QStringLiteral("1.00 m")});
  tool.addMeasurement({RulerTool::Mode::Height, {9, 9}, {9, 2}, QStringLiteral("1.80 m")});
  tool.setKnownLength(RulerTool::Measurement{RulerTool::Mode::KnownLength, {0, 0}, {3, 0}, QString()});
  EXPECT_TRUE(key(tool, Qt::Key_Backspace));
  ASSERT_EQ(tool.measurements().size(), 1);
  EXPECT_EQ(tool.measurements()[0].label, QStringLiteral("1.00 m"));
  EXPECT_FALSE(key(tool, Qt::Key_Escape));  // nothing to abandon: the view may use the key
  tool.setImageSize(QSize(400, 200));
  EXPECT_TRUE(tool.measurements().isEmpty());
  EXPECT_FALSE(tool.knownLength().has_value());
}

TEST(RulerTool, ClicksThroughAViewAreInImagePixels) {
  vigil::test::ensureApplication();
  vigil::widgets::CameraView view;
  view.resize(800, 400);
  RulerTool tool;
  view.setTool(&tool);
  QImage image(400, 200, QImage::Format_RGB32);
  image.fill(Qt::darkGray);
  view.setImage(image);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  tool.setHorizon(QLineF(0, 50, 400, 60));
  QSignalSpy picked(&tool, &RulerTool::pointsPicked);
  vigil::test::CameraToolDriver mouse(&view);
  mouse.click(QPointF(100, 150));
  mouse.click(QPointF(300, 150));
  ASSERT_EQ(picked.count(), 1);
  EXPECT_NEAR(picked.at(0).at(1).toPointF().x(), 100, 1.0);
  EXPECT_NEAR(picked.at(0).at(2).toPointF().x(), 300, 1.0);
  tool.addMeasurement({RulerTool::Mode::FloorDistance, picked.at(0).at(1).toPointF(), picked.at(0).at(2).toPointF(),
                       QStringLiteral("2.00 m")});
  // Drawn over the picture: the line's pixels are no longer the picture's grey.
  const QImage shown = view.grab().toImage();
  const QPoint mid = view.imageToWidget(QPointF(200, 150)).toPoint();
  EXPECT_NE(shown.pixelColor(mid.x(), mid.y()), QColor(Qt::darkGray));
}

}  // namespace
