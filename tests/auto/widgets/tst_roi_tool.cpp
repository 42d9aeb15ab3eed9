// RoiTool, tested like QGIS tests its map tools: the handlers called with hand-built events
// (no widget), then QTest mouse and key sequences through a real CameraView at several zoom
// levels, asserting the rectangle in image pixels.
#include "camera_tool_driver.h"
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/tools/roi_tool.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QKeyEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

QT_BEGIN_NAMESPACE
inline void PrintTo(const QRect& r, std::ostream* os) {
  *os << "QRect(" << r.x() << ", " << r.y() << ", " << r.width() << ", " << r.height() << ")";
}
QT_END_NAMESPACE

namespace {

using vigil::widgets::CameraToolEvent;
using vigil::widgets::CameraView;
using vigil::widgets::RoiTool;

class RoiToolTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vigil::test::ensureApplication();
    dir_ = new QTemporaryDir;
    // The remembered sizes go to this test's own settings, never the user's.
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_->path());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QCoreApplication::setOrganizationName(QStringLiteral("VigilTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_roi_tool"));
  }
  void SetUp() override { QSettings().clear(); }
  static QTemporaryDir* dir_;
};
QTemporaryDir* RoiToolTest::dir_ = nullptr;

// An event whose widget and image coordinates coincide (no view: zoom 1 at the origin).
CameraToolEvent at(double x, double y, Qt::MouseButton button = Qt::LeftButton,
                   Qt::MouseButtons held = Qt::LeftButton) {
  CameraToolEvent e;
  e.widgetPos = e.imagePos = QPointF(x, y);
  e.button = button;
  e.buttons = held;
  return e;
}

void drag(RoiTool& tool, QPointF a, QPointF b) {
  tool.mousePress(at(a.x(), a.y()));
  tool.mouseMove(at((a.x() + b.x()) / 2, (a.y() + b.y()) / 2, Qt::NoButton));
  tool.mouseMove(at(b.x(), b.y(), Qt::NoButton));
  tool.mouseRelease(at(b.x(), b.y(), Qt::LeftButton, Qt::NoButton));
}

void key(RoiTool& tool, int k, Qt::KeyboardModifiers mods = Qt::NoModifier) {
  QKeyEvent event(QEvent::KeyPress, k, mods);
  tool.keyPress(&event);
}

QImage frame(int w = 640, int h = 480) {
  QImage image(w, h, QImage::Format_RGB32);
  image.fill(QColor(90, 90, 90));
  return image;
}

TEST_F(RoiToolTest, ClampedKeepsTheRectangleInsideAndAtLeastEightPixels) {
  const QSize image(640, 480);
  EXPECT_EQ(RoiTool::clamped(QRect(10, 10, 100, 50), image), QRect(10, 10, 100, 50));
  EXPECT_EQ(RoiTool::clamped(QRect(600, 450, 100, 50), image), QRect(540, 430, 100, 50));
  EXPECT_EQ(RoiTool::clamped(QRect(-20, -5, 30, 30), image), QRect(0, 0, 30, 30));
  EXPECT_EQ(RoiTool::clamped(QRect(100, 100, 3, 2), image), QRect(100, 100, 8, 8));
  EXPECT_EQ(RoiTool::clamped(QRect(0, 0, 2000, 2000), image), QRect(0, 0, 640, 480));
  EXPECT_EQ(RoiTool::clamped(QRect(1, 1, 9, 9), QSize(5, 4)), QRect(0, 0, 5, 4));
  EXPECT_TRUE(RoiTool::clamped(QRect(), image).isNull());
}

TEST_F(RoiToolTest, DragDrawsAndRemembersTheSizeForTheCamera) {
  RoiTool tool;
  tool.setImageSize(QSize(640, 480));
  tool.setCameraId(QStringLiteral("cam-A"));
  QSignalSpy changed(&tool, &RoiTool::roiChanged);
  QSignalSpy messages(&tool, &RoiTool::messageEmitted);
  drag(tool, {300, 200}, {100, 120});  // any direction
  EXPECT_EQ(tool.roi(), QRect(100, 120, 200, 80));
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.at(0).at(0).toRect(), QRect(100, 120, 200, 80));
  EXPECT_GE(messages.count(), 1);
  EXPECT_EQ(tool.rememberedSize(), QSize(200, 80));
  EXPECT_EQ(RoiTool::settingsRoiSize.value(QStringLiteral("cam-A")), QSize(200, 80));
  // Another camera remembers nothing yet.
  EXPECT_FALSE(RoiTool::settingsRoiSize.exists(QStringLiteral("cam-B")));
}

TEST_F(RoiToolTest, ClickPlacesTheRememberedSizeCentredAndClamped) {
  RoiTool::settingsRoiSize.setValue(QSize(60, 40), QStringLiteral("cam-A"));
  RoiTool tool;
  tool.setImageSize(QSize(640, 480));
  tool.setCameraId(QStringLiteral("cam-A"));
  tool.mousePress(at(320, 240));
  tool.mouseRelease(at(321, 241, Qt::LeftButton, Qt::NoButton));  // a jitter is a click
  EXPECT_EQ(tool.roi(), QRect(291, 221, 60, 40));
  // Near the corner it stays inside the image.
  tool.mousePress(at(635, 5));
  tool.mouseRelease(at(635, 5, Qt::LeftButton, Qt::NoButton));
  EXPECT_EQ(tool.roi(), QRect(580, 0, 60, 40));
}

TEST_F(RoiToolTest, ClickWithoutARememberedSizeOnlyExplains) {
  RoiTool tool;
  tool.setImageSize(QSize(640, 480));
  QSignalSpy messages(&tool, &RoiTool::messageEmitted);
  tool.mousePress(at(100, 100));
  tool.mouseRelease(at(100, 100, Qt::LeftButton, Qt::NoButton));
  EXPECT_FALSE(tool.hasRoi());
  EXPECT_EQ(messages.count(), 1);
}

TEST_F(RoiToolTest, DragIsClampedToTheImageAndAtLeastEightPixels) {
  RoiTool tool;
  tool.setImageSize(QSize(640, 480));
  drag(tool, {600, 400}, {900, 700});
  EXPECT_EQ(tool.roi(), QRect(600, 400, 40, 80));
  drag(tool, {10, 10}, {13, 40});  // 3 px wide
  EXPECT_EQ(tool.roi(), QRect(10, 10, 8, 30));
}

TEST_F(RoiToolTest, EscapeCancelsTheDragInProgress) {
  RoiTool tool;
  tool.setImageSize(QSize(640, 480));
  drag(tool, {100, 100}, {200, 200});
  const QRect before = tool.roi();
  tool.mousePress(at(400, 300));
  tool.mouseMove(at(500, 400, Qt::NoButton));
  EXPECT_TRUE(tool.dragging());
  EXPECT_EQ(tool.shownRect(), QRect(400, 300, 100, 100));
  key(tool, Qt::Key_Escape);
  EXPECT_FALSE(tool.dragging());
  tool.mouseRelease(at(500, 400, Qt::LeftButton, Qt::NoButton));
  EXPECT_EQ(tool.roi(), before);
  EXPECT_EQ(tool.undoStack()->count(), 1);
}

TEST_F(RoiToolTest, HandlesResizeAndTheInsideMoves) {
  RoiTool tool;
  tool.setImageSize(QSize(640, 480));
  drag(tool, {100, 100}, {200, 180});
  drag(tool, {200, 180}, {260, 220});  // bottom-right corner handle
  EXPECT_EQ(tool.roi(), QRect(100, 100, 160, 120));
  drag(tool, {100, 160}, {130, 160});  // left side's middle handle
  EXPECT_EQ(tool.roi(), QRect(130, 100, 130, 120));
  drag(tool, {130, 160}, {400, 160});  // past the right side: stops 8 px before
  EXPECT_EQ(tool.roi(), QRect(252, 100, 8, 120));
  drag(tool, {256, 150}, {306, 170});  // inside: moves
  EXPECT_EQ(tool.roi(), QRect(302, 120, 8, 120));
}

TEST_F(RoiToolTest, ArrowsNudgeAndUndoRedoWalkTheChanges) {
  RoiTool tool;
  tool.setImageSize(QSize(640, 480));
  drag(tool, {100, 100}, {200, 150});
  key(tool, Qt::Key_Right);
  key(tool, Qt::Key_Right);
  key(tool, Qt::Key_Down, Qt::ShiftModifier);
  EXPECT_EQ(tool.roi(), QRect(102, 110, 100, 50));
  key(tool, Qt::Key_Left, Qt::ShiftModifier);
  EXPECT_EQ(tool.roi(), QRect(92, 110, 100, 50));
  key(tool, Qt::Key_Z, Qt::ControlModifier);  // the nudges are one step
  EXPECT_EQ(tool.roi(), QRect(100, 100, 100, 50));
  key(tool, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(tool.hasRoi());
  key(tool, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(tool.roi(), QRect(100, 100, 100, 50));
  key(tool, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(tool.roi(), QRect(92, 110, 100, 50));
  // Nudges stop at the border.
  for (int k = 0; k < 20; ++k) key(tool, Qt::Key_Up, Qt::ShiftModifier);
  EXPECT_EQ(tool.roi(), QRect(92, 0, 100, 50));
}

TEST_F(RoiToolTest, ASmallerFrameMovesTheRegionInside) {
  RoiTool tool;
  tool.setImageSize(QSize(640, 480));
  tool.setRoi(QRect(500, 400, 100, 60));
  QSignalSpy changed(&tool, &RoiTool::roiChanged);
  tool.setImageSize(QSize(320, 240));
  EXPECT_EQ(tool.roi(), QRect(220, 180, 100, 60));
  EXPECT_EQ(changed.count(), 1);
}

// Through the real widget: 640×480 view showing a 640×480 frame, zoomed.
class RoiToolWidgetTest : public RoiToolTest, public ::testing::WithParamInterface<double> {};

TEST_P(RoiToolWidgetTest, MouseAndKeysThroughTheViewGiveImagePixels) {
  CameraView view;
  view.resize(640, 480);
  view.setImage(frame());
  view.setZoom(GetParam());
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  RoiTool tool(&view);
  tool.setCameraId(QStringLiteral("cam-zoom"));
  EXPECT_EQ(tool.imageSize(), QSize(640, 480));
  EXPECT_EQ(view.tool(), &tool);

  vigil::test::CameraToolDriver driver(&view);
  driver.drag({200, 160}, {400, 320});
  EXPECT_EQ(tool.roi(), QRect(200, 160, 200, 160));
  EXPECT_EQ(tool.rememberedSize(), QSize(200, 160));

  driver.click({300, 220});
  EXPECT_EQ(tool.roi(), QRect(200, 140, 200, 160));

  view.setFocus();
  QTest::keyClick(&view, Qt::Key_Right, Qt::ShiftModifier);
  QTest::keyClick(&view, Qt::Key_Down);
  EXPECT_EQ(tool.roi(), QRect(210, 141, 200, 160));
  QTest::keySequence(&view, QKeySequence(QStringLiteral("Ctrl+Z")));
  EXPECT_EQ(tool.roi(), QRect(200, 140, 200, 160));
  QTest::keySequence(&view, QKeySequence(QStringLiteral("Ctrl+Z")));
  EXPECT_EQ(tool.roi(), QRect(200, 160, 200, 160));
  QTest::keySequence(&view, QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
  EXPECT_EQ(tool.roi(), QRect(200, 140, 200, 160));

  // Esc in the middle of a drag leaves the region as it was.
  driver.press({250, 180});
  driver.move({260, 200});
  driver.move({270, 210});
  EXPECT_TRUE(tool.dragging());
  QTest::keyClick(&view, Qt::Key_Escape);
  driver.release({270, 210});
  EXPECT_EQ(tool.roi(), QRect(200, 140, 200, 160));
}

INSTANTIATE_TEST_SUITE_P(Zoom, RoiToolWidgetTest, ::testing::Values(0.5, 1.0, 2.0));

TEST_F(RoiToolTest, ZoomAndPanMoveThePictureAndTheTransformFollows) {
  CameraView view;
  view.resize(640, 480);
  view.setImage(frame());
  EXPECT_EQ(view.widgetToImage(QPointF(100, 50)), QPointF(100, 50));
  view.setZoom(2.0);
  EXPECT_EQ(view.displayRect(), QRectF(-320, -240, 1280, 960));
  EXPECT_EQ(view.widgetToImage(QPointF(320, 240)), QPointF(320, 240));
  EXPECT_EQ(view.imageToWidget(QPointF(200, 160)), QPointF(80, 80));

  // The wheel zooms about the cursor: the image point under it stays put.
  view.resetView();
  const QPointF cursor(100, 100);
  const QPointF under = view.widgetToImage(cursor);
  QWheelEvent wheel(cursor, view.mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view, &wheel);
  EXPECT_DOUBLE_EQ(view.zoom(), 1.25);
  EXPECT_NEAR(view.widgetToImage(cursor).x(), under.x(), 1e-9);
  EXPECT_NEAR(view.widgetToImage(cursor).y(), under.y(), 1e-9);

  // + and - zoom, 0 resets.
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  QTest::keyClick(&view, Qt::Key_Plus);
  EXPECT_DOUBLE_EQ(view.zoom(), 1.25 * 1.25);
  QTest::keyClick(&view, Qt::Key_0);
  EXPECT_DOUBLE_EQ(view.zoom(), 1.0);

  // Middle drag pans, and a region drawn afterwards is still in image pixels.
  view.setZoom(2.0);
  QTest::mousePress(&view, Qt::MiddleButton, Qt::NoModifier, QPoint(300, 200));
  QTest::mouseMove(&view, QPoint(350, 230));
  QTest::mouseRelease(&view, Qt::MiddleButton, Qt::NoModifier, QPoint(350, 230));
  EXPECT_EQ(view.pan(), QPointF(50, 30));
  EXPECT_EQ(view.imageToWidget(QPointF(200, 160)), QPointF(130, 110));
  RoiTool tool(&view);
  vigil::test::CameraToolDriver driver(&view);
  driver.drag({200, 160}, {300, 220});
  EXPECT_EQ(tool.roi(), QRect(200, 160, 100, 60));
}

TEST_F(RoiToolTest, TheOverlayIsDrawnOverThePicture) {
  CameraView view;
  view.resize(640, 480);
  view.setImage(frame());
  RoiTool tool(&view);
  tool.setRoi(QRect(100, 100, 200, 100));
  const QImage shot = view.grab().toImage();
  // The yellow outline on the top edge; the picture's grey inside.
  const QRgb edge = shot.pixel(200, 100);
  EXPECT_GT(qRed(edge), 200);
  EXPECT_GT(qGreen(edge), 150);
  EXPECT_LT(qBlue(edge), 120);
  EXPECT_EQ(qGray(shot.pixel(200, 150)), 90);
}

}  // namespace
