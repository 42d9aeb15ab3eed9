// Shape recognition and the knife/umbrella verdict on varied simulated renders: loose
// rectangles (10–25 % margin), rotations, textured board/clothing/tiles, 20 % ambient,
// noise σ = 2. Accuracies are printed and checked against the targets.

#include <gtest/gtest.h>
#include <cmath>
#include <iostream>
#include <random>

#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"

namespace vigil {
namespace {

cv::Rect loose(const cv::Rect& box, double margin, const cv::Size& image) {
  const int mx = static_cast<int>(std::round(box.width * margin));
  const int my = static_cast<int>(std::round(box.height * margin));
  return cv::Rect(box.x - mx, box.y - my, box.width + 2 * mx, box.height + 2 * my) &
         cv::Rect(0, 0, image.width, image.height);
}

sim::RenderedSet render(sim::SceneKind kind, std::uint32_t seed, double angle) {
  sim::SceneOptions o;
  o.kind = kind;
  o.seed = seed;
  o.angleDeg = angle;
  o.width = 640;
  o.height = 480;
  return sim::renderSet(o);
}

RegionAnalysis classifySet(const sim::RenderedSet& set, const cv::Rect& roi) {
  return analyseRegion({set.lit, set.ambient, set.sim.rig.lights}, roi);
}

std::string label(const RegionAnalysis& a) { return toString(a.verdict.label); }

TEST(Classify, TemplatesAreTheThesisShapes) {
  // Vertical axis, two lights: half-cylinder N_x runs from -1 to 1 across, prism steps at 45°,
  // cuboid is flat.
  EXPECT_NEAR(templateNormal(ShapeKind::HalfCylinder, -1.0, 0.0, false)[0], -1.0, 1e-12);
  EXPECT_NEAR(templateNormal(ShapeKind::HalfCylinder, 0.5, 0.0, false)[0], 0.5, 1e-12);
  EXPECT_NEAR(templateNormal(ShapeKind::Prism, 0.2, 0.0, false)[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(templateNormal(ShapeKind::Prism, -0.2, 0.0, false)[0], -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(templateNormal(ShapeKind::Cuboid, 0.7, 0.0, false)[2], 1.0, 1e-12);
  // Axis along x: two lights see every template as flat.
  EXPECT_NEAR(templateNormal(ShapeKind::HalfCylinder, 0.9, 90.0, false)[2], 1.0, 1e-9);
  // With three lights the same cylinder tilts along y.
  EXPECT_NEAR(templateNormal(ShapeKind::HalfCylinder, 0.5, 90.0, true)[1], 0.5, 1e-9);
}

TEST(Classify, BoardShapesRecognised) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-30.0, 30.0), margin(0.10, 0.25);
  const char* names[] = {"", "", "half-cylinder", "prism", "cuboid"};
  int correct[5] = {0}, total[5] = {0};
  for (int i = 0; i < 6; ++i) {
    const sim::RenderedSet set = render(sim::SceneKind::Board, 100 + i, angle(rng));
    for (int id : {2, 3, 4}) {
      const cv::Rect box = sim::visibleBox(set.buffers.objectId, id);
      const RegionAnalysis v = classifySet(set, loose(box, margin(rng), set.ambient.size()));
      ++total[id];
      correct[id] += std::string(toString(v.fit.best)) == names[id];
      if (std::string(toString(v.fit.best)) != names[id])
        std::cout << "board seed " << 100 + i << " " << names[id] << " -> " << toString(v.fit.best)
                  << " (" << v.verdict.reason << ")" << std::endl;
    }
  }
  for (int id : {2, 3, 4}) {
    std::cout << names[id] << ": " << correct[id] << "/" << total[id] << std::endl;
    EXPECT_GE(correct[id], total[id] - 0) << names[id];
  }
}

TEST(Classify, KnifeAndUmbrellaNeverTheWrongClass) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> margin(0.10, 0.25);
  int nearVertical = 0, nearVerticalCorrect = 0, all = 0, wrong = 0;
  const double angles[] = {0.0, 15.0, -30.0, 40.0, -45.0, 60.0, -75.0, 90.0};
  for (bool knife : {true, false}) {
    for (int i = 0; i < 8; ++i) {
      const double a = angles[i];
      const sim::RenderedSet set = render(knife ? sim::SceneKind::Knife : sim::SceneKind::Umbrella, 200 + i, a);
      const auto& r = set.truth["roi"];
      const cv::Rect box(r[0], r[1], r[2], r[3]);
      const RegionAnalysis v = classifySet(set, loose(box, margin(rng), set.ambient.size()));
      const std::string truth = knife ? "knife" : "umbrella";
      ++all;
      const bool isWrong = label(v) != "uncertain" && label(v) != truth;
      wrong += isWrong;
      if (std::abs(a) <= 45.0) {
        ++nearVertical;
        nearVerticalCorrect += label(v) == truth;
      }
      std::cout << truth << " at " << a << " deg -> " << label(v) << " (" << v.verdict.confidence << "; axis "
                << v.item.axisAngleDeg << "; " << v.verdict.reason << ")" << std::endl;
      EXPECT_GE(v.verdict.confidence, 0.0);
      EXPECT_LE(v.verdict.confidence, 1.0);
      EXPECT_EQ(v.fit.distances.size(), 3u);
      // A class is given exactly when the reason code says it was decided.
      EXPECT_EQ(label(v) != "uncertain", v.verdict.reasonCode == VerdictReason::Decided) << v.verdict.reason;
    }
  }
  std::cout << "within 45 deg of vertical: " << nearVerticalCorrect << "/" << nearVertical
            << " correct; wrong class " << wrong << "/" << all << std::endl;
  // Never the wrong class (issue: <= 2 %).
  EXPECT_EQ(wrong, 0);
  // Issue target: >= 95 % within 45° of vertical (10 of 10 here with the bar search; the
  // randomised figure over many more cases is `vigil-cli classify-eval`).
  EXPECT_GE(nearVerticalCorrect, 10);
}

TEST(Classify, AxisAlongTheBaselineIsUncertain) {
  const sim::RenderedSet set = render(sim::SceneKind::Umbrella, 3, 88.0);
  const auto& r = set.truth["roi"];
  const RegionAnalysis v = classifySet(set, loose(cv::Rect(r[0], r[1], r[2], r[3]), 0.15, set.ambient.size()));
  EXPECT_EQ(label(v), "uncertain");
  EXPECT_NE(v.verdict.reason.find("light baseline"), std::string::npos) << v.verdict.reason;
  EXPECT_EQ(v.verdict.reasonCode, VerdictReason::AlongBaseline);
}

// Three lights (the third above the baseline, sim rig) give full 3D normals, so the curvature
// across an item lying along the two-light baseline is observable: the knife and the umbrella
// at 85-90° from vertical, "uncertain" with two lights, get their class with three.
TEST(Classify, ThreeLightsResolveAnItemAlongTheBaseline) {
  for (bool knife : {true, false}) {
    for (double angle : {88.0, -85.0, 90.0}) {
      const std::string truth = knife ? "knife" : "umbrella";
      const sim::SceneKind kind = knife ? sim::SceneKind::Knife : sim::SceneKind::Umbrella;
      sim::SceneOptions o;
      o.kind = kind;
      o.seed = 3;
      o.angleDeg = angle;
      o.width = 640;
      o.height = 480;
      const sim::RenderedSet two = sim::renderSet(o);
      o.lightCount = 3;
      const sim::RenderedSet three = sim::renderSet(o);
      const auto& r = three.truth["roi"];
      const cv::Rect roi = loose(cv::Rect(r[0], r[1], r[2], r[3]), 0.15, three.ambient.size());
      const RegionAnalysis v2 = classifySet(two, roi), v3 = classifySet(three, roi);
      std::cout << truth << " at " << angle << " deg: 2 lights -> " << label(v2) << ", 3 lights -> "
                << label(v3) << " (" << v3.verdict.confidence << "; " << v3.verdict.reason << ")" << std::endl;
      ASSERT_TRUE(v3.normals.full3d());
      EXPECT_FALSE(v2.normals.full3d());
      EXPECT_EQ(label(v2), "uncertain") << truth << " " << angle;
      EXPECT_EQ(label(v3), truth) << angle << ": " << v3.verdict.reason;
      EXPECT_DOUBLE_EQ(v3.fit.observability, 1.0);
      // Full 3D normals: the curvature across a horizontal axis shows in N_y, not N_x.
      double ny = 0.0;
      int n = 0;
      for (int y = 0; y < v3.item.mask.rows; ++y)
        for (int x = 0; x < v3.item.mask.cols; ++x)
          if (v3.item.mask.at<std::uint8_t>(y, x) && v3.normals.mask.at<std::uint8_t>(y, x))
            ny += std::abs(v3.normals.ny.at<float>(y, x)), ++n;
      ASSERT_GT(n, 0);
      if (knife) EXPECT_LT(ny / n, 0.15) << angle;
      else EXPECT_GT(ny / n, 0.3) << angle;
    }
  }
}

TEST(Classify, BadRectangles) {
  const sim::RenderedSet set = render(sim::SceneKind::Knife, 1, 0.0);
  const LightCapture capture{set.lit, set.ambient, set.sim.rig.lights};
  EXPECT_THROW(analyseRegion(capture, cv::Rect(600, 400, 100, 100)), InputError);
  EXPECT_THROW(analyseRegion(capture, cv::Rect(10, 10, 7, 40)), InputError);
  EXPECT_THROW(analyseRegion(capture, cv::Rect(-1, 10, 40, 40)), InputError);
}

}  // namespace
}  // namespace vigil
