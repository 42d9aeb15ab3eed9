// The shape fit's two-light evidence beyond the measured normals: pixels completed in one
// light's attached shadow count as bounds (a template pays only where it would have the dark
// light reach the pixel), and an item tilted about its axis is compared with turned templates.

#include <gtest/gtest.h>
#include <cmath>

#include "vigil/shape/shape_fit.h"

namespace vigil {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A vertical bar (half-width 14 px, half-length 60 px) in a 120×160 map whose normal at cross
// position t is given (two lights: x–z), with the item mask set on the bar.
template <typename Normal>
std::pair<NormalMap, ItemRegion> bar(Normal normalAt, bool completedMap) {
  const int w = 120, h = 160;
  NormalMap m;
  m.nx = cv::Mat::zeros(h, w, CV_32F);
  m.nz = cv::Mat::ones(h, w, CV_32F);
  m.albedo = cv::Mat::ones(h, w, CV_32F);
  m.mask = cv::Mat(h, w, CV_8U, cv::Scalar(255));
  if (completedMap) m.completed = cv::Mat::zeros(h, w, CV_8U);
  ItemRegion item;
  item.mask = cv::Mat::zeros(h, w, CV_8U);
  item.centre = {(w - 1) / 2.0, (h - 1) / 2.0};
  item.axisAngleDeg = 0.0;
  item.width = 28.0;
  item.length = 120.0;
  for (int y = 20; y < 140; ++y)
    for (int x = 0; x < w; ++x) {
      const double t = (x - item.centre.x) / 14.0;
      if (std::abs(t) > 1.0) continue;
      item.mask.at<std::uint8_t>(y, x) = 255;
      bool bound = false;
      const double angle = normalAt(t, bound);
      m.nx.at<float>(y, x) = static_cast<float>(std::sin(angle * kDeg));
      m.nz.at<float>(y, x) = static_cast<float>(std::cos(angle * kDeg));
      if (bound) {
        m.mask.at<std::uint8_t>(y, x) = 0;
        m.completed.at<std::uint8_t>(y, x) = 255;
      }
    }
  return {m, item};
}

TEST(ShapeBounds, PrismSeenOnlyInAttachedShadowsIsAPrism) {
  // Lights 50° each side: each 45° facet is dark under the opposite light, so every pixel is
  // completed with the terminator (40°, on its own side).
  const auto [m, item] = bar([](double t, bool& bound) { bound = true; return t < 0 ? -40.0 : 40.0; }, true);
  const ShapeFit fit = fitShapes(m, item);
  EXPECT_NEAR(fit.validFraction, 0.0, 1e-9);
  EXPECT_GT(fit.completedFraction, 0.95);
  EXPECT_NEAR(fit.coveredFraction(), fit.completedFraction, 1e-12);
  EXPECT_EQ(fit.best, ShapeKind::Prism);
  EXPECT_LT(fit.distances.at(ShapeKind::Prism), 0.02);  // it predicts every one of those shadows
  EXPECT_GT(fit.distances.at(ShapeKind::Cuboid), 0.6);  // a flat top would be lit by both lights
}

TEST(ShapeBounds, CylinderWithShadowedFlanksStaysACylinder) {
  // Lights 55°: beyond 35° each flank lies in the opposite light's attached shadow.
  const auto [m, item] = bar([](double t, bool& bound) {
    const double a = std::asin(t) / kDeg;
    bound = std::abs(a) > 35.0;
    return bound ? std::copysign(35.0, a) : a;
  }, true);
  const ShapeFit fit = fitShapes(m, item);
  EXPECT_GT(fit.completedFraction, 0.3);
  EXPECT_EQ(fit.best, ShapeKind::HalfCylinder);
  EXPECT_LT(fit.distances.at(ShapeKind::HalfCylinder), 0.05);
  // Without the completions the measured middle alone spans only ±35°.
  NormalMap bare = m;
  bare.completed.release();
  EXPECT_LT(fitShapes(bare, item).validFraction, 0.7);
}

TEST(ShapeBounds, TiltAboutTheAxisTurnsTheTemplates) {
  const auto [m, item] = bar([](double, bool& bound) { bound = false; return 12.0; }, false);
  const ShapeFit fit = fitShapes(m, item);
  EXPECT_NEAR(fit.tiltDeg, 12.0, 0.5);
  EXPECT_EQ(fit.best, ShapeKind::Cuboid);
  EXPECT_LT(fit.distances.at(ShapeKind::Cuboid), 0.01);
  EXPECT_NEAR(fit.untiltedDistances.at(ShapeKind::Cuboid), 2.0 * std::sin(6.0 * kDeg), 0.01);
  // A tilted cylinder: the tilt is found and the cylinder fits.
  const auto [c, citem] = bar([](double t, bool& bound) { bound = false; return std::asin(0.8 * t) / kDeg + 8.0; }, false);
  const ShapeFit cf = fitShapes(c, citem);
  EXPECT_NEAR(cf.tiltDeg, 8.0, 1.0);
  EXPECT_EQ(cf.best, ShapeKind::HalfCylinder);
  // An untilted item has no tilt.
  const auto [u, uitem] = bar([](double t, bool& bound) { bound = false; return t < 0 ? -45.0 : 45.0; }, false);
  EXPECT_NEAR(fitShapes(u, uitem).tiltDeg, 0.0, 0.5);
}

}  // namespace
}  // namespace vigil
