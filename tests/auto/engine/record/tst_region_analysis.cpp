// The one region analysis and what it puts into the incident log: the normals shown are the
// ones the verdict used, one solve of the rectangle with context, the object class from the
// tree, cancellation between stages, and the engine's account of the verdict read back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/record/analysis_record.h"

namespace vigil {
namespace {

struct Knife {
  sim::RenderedSet set;
  LightCapture capture;
  cv::Rect region;
  Knife() {
    sim::SceneOptions o;
    o.kind = sim::SceneKind::Knife;
    o.seed = 4;
    o.width = 640;
    o.height = 480;
    set = sim::renderSet(o);
    capture = {set.lit, set.ambient, set.sim.rig.lights};
    const auto& r = set.truth["roi"];
    region = operatorRectangle(cv::Rect(r[0], r[1], r[2], r[3]), set.ambient.size());
  }
};

// A listener that cancels once the analysis reports the given stage.
class CancelAt : public Progress {
 public:
  explicit CancelAt(std::string step) : step_(std::move(step)) {}
  void report(double, const std::string& step) override { hit_ = hit_ || step == step_; }
  bool cancelled() const override { return hit_; }

 private:
  std::string step_;
  bool hit_ = false;
};

TEST(RegionAnalysis, TheNormalsShownAreTheOnesTheVerdictUsed) {
  const Knife k;
  const RegionAnalysis a = analyseRegion(k.capture, k.region);
  EXPECT_EQ(toString(a.verdict.label), std::string("knife")) << a.verdict.reason;
  EXPECT_TRUE((a.patch & a.region) == a.region);
  const NormalMap shown = a.regionNormals();
  ASSERT_EQ(shown.mask.size(), a.region.size());
  const cv::Rect inPatch = a.regionInPatch();
  EXPECT_EQ(cv::norm(shown.nx, a.normals.nx(inPatch), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(shown.nz, a.normals.nz(inPatch), cv::NORM_INF), 0.0);
  // The fit's valid share is measured on those normals, over the item inside the rectangle.
  EXPECT_EQ(a.item.mask.size(), a.normals.mask.size());
  EXPECT_GT(a.fit.validFraction, 0.5);
  // Without `decide`: the same normals, nothing else.
  RegionAnalysisOptions normalsOnly;
  normalsOnly.decide = false;
  const RegionAnalysis n = analyseRegion(k.capture, k.region, normalsOnly);
  EXPECT_EQ(cv::norm(n.regionNormals().nx, shown.nx, cv::NORM_INF), 0.0);
  EXPECT_TRUE(n.item.mask.empty());
}

TEST(RegionAnalysis, TheTreeGivesTheObjectClassAndItsFunctionality) {
  const Knife k;
  const ObjectClassifier tree = ObjectClassifier::load(VIGIL_OBJECT_TREE_FILE);
  RegionAnalysisOptions o;
  o.classifier = &tree;
  const RegionAnalysis a = analyseRegion(k.capture, k.region, o);
  ASSERT_TRUE(a.object.has_value());
  EXPECT_EQ(a.object->objectClass, ObjectClass::Knife);
  ASSERT_NE(a.object->functionality, nullptr);
  EXPECT_FALSE(a.object->functionality->abnormal.empty());
  EXPECT_FALSE(analyseRegion(k.capture, k.region).object.has_value());
  // Nothing measured (the lights changed nothing): no class, however confident a tree is.
  LightCapture dark = k.capture;
  dark.lit = {k.set.ambient, k.set.ambient};
  const RegionAnalysis d = analyseRegion(dark, k.region, o);
  EXPECT_EQ(d.verdict.reasonCode, VerdictReason::TooFewValid) << d.verdict.reason;
  EXPECT_FALSE(d.object.has_value());
}

TEST(RegionAnalysis, CancelledBetweenStagesAndBadInputsNamed) {
  const Knife k;
  for (const char* step : {"solving the normals", "finding the item", "comparing the shape templates"}) {
    CancelAt cancel(step);
    EXPECT_THROW(analyseRegion(k.capture, k.region, {}, cancel), Cancelled) << step;
  }
  LightCapture oneLight = k.capture;
  oneLight.lights.pop_back();
  EXPECT_THROW(analyseRegion(oneLight, k.region), InputError);
  LightCapture wrongSize = k.capture;
  wrongSize.ambient = cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(analyseRegion(wrongSize, k.region), InputError);
  EXPECT_THROW(analyseRegion(k.capture, cv::Rect(630, 470, 20, 20)), InputError);
  EXPECT_THROW(analyseRegion(k.capture, cv::Rect(10, 10, 7, 40)), InputError);
  RegionAnalysisOptions bad;
  bad.metresPerPixel = -1;
  EXPECT_THROW(analyseRegion(k.capture, k.region, bad), InputError);
}

TEST(RegionAnalysis, OperatorRectangleIsTheItemWithAFifthAsMargin) {
  EXPECT_EQ(operatorRectangle(cv::Rect(100, 100, 50, 100), cv::Size(640, 480)), cv::Rect(90, 80, 70, 140));
  EXPECT_EQ(operatorRectangle(cv::Rect(0, 0, 5, 5), cv::Size(640, 480)), cv::Rect(0, 0, 7, 7));
  EXPECT_EQ(operatorRectangle(cv::Rect(630, 470, 10, 10), cv::Size(640, 480)), cv::Rect(628, 468, 12, 12));
}

TEST(AnalysisRecord, TheIncidentCarriesTheEnglishReasonItsCodeAndTheObject) {
  const Knife k;
  const ObjectClassifier tree = ObjectClassifier::load(VIGIL_OBJECT_TREE_FILE);
  RegionAnalysisOptions o;
  o.classifier = &tree;
  const RegionAnalysis a = analyseRegion(k.capture, k.region, o);
  IncidentContext context;
  context.camera = "platform 1";
  context.scene = studyScene(k.set.ambient);
  EXPECT_TRUE(context.scene.problems.empty()) << context.scene.problems;
  const incidents::NewIncident n = incidentFromAnalysis(a, k.capture, context);
  EXPECT_EQ(n.camera, "platform 1");
  EXPECT_EQ(n.roi, k.region);
  EXPECT_EQ(n.verdict, "knife");
  EXPECT_EQ(n.shape, toString(a.fit.best));
  EXPECT_EQ(n.reason, a.verdict.reason);
  std::vector<std::string> names;
  for (const auto& im : n.images) names.push_back(im.name);
  EXPECT_EQ(names, (std::vector<std::string>{"ambient", "light1", "light2", "nx", "nz", "albedo", "mask"}));
  EXPECT_EQ(n.images[3].image.size(), k.region.size());  // the maps the operator saw
  EXPECT_EQ(nlohmann::json::parse(n.vpsJson).size(), nlohmann::json::parse(context.scene.vpsJson).size());
  EXPECT_EQ(nlohmann::json::parse(n.clustersJson).size(), 6u);
  const VerdictAccount v = parseAnalysisJson(n.analysisJson);
  EXPECT_EQ(v.label, VerdictLabel::Knife);
  EXPECT_EQ(v.reasonCode, a.verdict.reasonCode);
  EXPECT_EQ(v.reason, a.verdict.reason);
  EXPECT_EQ(v.shape, a.fit.best);
  EXPECT_DOUBLE_EQ(v.validFraction, a.fit.validFraction);
  EXPECT_DOUBLE_EQ(v.curvature, a.fit.curvature);
  ASSERT_TRUE(v.objectClass.has_value());
  EXPECT_EQ(*v.objectClass, a.object->objectClass);
  const nlohmann::json j = nlohmann::json::parse(n.analysisJson);
  EXPECT_EQ(j["object"]["function"], a.object->functionality->function);
}

TEST(AnalysisRecord, AnAnalysisThatIsNotOneIsRefusedByName) {
  for (const char* text : {"", "not json", "[]", "{}", R"({"label":"sword","confidence":1})",
                           R"({"label":"knife","confidence":"high","reason_code":"decided"})"}) {
    try {
      parseAnalysisJson(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("analysis"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vigil

namespace vigil {
namespace {

// Near lights (the station): the patch keeps the whole frame's pinhole, wherever the region
// lies, also right of and below the principal point (the patch's own coordinates of it are
// then negative), so its normals equal the whole frame's.
TEST(RegionAnalysis, AnOffCentrePatchKeepsTheWholeFramesNearLightGeometry) {
  sim::SceneOptions o;
  o.kind = sim::SceneKind::Station;
  o.width = 320;
  o.height = 240;
  const sim::RenderedSet set = sim::renderSet(o);
  ASSERT_TRUE(set.sim.rig.lights.front().position.has_value());
  RegionAnalysisOptions options;
  options.photometric.focalPx = set.sim.camera.intrinsics().fx;
  options.photometric.nearDistance = 6.0;
  options.decide = false;
  const NormalMap full = PhotometricStereo(set.sim.rig.lights, options.photometric).solveImages(set.lit, set.ambient);
  for (const cv::Rect& r : {cv::Rect(220, 150, 60, 50), cv::Rect(10, 12, 40, 30), cv::Rect(250, 20, 40, 40)}) {
    const NormalMap m = analyseRegion({set.lit, set.ambient, set.sim.rig.lights}, r, options).regionNormals();
    EXPECT_EQ(cv::norm(m.mask, full.mask(r), cv::NORM_INF), 0.0) << r;
    EXPECT_LT(cv::norm(m.nx, full.nx(r), cv::NORM_INF), 1e-4) << r;
    EXPECT_LT(cv::norm(m.nz, full.nz(r), cv::NORM_INF), 1e-4) << r;
  }
}

}  // namespace
}  // namespace vigil
