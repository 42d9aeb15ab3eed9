#include "lab_bench_eval.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "command.h"
#include "eval_rate.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/lab_cases.h"

namespace vigil::cli {
namespace {

// Mean angle (degrees) between the estimated normals and the truth's x–z projection over the
// object's pixels inside the patch: measured ones only, or measured and completed (the
// completions are bounds, so their error is larger); -1 when none.
double meanErrorDeg(const RegionAnalysis& v, const sim::LabRender& r, bool withCompleted) {
  const NormalMap& m = v.normals;
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      const int gx = x + v.patch.x, gy = y + v.patch.y;
      if (!r.objectMask.at<std::uint8_t>(gy, gx)) continue;
      const bool covered = m.mask.at<std::uint8_t>(y, x) ||
                           (withCompleted && !m.completed.empty() && m.completed.at<std::uint8_t>(y, x));
      if (!covered) continue;
      const cv::Vec3f t = r.normals.at<cv::Vec3f>(gy, gx);
      const double len = std::hypot(t[0], t[2]);
      if (len < 1e-6) continue;
      const double c = (m.nx.at<float>(y, x) * t[0] + m.nz.at<float>(y, x) * t[2]) / len;
      sum += std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI, ++n;
    }
  return n ? sum / n : -1.0;
}

}  // namespace

int runLabBench(const LabBenchArgs& a) {
  const long long start = nowNanoseconds();
  checkInput(a.count >= 1 && a.count <= 2000, "--count must lie in 1..2000, got " + std::to_string(a.count));
  checkInput(a.showFailures >= 0, "--show-failures must be >= 0");
  const sim::LabRecipe recipe = sim::labRecipeFromString(a.recipe);
  const sim::LabHalf half = sim::labHalfFromString(a.half);
  const std::vector<sim::LabCase> cases = sim::makeLabCases(a.seed, a.count, recipe, half);

  std::map<std::string, Rate> shapes, nearVertical, heldAll, steep, gentle;
  Rate wrong, uncertain;
  std::vector<double> errors, coveredErrors;
  nlohmann::json failures = nlohmann::json::array();
  double classifyMs = 0.0;
  for (const sim::LabCase& c : cases) {
    const sim::LabRender r = sim::renderLabCase(c);
    RegionAnalysisOptions options;
    options.photometric = PhotometricOptions::policy();
    options.photometric.completeShadows = a.completeShadows;
    const long long t0 = nowNanoseconds();
    const RegionAnalysis v = analyseRegion({r.lit, r.ambient, r.lights}, r.roi, options);
    const std::string said = toString(v.verdict.label);
    classifyMs += millisecondsSince(t0);
    const std::string truth = c.label();
    if (truth == "half-cylinder" || truth == "umbrella") {
      const double e = meanErrorDeg(v, r, false), ec = meanErrorDeg(v, r, true);
      if (e >= 0.0) errors.push_back(e);
      if (ec >= 0.0) coveredErrors.push_back(ec);
    }
    const bool threat = c.shape == sim::LabShape::Knife || c.shape == sim::LabShape::Umbrella;
    const bool observable = std::abs(c.axisDeg) <= 45.0;
    bool ok = false, isWrong = false;
    if (threat) {
      ok = said == truth;
      isWrong = v.verdict.label != VerdictLabel::Uncertain && !ok;
      heldAll[truth].add(ok);
      wrong.add(isWrong);
      uncertain.add(v.verdict.label == VerdictLabel::Uncertain);
      if (observable) nearVertical[truth].add(ok), nearVertical["all"].add(ok);
    } else {
      ok = truth == toString(v.fit.best);
      shapes[truth].add(ok);
    }
    if (!threat || observable) (c.steeperLightDeg() >= 45.0 ? steep : gentle)[truth].add(ok);
    const bool report = threat ? (isWrong || (observable && !ok)) : !ok;
    if (report && static_cast<int>(failures.size()) < a.showFailures)
      failures.push_back({{"case", c.index}, {"truth", truth}, {"verdict", said},
                          {"shape", toString(v.fit.best)}, {"axis_deg", c.axisDeg},
                          {"found_axis_deg", v.item.axisAngleDeg},
                          {"half_width", c.halfWidth}, {"found_width", v.item.width},
                          {"lights_deg", {c.lightLeftDeg, c.lightRightDeg}},
                          {"torso", c.torso}, {"albedo", {c.objectAlbedo, c.backgroundAlbedo}},
                          {"valid", v.fit.validFraction}, {"completed", v.fit.completedFraction}, {"tilt_deg", v.fit.tiltDeg},
                          {"distances", {v.fit.distances.at(ShapeKind::HalfCylinder),
                                         v.fit.distances.at(ShapeKind::Prism),
                                         v.fit.distances.at(ShapeKind::Cuboid)}},
                          {"profile_t", v.fit.profile.offset}, {"profile_nx", v.fit.profile.measuredNx},
                          {"reason", v.verdict.reason}});
  }
  auto mean = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double e : v) m += e;
    return v.empty() ? -1.0 : m / v.size();
  };
  const double meanError = mean(errors), meanCoveredError = mean(coveredErrors);

  auto table = [](const std::map<std::string, Rate>& m) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [k, r] : m) j[k] = r.json();
    return j;
  };
  double minShape = 1.0, minThreat = 1.0;
  for (const auto& [k, r] : shapes) minShape = std::min(minShape, r.rate());
  for (const auto& [k, r] : nearVertical)
    if (k != "all") minThreat = std::min(minThreat, r.rate());
  const nlohmann::json out = {
      {"bench", "lab"}, {"recipe", a.recipe}, {"half", a.half}, {"shadow_completion", a.completeShadows}, {"seed", a.seed}, {"count", a.count},
      {"shapes", table(shapes)}, {"knife_umbrella_within_45deg", table(nearVertical)},
      {"knife_umbrella_all_angles", table(heldAll)}, {"wrong_class", wrong.json()},
      {"uncertain", uncertain.json()},
      {"lights_under_45deg", table(gentle)}, {"lights_45deg_or_more", table(steep)},
      {"curved_normal_error_deg", {{"items", errors.size()}, {"mean", meanError},
                                   {"mean_with_completed", meanCoveredError}}},
      {"classify_ms_mean", cases.empty() ? 0.0 : classifyMs / cases.size()},
      {"targets", {{"shapes_ge_0.95", minShape >= 0.95}, {"knife_umbrella_ge_0.95", minThreat >= 0.95},
                   {"wrong_class_le_0.02", wrong.rate() <= 0.02}}},
      {"failures", failures}, {"ms", millisecondsSince(start)}};
  if (a.json) {
    printJson(out);
    return 0;
  }
  std::cout << "lab bench, recipe " << a.recipe << ", " << a.half << " half, seed " << a.seed << std::endl;
  for (const auto& [k, r] : shapes) std::cout << k << ": " << r.hits << "/" << r.count << " recognised" << std::endl;
  for (const auto& [k, r] : nearVertical)
    std::cout << k << " within 45 deg of vertical: " << r.hits << "/" << r.count << " correct" << std::endl;
  std::cout << "wrong class at any angle: " << wrong.hits << "/" << wrong.count
            << "; uncertain: " << uncertain.hits << "/" << uncertain.count << std::endl;
  for (const auto& [name, m] : {std::pair{"lights under 45 deg", &gentle}, std::pair{"lights 45 deg or more", &steep}}) {
    std::cout << name << ":";
    for (const auto& [k, r] : *m) std::cout << " " << k << " " << r.hits << "/" << r.count;
    std::cout << std::endl;
  }
  std::cout << "curved items, mean normal error: " << meanError << " deg measured, " << meanCoveredError
            << " deg with the completed bounds (" << errors.size() << " items)" << std::endl;
  for (const auto& f : failures)
    std::cout << "  case " << f["case"] << " " << f["truth"].get<std::string>() << " axis "
              << f["axis_deg"] << " lights " << f["lights_deg"] << " hw " << f["half_width"]
              << " -> " << f["verdict"].get<std::string>() << "/" << f["shape"].get<std::string>()
              << " (found axis " << f["found_axis_deg"] << ", width " << f["found_width"] << "; "
              << f["reason"].get<std::string>() << ")" << std::endl;
  return 0;
}

}  // namespace vigil::cli
