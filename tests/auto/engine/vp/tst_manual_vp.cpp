// The VP of hand-drawn lines: lines drawn towards a known point (with a hand's jitter) meet
// within a pixel of it, parallel lines give a direction at infinity, the residual grows with
// disagreement, bad input is refused with a reason, and the check finds the right detection.
#include "vigil/vp/manual_vp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vigil/core/error.h"

namespace {

using vigil::VanishingPoint;
using vigil::vpFromSegments;

// A segment from (x, y) towards (vx, vy), `length` pixels long, its far end jittered.
cv::Vec4d towards(double x, double y, double vx, double vy, double length, double jitter, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, jitter);
  const double d = std::hypot(vx - x, vy - y);
  return {x + n(rng), y + n(rng), x + (vx - x) / d * length + n(rng), y + (vy - y) / d * length + n(rng)};
}

TEST(ManualVp, LinesTowardsAPointMeetThere) {
  std::mt19937 rng(3);
  const double vx = 700.5, vy = 210.25;
  std::vector<cv::Vec4d> s;
  for (double x : {50.0, 300.0, 900.0, 1200.0}) s.push_back(towards(x, 950.0, vx, vy, 400.0, 0.3, rng));
  const vigil::ManualVp m = vpFromSegments(s, 1280, 960);
  ASSERT_FALSE(m.vp.atInfinity());
  EXPECT_NEAR(m.vp.x, vx, 2.0);
  EXPECT_NEAR(m.vp.y, vy, 2.0);
  EXPECT_LT(m.residualPx, 1.0);
}

TEST(ManualVp, TwoExactLinesGiveTheirIntersection) {
  const vigil::ManualVp m = vpFromSegments({{0, 0, 10, 10}, {0, 20, 10, 10}}, 100, 100);
  EXPECT_NEAR(m.vp.x, 10.0, 1e-9);
  EXPECT_NEAR(m.vp.y, 10.0, 1e-9);
  EXPECT_NEAR(m.residualPx, 0.0, 1e-9);
}

TEST(ManualVp, ParallelLinesGiveADirectionAtInfinity) {
  const vigil::ManualVp m = vpFromSegments({{10, 10, 110, 60}, {10, 60, 110, 110}, {10, 200, 110, 250}}, 640, 480);
  ASSERT_TRUE(m.vp.atInfinity());
  EXPECT_NEAR(std::abs(m.vp.y / m.vp.x), 0.5, 1e-9);
}

TEST(ManualVp, DisagreeingLinesHaveALargeResidual) {
  const vigil::ManualVp good = vpFromSegments({{0, 0, 100, 100}, {0, 200, 100, 100}, {0, 100, 50, 100}}, 400, 400);
  const vigil::ManualVp bad = vpFromSegments({{0, 0, 100, 100}, {0, 200, 100, 100}, {0, 140, 50, 140}}, 400, 400);
  EXPECT_LT(good.residualPx, 1e-6);
  EXPECT_GT(bad.residualPx, 5.0);
}

TEST(ManualVp, BadInputIsRefusedWithAReason) {
  EXPECT_THROW(vpFromSegments({{0, 0, 10, 10}}, 100, 100), vigil::InputError);
  EXPECT_THROW(vpFromSegments({{0, 0, 10, 10}, {5, 5, 5.5, 5.5}}, 100, 100), vigil::InputError);
  EXPECT_THROW(vpFromSegments({{0, 0, NAN, 10}, {0, 20, 10, 10}}, 100, 100), vigil::InputError);
  EXPECT_THROW(vpFromSegments({{0, 0, 10, 10}, {20, 20, 30, 30}}, 100, 100), vigil::InputError);  // one line
  EXPECT_THROW(vpFromSegments({{0, 0, 10, 10}, {0, 20, 10, 10}}, 0, 100), vigil::InputError);
}

TEST(ManualVp, TheNearestDetectionByRayAngle) {
  VanishingPoint a, b, manual;
  a.x = 640, a.y = 300, a.w = 1;
  b.x = 1, b.y = 0, b.w = 0;  // horizontal, at infinity
  manual.x = 645, manual.y = 302, manual.w = 1;
  const auto [index, angle] = vigil::nearestVp(manual, {b, a}, 1000.0, 1280, 960);
  EXPECT_EQ(index, 1);
  EXPECT_NEAR(angle, std::atan(std::hypot(5.0, 2.0) / 1000.0) * 180 / M_PI, 0.05);
  EXPECT_EQ(vigil::nearestVp(manual, {}, 1000.0, 1280, 960).first, -1);
}

}  // namespace
