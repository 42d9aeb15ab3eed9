// Item search and template fitting on synthetic normal maps with exact shapes: a rotated
// half-cylinder, prism and flat bar on a flat textured background inside a loose rectangle.

#include <gtest/gtest.h>
#include <cmath>
#include <random>

#include "vigil/shape/shape_fit.h"

namespace vigil {
namespace {

// A bar of the given shape, half-width hw and half-length hl, rotated by angleDeg (CCW from
// vertical) at the centre of a w×h patch; background: flat, colour noise.
struct Synthetic {
  NormalMap normals;
  cv::Mat colour;
  cv::Rect roi;
};

Synthetic make(ShapeKind kind, double angleDeg, int w = 200, int h = 200, double hw = 14, double hl = 60) {
  Synthetic s;
  s.normals.nx = cv::Mat::zeros(h, w, CV_32F);
  s.normals.nz = cv::Mat::ones(h, w, CV_32F);
  s.normals.albedo = cv::Mat::ones(h, w, CV_32F);
  s.normals.mask = cv::Mat(h, w, CV_8U, cv::Scalar(255));
  s.colour = cv::Mat(h, w, CV_8UC3);
  cv::randu(s.colour, cv::Scalar(40, 90, 30), cv::Scalar(90, 160, 80));  // green clothing
  const double th = angleDeg * M_PI / 180.0;
  const cv::Point2d along(-std::sin(th), -std::cos(th)), across(std::cos(th), -std::sin(th));
  const cv::Point2d c((w - 1) / 2.0, (h - 1) / 2.0);
  cv::Rect box;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const cv::Point2d d(x - c.x, y - c.y);
      const double a = d.dot(along), t = d.dot(across) / hw;
      if (std::abs(a) > hl || std::abs(t) > 1.0) continue;
      const cv::Vec3d n = templateNormal(kind, t, angleDeg, false);
      s.normals.nx.at<float>(y, x) = static_cast<float>(n[0]);
      s.normals.nz.at<float>(y, x) = static_cast<float>(n[2]);
      s.colour.at<cv::Vec3b>(y, x) = cv::Vec3b(200, 200, 205);  // steel
      box |= cv::Rect(x, y, 1, 1);
    }
  const int mx = box.width / 5, my = box.height / 5;  // 20 % margin
  s.roi = cv::Rect(box.x - mx, box.y - my, box.width + 2 * mx, box.height + 2 * my) & cv::Rect(0, 0, w, h);
  return s;
}

TEST(Shape, FindsTheRotatedItemAndItsAxis) {
  for (double angle : {0.0, 25.0, -30.0}) {
    const Synthetic s = make(ShapeKind::HalfCylinder, angle);
    const ItemRegion item = findItem(s.colour, s.normals, s.roi);
    EXPECT_FALSE(item.fallback);
    EXPECT_NEAR(item.axisAngleDeg, angle, 2.0);
    EXPECT_NEAR(item.width, 28.0, 4.0);
    EXPECT_NEAR(item.length, 120.0, 10.0);
  }
}

TEST(Shape, EachTemplateIsItsOwnBestFit) {
  for (ShapeKind kind : {ShapeKind::HalfCylinder, ShapeKind::Prism, ShapeKind::Cuboid}) {
    for (double angle : {0.0, 20.0, -30.0}) {
      const Synthetic s = make(kind, angle);
      const ShapeFit fit = fitShapes(s.normals, findItem(s.colour, s.normals, s.roi));
      EXPECT_EQ(fit.best, kind) << toString(kind) << " at " << angle;
      // Not 0: the extent is measured between the 2nd and 98th percentiles, and the cylinder
      // is steep at its edges.
      EXPECT_LT(fit.distances.at(kind), 0.12) << toString(kind) << " at " << angle;
      EXPECT_GT(fit.margin, 0.3);
      if (kind == ShapeKind::HalfCylinder) {
        EXPECT_NEAR(fit.curvature, 1.0, 0.2);
      }
      if (kind == ShapeKind::Cuboid) {
        EXPECT_NEAR(fit.curvature, 0.0, 0.05);
      }
    }
  }
}

// The profile across the item: the measured medians follow the item's own template and not
// the others (prism: a step in N_x at the centre; cylinder: N_x rising through 0), and every
// template is given at the same samples.
TEST(Shape, ProfileAcrossTheItemFollowsItsTemplate) {
  for (ShapeKind kind : {ShapeKind::HalfCylinder, ShapeKind::Prism, ShapeKind::Cuboid}) {
    const Synthetic s = make(kind, 20.0);
    const ItemRegion item = findItem(s.colour, s.normals, s.roi);
    const CrossProfile p = fitShapes(s.normals, item).profile;
    ASSERT_GE(p.offset.size(), 12u) << toString(kind);
    ASSERT_EQ(p.measuredNx.size(), p.offset.size());
    ASSERT_EQ(p.measuredNz.size(), p.offset.size());
    ASSERT_EQ(p.templateNx.size(), 3u);
    double own = 0.0, other = 1e9;
    for (const auto& [k, nx] : p.templateNx) {
      ASSERT_EQ(nx.size(), p.offset.size());
      double d = 0.0;
      for (size_t i = 0; i < nx.size(); ++i)
        d += std::hypot(nx[i] - p.measuredNx[i], p.templateNz.at(k)[i] - p.measuredNz[i]);
      d /= nx.size();
      if (k == kind) own = d; else other = std::min(other, d);
    }
    EXPECT_LT(own, 0.15) << toString(kind);
    EXPECT_GT(other, 2.0 * own) << toString(kind);
    for (size_t i = 1; i < p.offset.size(); ++i) EXPECT_GT(p.offset[i], p.offset[i - 1]);
  }
}

}  // namespace
}  // namespace vigil
