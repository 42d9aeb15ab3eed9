// The two-light verdict on the analytic lab bench (hw/sim/lab_cases.h): lights from 20° to
// 60° off the view axis, where the prism's facets and the cylinders' flanks lie in one light's
// attached shadow. Those pixels are evidence (the solver completes them), not missing ones.

#include <gtest/gtest.h>

#include "vigil/classify/region_analysis.h"
#include "vigil/hw/sim/lab_cases.h"

namespace vigil {
namespace {

sim::LabCase labCase(sim::LabShape shape, double axisDeg, double lightDeg, double halfWidth = 24.0) {
  sim::LabCase c;
  c.shape = shape;
  c.axisDeg = axisDeg;
  c.lightLeftDeg = c.lightRightDeg = lightDeg;
  c.halfWidth = halfWidth;
  c.length = 2.0 * halfWidth * (shape == sim::LabShape::Knife ? 5.0 : 4.0);
  c.cuboidHeight = 0.5 * halfWidth;
  c.objectAlbedo = 0.6, c.backgroundAlbedo = 0.45;
  c.seed = 7;
  return c;
}

RegionAnalysis classify(const sim::LabCase& c, bool complete = true) {
  const sim::LabRender r = sim::renderLabCase(c);
  RegionAnalysisOptions o;
  o.photometric = PhotometricOptions::policy();
  o.photometric.completeShadows = complete;
  return analyseRegion({r.lit, r.ambient, r.lights}, r.roi, o);
}

std::string said(const RegionAnalysis& a) { return toString(a.verdict.label); }

TEST(ClassifyLab, ShapesUnderSteepLights) {
  for (double light : {25.0, 40.0, 50.0, 58.0})
    for (sim::LabShape shape : {sim::LabShape::HalfCylinder, sim::LabShape::Prism, sim::LabShape::Cuboid}) {
      const RegionAnalysis v = classify(labCase(shape, 12.0, light));
      EXPECT_STREQ(toString(v.fit.best), sim::toString(shape)) << "lights " << light << ": " << v.verdict.reason;
    }
}

TEST(ClassifyLab, PrismSeenOnlyThroughShadowsIsNotFlat) {
  // Lights 58° off axis: each 45° facet lies in the other light's attached shadow, so no
  // pixel of the prism is lit by both. Without completion nothing of it is measured.
  const sim::LabCase c = labCase(sim::LabShape::Prism, 0.0, 58.0);
  const RegionAnalysis bare = classify(c, false);
  EXPECT_LT(bare.fit.validFraction, 0.1);
  const RegionAnalysis v = classify(c);
  EXPECT_GT(v.fit.completedFraction, 0.8);
  EXPECT_EQ(v.fit.best, ShapeKind::Prism) << v.verdict.reason;
  EXPECT_NE(said(v), "knife");
}

TEST(ClassifyLab, UmbrellaAndKnifeUnderSteepLights) {
  for (double light : {30.0, 45.0, 55.0}) {
    const RegionAnalysis u = classify(labCase(sim::LabShape::Umbrella, -20.0, light, 18.0));
    EXPECT_EQ(said(u), "umbrella") << "lights " << light << ": " << u.verdict.reason;
    const RegionAnalysis k = classify(labCase(sim::LabShape::Knife, 25.0, light, 14.0));
    EXPECT_EQ(said(k), "knife") << "lights " << light << ": " << k.verdict.reason;
  }
}

TEST(ClassifyLab, AxisAlongTheBaselineStaysUncertain) {
  for (sim::LabShape shape : {sim::LabShape::Umbrella, sim::LabShape::Knife})
    for (double light : {30.0, 55.0}) {
      const RegionAnalysis v = classify(labCase(shape, 86.0, light, 16.0));
      EXPECT_EQ(said(v), "uncertain") << v.verdict.reason;
      EXPECT_EQ(v.verdict.reasonCode, VerdictReason::AlongBaseline) << v.verdict.reason;
      EXPECT_NE(v.verdict.reason.find("light baseline"), std::string::npos) << v.verdict.reason;
    }
}

TEST(ClassifyLab, HalvesAreDifferentCasesFromOneRecipe) {
  const auto tune = sim::makeLabCases(1, 4, sim::LabRecipe::Issue, sim::LabHalf::Tune);
  const auto held = sim::makeLabCases(1, 4, sim::LabRecipe::Issue, sim::LabHalf::Held);
  ASSERT_EQ(tune.size(), 20u);
  ASSERT_EQ(held.size(), 20u);
  for (size_t i = 0; i < tune.size(); ++i) {
    EXPECT_EQ(tune[i].shape, held[i].shape);
    EXPECT_NE(tune[i].seed, held[i].seed);
    for (const sim::LabCase* c : {&tune[i], &held[i]}) {
      EXPECT_GE(c->lightLeftDeg, 30.0);
      EXPECT_LE(c->lightRightDeg, 60.0);
    }
  }
  const sim::LabRender r = sim::renderLabCase(held[0]);
  EXPECT_EQ(r.lit.size(), 2u);
  EXPECT_EQ(r.ambient.size(), cv::Size(640, 480));
  EXPECT_TRUE((r.roi & r.box) == r.box);
}

}  // namespace
}  // namespace vigil
