// CameraView: the frame it is given appears aspect-fitted and centred, the letterbox is
// dark, "No signal" shows without a frame, and frames shown are counted and signalled.
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QPainter>
#include <QSignalSpy>

namespace {

using vigil::widgets::CameraView;

class CameraViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
};

// A 640×480 frame: left half red, right half blue, with a green 40×40 square at (300, 220).
QImage testFrame() {
  QImage image(640, 480, QImage::Format_RGB32);
  QPainter p(&image);
  p.fillRect(0, 0, 320, 480, QColor(255, 0, 0));
  p.fillRect(320, 0, 320, 480, QColor(0, 0, 255));
  p.fillRect(300, 220, 40, 40, QColor(0, 255, 0));
  return image;
}

bool near(QRgb a, QColor b, int tolerance = 8) {
  return std::abs(qRed(a) - b.red()) <= tolerance && std::abs(qGreen(a) - b.green()) <= tolerance &&
         std::abs(qBlue(a) - b.blue()) <= tolerance;
}

TEST_F(CameraViewTest, FitRectKeepsTheAspectRatioAndCentres) {
  EXPECT_EQ(CameraView::fitRect(QSize(640, 480), QRect(0, 0, 800, 400)), QRect(133, 0, 533, 400));
  EXPECT_EQ(CameraView::fitRect(QSize(640, 480), QRect(0, 0, 400, 600)), QRect(0, 150, 400, 300));
  EXPECT_EQ(CameraView::fitRect(QSize(640, 480), QRect(0, 0, 640, 480)), QRect(0, 0, 640, 480));
  EXPECT_TRUE(CameraView::fitRect(QSize(), QRect(0, 0, 10, 10)).isEmpty());
  EXPECT_TRUE(CameraView::fitRect(QSize(4, 3), QRect()).isEmpty());
}

TEST_F(CameraViewTest, ShowsTheFrameAspectFittedOnADarkBackground) {
  CameraView view;
  view.resize(800, 400);
  view.setImage(testFrame());
  EXPECT_TRUE(view.hasSignal());
  EXPECT_EQ(view.imageRect(), QRect(133, 0, 533, 400));

  const QImage shot = view.grab().toImage();
  ASSERT_EQ(shot.size(), QSize(800, 400));
  // Letterbox bars left and right: dark.
  for (const QPoint pt : {QPoint(10, 200), QPoint(120, 10), QPoint(790, 390), QPoint(680, 200)})
    EXPECT_LT(qGray(shot.pixel(pt)), 40) << pt.x() << "," << pt.y();
  // Frame x maps to 133 + x·533/640: red left half, blue right half.
  EXPECT_TRUE(near(shot.pixel(150, 200), QColor(255, 0, 0)));
  EXPECT_TRUE(near(shot.pixel(380, 50), QColor(255, 0, 0)));
  EXPECT_TRUE(near(shot.pixel(420, 50), QColor(0, 0, 255)));
  EXPECT_TRUE(near(shot.pixel(650, 380), QColor(0, 0, 255)));
  // The green square (frame 300..340 × 220..260) lands at 133 + 250..283, 183..217.
  EXPECT_TRUE(near(shot.pixel(400, 200), QColor(0, 255, 0)));
  EXPECT_FALSE(near(shot.pixel(400, 160), QColor(0, 255, 0)));
}

TEST_F(CameraViewTest, TallWidgetLetterboxesTopAndBottom) {
  CameraView view;
  view.resize(400, 600);
  view.setImage(testFrame());
  const QImage shot = view.grab().toImage();
  EXPECT_LT(qGray(shot.pixel(200, 100)), 40);  // above the picture (starts at y = 150)
  EXPECT_LT(qGray(shot.pixel(200, 500)), 40);  // below it (ends at y = 450)
  EXPECT_TRUE(near(shot.pixel(50, 300), QColor(255, 0, 0)));
  EXPECT_TRUE(near(shot.pixel(350, 300), QColor(0, 0, 255)));
}

TEST_F(CameraViewTest, NoSignalWithoutAFrame) {
  CameraView view;
  view.resize(400, 300);
  EXPECT_FALSE(view.hasSignal());
  EXPECT_TRUE(view.imageRect().isEmpty());
  const QImage shot = view.grab().toImage();
  // Dark everywhere except the "No signal" text in the middle.
  EXPECT_LT(qGray(shot.pixel(5, 5)), 40);
  EXPECT_LT(qGray(shot.pixel(395, 295)), 40);
  int bright = 0;
  for (int y = 120; y < 180; ++y)
    for (int x = 100; x < 300; ++x)
      if (qGray(shot.pixel(x, y)) > 100) ++bright;
  EXPECT_GT(bright, 50) << "no text drawn in the centre";
  // Nothing bright far from the centre.
  for (int y = 0; y < 300; y += 5)
    for (int x = 0; x < 60; x += 5) EXPECT_LT(qGray(shot.pixel(x, y)), 40);
  EXPECT_EQ(view.framesShown(), 0u);
}

TEST_F(CameraViewTest, ClearGoesBackToNoSignal) {
  CameraView view;
  view.resize(320, 240);
  view.setImage(testFrame());
  view.clear();
  EXPECT_FALSE(view.hasSignal());
  const QImage shot = view.grab().toImage();
  EXPECT_FALSE(near(shot.pixel(40, 120), QColor(255, 0, 0)));
  view.setImage(testFrame());
  view.setImage(QImage());  // a null frame means no signal too
  EXPECT_FALSE(view.hasSignal());
}

TEST_F(CameraViewTest, CountsAndSignalsTheFramesItPaints) {
  CameraView view;
  view.resize(320, 240);
  QSignalSpy first(&view, &CameraView::firstFrameShown);
  QSignalSpy shown(&view, &CameraView::frameShown);

  view.setImage(testFrame());
  view.grab();
  view.grab();  // the same frame painted again is not a new frame
  EXPECT_EQ(view.framesShown(), 1u);
  view.setImage(testFrame());
  view.setImage(testFrame());  // replaced before it was painted: only one counts
  view.grab();
  EXPECT_EQ(view.framesShown(), 2u);

  // The signals are queued (receivers never run inside a paint event).
  ASSERT_TRUE(vigil::test::waitUntil([&] { return shown.count() == 2; }));
  EXPECT_EQ(first.count(), 1);
  EXPECT_EQ(shown.at(0).at(0).toULongLong(), 1u);
  EXPECT_EQ(shown.at(1).at(0).toULongLong(), 2u);
}

}  // namespace
