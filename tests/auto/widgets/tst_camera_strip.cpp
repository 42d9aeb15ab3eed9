// CameraStrip: one tile per camera with its name, health and picture; a click selects the
// tile and asks for its camera; a failing camera's health is shown as such.
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_strip.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <QToolButton>

namespace {

using vigil::widgets::CameraStrip;

TEST(CameraStripTest, TilesShowNameHealthAndPictureAndAskForTheirCamera) {
  vigil::test::ensureApplication();
  CameraStrip strip;
  EXPECT_EQ(strip.cameraCount(), 0);
  EXPECT_EQ(strip.current(), -1);
  EXPECT_EQ(strip.addCamera(QStringLiteral("platform 2")), 0);
  EXPECT_EQ(strip.current(), 0) << "the first camera is the one shown";
  EXPECT_EQ(strip.addCamera(QStringLiteral("concourse")), 1);
  EXPECT_EQ(strip.cameraCount(), 2);
  EXPECT_EQ(strip.tileText(0), QStringLiteral("platform 2"));

  strip.setHealth(0, QStringLiteral("OK · 15.0 fps"), true);
  EXPECT_EQ(strip.tileText(0), QStringLiteral("platform 2\nOK · 15.0 fps"));
  EXPECT_FALSE(strip.hasThumbnail(0));
  QImage picture(640, 480, QImage::Format_RGB32);
  picture.fill(Qt::darkGreen);
  strip.setThumbnail(0, picture);
  EXPECT_TRUE(strip.hasThumbnail(0));
  strip.setThumbnail(0, QImage());
  EXPECT_FALSE(strip.hasThumbnail(0));
  strip.setHealth(1, QStringLiteral("failed: stream lost"), false);
  auto* second = strip.findChild<QToolButton*>(QStringLiteral("cameraTile1"));
  ASSERT_NE(second, nullptr);
  EXPECT_TRUE(second->styleSheet().contains(QLatin1String("color")));

  QSignalSpy requested(&strip, &CameraStrip::cameraRequested);
  strip.show();
  QTest::mouseClick(second, Qt::LeftButton);
  ASSERT_EQ(requested.count(), 1);
  EXPECT_EQ(requested.at(0).at(0).toInt(), 1);
  EXPECT_EQ(strip.current(), 1);
  EXPECT_TRUE(second->isChecked());
  EXPECT_FALSE(strip.findChild<QToolButton*>(QStringLiteral("cameraTile0"))->isChecked());
  strip.setCameraName(1, QStringLiteral("hall"));
  EXPECT_TRUE(strip.tileText(1).startsWith(QLatin1String("hall\n")));
}

}  // namespace

namespace {

// Beside the picture the tiles are stacked, above or below it they sit side by side.
TEST(CameraStripTest, TilesAreStackedOrSideBySide) {
  vigil::test::ensureApplication();
  vigil::widgets::CameraStrip strip;
  strip.addCamera(QStringLiteral("one"));
  strip.addCamera(QStringLiteral("two"));
  strip.resize(600, 600);
  strip.show();
  auto tile = [&](int k) { return strip.findChild<QToolButton*>(QStringLiteral("cameraTile%1").arg(k)); };
  ASSERT_NE(tile(0), nullptr);
  ASSERT_NE(tile(1), nullptr);
  EXPECT_EQ(strip.orientation(), Qt::Horizontal);
  QCoreApplication::processEvents();
  EXPECT_GT(tile(1)->geometry().left(), tile(0)->geometry().right());
  strip.setOrientation(Qt::Vertical);
  EXPECT_EQ(strip.orientation(), Qt::Vertical);
  QCoreApplication::processEvents();
  EXPECT_GT(tile(1)->geometry().top(), tile(0)->geometry().bottom());
  EXPECT_EQ(tile(1)->geometry().left(), tile(0)->geometry().left());
}

}  // namespace
