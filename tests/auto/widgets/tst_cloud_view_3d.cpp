// The VTK 3D view under a real X server (Xvfb, Mesa's software OpenGL): a red floor and a
// green wall with an arrow and the camera's frustum come out in their colours from the
// camera's viewpoint, the top view draws a different picture, and a 307,200-point cloud is
// drawn in full at rest but with at most the reduced count while dragging.
#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QWindow>
#include <random>

#include "qt_test_application.h"
#include "vigil/widgets/depth/cloud_view_3d.h"

namespace {

using vigil::widgets::CloudScene;
using vigil::widgets::CloudView3D;
using vigil::widgets::CloudViewpoint;

CloudScene room(int points) {
  CloudScene s;
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < points; ++i) {
    const bool floor = i % 2 == 0;
    if (floor) {
      s.points.push_back({-1.5f + 3.0f * u(rng), -1.2f, -1.0f - 2.5f * u(rng)});
      s.colours.push_back({230, 25, 75});
    } else {
      s.points.push_back({-1.5f + 3.0f * u(rng), -1.2f + 2.4f * u(rng), -3.5f});
      s.colours.push_back({60, 180, 75});
    }
  }
  s.arrows.push_back({{0.0f, -1.2f, -2.0f}, {0.0f, 1.0f, 0.0f}, 0.5f, QColor(255, 255, 0)});
  s.outlines.push_back({{{-1.5f, -1.2f, -1.0f}, {1.5f, -1.2f, -1.0f}, {1.5f, -1.2f, -3.5f}, {-1.5f, -1.2f, -3.5f}},
                        true, QColor(255, 255, 255)});
  s.frustum = {{0, 0, 0}, {-0.3f, 0.2f, -0.5f}, {0.3f, 0.2f, -0.5f}, {0.3f, -0.2f, -0.5f}, {-0.3f, -0.2f, -0.5f}};
  return s;
}

// Pixels close to a colour.
int countNear(const QImage& image, QColor c) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor p = image.pixelColor(x, y);
      n += std::abs(p.red() - c.red()) < 40 && std::abs(p.green() - c.green()) < 40 && std::abs(p.blue() - c.blue()) < 40;
    }
  return n;
}

TEST(CloudView3D, DrawsThePlanesInTheirColoursFromEachViewpoint) {
  vigil::test::ensureApplication();
  CloudView3D view;
  view.resize(640, 480);
  view.setScene(room(20000));
  view.show();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return view.windowHandle() && view.windowHandle()->isExposed(); }));
  const QImage fromCamera = view.renderedImage();
  ASSERT_TRUE(view.renderingAvailable()) << "no OpenGL context under this display";
  EXPECT_GT(countNear(fromCamera, QColor(230, 25, 75)), 2000) << "the red floor";
  EXPECT_GT(countNear(fromCamera, QColor(60, 180, 75)), 2000) << "the green wall";
  EXPECT_EQ(view.drawnPoints(), 20000);
  view.setViewpoint(CloudViewpoint::Top);
  const QImage fromTop = view.renderedImage();
  EXPECT_NE(fromTop, fromCamera);
  EXPECT_GT(countNear(fromTop, QColor(230, 25, 75)), 2000) << "the floor seen from above";
  view.rotate(30, 10);
  EXPECT_NE(view.renderedImage(), fromTop);
}

TEST(CloudView3D, DraggingDrawsFewerPoints) {
  vigil::test::ensureApplication();
  CloudView3D view;
  view.resize(640, 480);
  view.setScene(room(307200));
  view.show();
  view.renderedImage();
  ASSERT_TRUE(view.renderingAvailable());
  EXPECT_EQ(view.drawnPoints(), 307200);
  view.setInteracting(true);
  const QImage dragging = view.renderedImage();
  EXPECT_LE(view.drawnPoints(), 60000);
  EXPECT_GT(view.drawnPoints(), 30000);
  EXPECT_GT(countNear(dragging, QColor(60, 180, 75)), 2000) << "still the whole scene, thinner";
  view.setInteracting(false);
  view.renderedImage();
  EXPECT_EQ(view.drawnPoints(), 307200);
}

}  // namespace
