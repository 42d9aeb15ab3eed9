// vigil-cli classify-eval: shape recognition and the knife/umbrella verdict scored on
// randomised simulated renders (sim_cases.h): per-shape recognition rate on the board,
// knife/umbrella correct rate within 45° of the vertical, wrong-class rate at any angle, and
// the mean normal error on the valid pixels of the curved items (half-cylinder, canopy).
#include <algorithm>
#include <cmath>
#include <map>

#include "command.h"
#include "vigil/hw/station/rig.h"
#include "vigil/hw/station/simulated_station.h"
#include "eval_rate.h"
#include "lab_bench_eval.h"
#include "sim_cases.h"
#include "station_bench.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"

namespace vigil::cli {
namespace {

class ClassifyEvalCommand : public Command {
 public:
  const char* name() const override { return "classify-eval"; }
  const char* description() const override {
    return "Score shape recognition and the knife/umbrella verdict on randomised simulated renders";
  }

  void define(CLI::App& app) override {
    app.add_option("--count", count_, "Renders of each of board, knife, umbrella (default 20)");
    app.add_option("--seed", seed_, "Seed of the case list, 0..4294967295 (default 1)");
    app.add_option("--lights", lights_, "Lights of the rig, 2..8 (default 2)");
    widthOption_ = app.add_option("--width", width_, "Render width (default 640; station: 1280)");
    heightOption_ = app.add_option("--height", height_, "Render height (default 480; station: 960)");
    app.add_option("--ambient", ambient_, "Ambient level, fraction of full scale (default 0.2)");
    app.add_option("--noise", noise_, "Sensor noise sigma, grey levels (default 2)");
    app.add_option("--show-failures", showFailures_, "List at most this many failures (default 20)");
    app.add_flag("--json", json_, "Print the scores as JSON");
    app.add_option("--bench", bench_,
                   "sim (the close-up renders, default), station (the simulated station's held items, near lights) "
                   "or lab (analytic two-light bench)");
    app.add_option("--geometry", geometry_,
                   "sim, station: truth (the renderer's lights, default) or commissioned (the lights as a station file "
                   "records them after commissioning the simulated camera); station also floor (the distance from the "
                   "calibrated floor under the holder's feet) or depth (from a depth sensor's frame, the floor "
                   "when it is refused)");
    app.add_option("--recipe", lab_.recipe, "lab: issue (the held-out recipe, default) or varied");
    app.add_option("--half", lab_.half, "lab: tune or held (default held)");
    app.add_flag("!--no-completion", complete_,
                 "Do not complete attached-shadow pixels (the solve before it was the policy)");
  }

  int run() override {
    const long long start = nowNanoseconds();
    checkInput(count_ >= 1 && count_ <= 10000, "--count must lie in 1..10000, got " + std::to_string(count_));
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL,
               "--seed must lie in 0..4294967295, got " + std::to_string(seed_));
    checkInput(showFailures_ >= 0, "--show-failures must be >= 0");
    checkInput(bench_ == "sim" || bench_ == "station" || bench_ == "lab",
               "--bench must be sim, station or lab, got \"" + bench_ + "\"");
    checkInput(bench_ == "station" ? isStationGeometry(geometry_) : geometry_ == "truth" || geometry_ == "commissioned",
               bench_ == "station" ? "--geometry must be truth, commissioned, floor or depth, got \"" + geometry_ + "\""
                                   : "--geometry must be truth or commissioned (floor and depth: --bench station; the "
                                     "close-ups' lights are distant, so no distance changes them), got \"" +
                                         geometry_ + "\"");
    if (bench_ == "station") {
      if (widthOption_->count() == 0) width_ = 1280;
      if (heightOption_->count() == 0) height_ = 960;
      checkInput(width_ >= 160 && width_ <= 4096 && height_ >= 120 && height_ <= 4096,
                 "--width/--height out of range (160..4096 × 120..4096)");
      return runStation(start);
    }
    if (bench_ == "lab") {
      lab_.seed = static_cast<std::uint32_t>(seed_), lab_.count = count_;
      lab_.showFailures = showFailures_, lab_.json = json_, lab_.completeShadows = complete_;
      return runLabBench(lab_);
    }
    const std::vector<SimCase> cases = makeSimCases(static_cast<std::uint32_t>(seed_), count_);
    sceneOptions(cases[0], width_, height_, lights_, ambient_, noise_).check();

    std::map<std::string, Rate> shapes, nearVertical, heldAll;
    Rate wrong, uncertainAll;
    std::vector<double> curvedErrors;
    nlohmann::json failures = nlohmann::json::array();
    double classifyMs = 0.0;
    int classified = 0;
    auto fail = [&](const SimCase& c, const std::string& truth, const RegionAnalysis& a) {
      if (static_cast<int>(failures.size()) >= showFailures_) return;
      failures.push_back({{"case", c.index}, {"scene", sim::toString(c.kind)},
                          {"scene_seed", c.sceneSeed}, {"angle", c.angleDeg}, {"truth", truth},
                          {"shape", toString(a.fit.best)}, {"verdict", toString(a.verdict.label)},
                          {"axis_deg", a.item.axisAngleDeg}, {"reason", a.verdict.reason},
                          {"roi", {a.region.x, a.region.y, a.region.width, a.region.height}}});
    };
    for (const SimCase& c : cases) {
      const sim::RenderedSet set =
          sim::renderSet(sceneOptions(c, width_, height_, lights_, ambient_, noise_));
      LightCapture capture{set.lit, set.ambient, set.sim.rig.lights};
      if (geometry_ == "commissioned") {
        // The camera commissioned as a technician would (its rig's lights measured, its VPs
        // checked); the lab rigs' lights are distant, so only their directions count.
        hw::CameraConfig camera;
        camera.name = "eval";
        camera.source.kind = hw::SourceKind::Sim;
        camera.source.sim.scene = sim::toString(c.kind);
        camera.source.sim.seed = c.sceneSeed;
        camera.source.sim.width = width_;
        camera.source.sim.height = height_;
        camera.lights.kind = hw::LightsKind::Sim;
        camera.placements.resize(static_cast<std::size_t>(lights_));
        hw::commissionSimulatedCamera(camera, false);
        capture.lights = hw::lightSourcesOf(camera);
      }
      RegionAnalysisOptions analysis;
      analysis.photometric = PhotometricOptions::policy();
      analysis.photometric.completeShadows = complete_;
      std::mt19937 rng(c.rectSeed);
      for (const sim::ItemTruth& truth : set.sim.items) {
        const cv::Rect box = sim::visibleBox(set.buffers.objectId, truth.objectId);
        if (box.width < 8 || box.height < 8) continue;
        const cv::Rect roi = looseRectangle(box, rng, set.ambient.size());
        const long long t0 = nowNanoseconds();
        const RegionAnalysis a = analyseRegion(capture, roi, analysis);
        const VerdictLabel label = a.verdict.label;
        classifyMs += millisecondsSince(t0);
        ++classified;
        const bool curved = truth.label == "half-cylinder" || truth.label == "umbrella";
        if (curved) {
          const double e = meanNormalErrorDeg(a.normals, a.patch, set, truth.objectId);
          if (e >= 0.0) curvedErrors.push_back(e);
        }
        if (c.kind == sim::SceneKind::Board) {
          const bool ok = truth.label == toString(a.fit.best);
          shapes[truth.label].add(ok);
          if (!ok) fail(c, truth.label, a);
          continue;
        }
        const bool correct = toString(label) == truth.label;
        const bool isWrong = label != VerdictLabel::Uncertain && !correct;
        heldAll[truth.label].add(correct);
        wrong.add(isWrong);
        uncertainAll.add(label == VerdictLabel::Uncertain);
        if (std::abs(c.angleDeg) <= 45.0) {
          nearVertical[truth.label].add(correct);
          nearVertical["all"].add(correct);
          if (!correct) fail(c, truth.label, a);
        } else if (isWrong) {
          fail(c, truth.label, a);
        }
      }
    }
    double meanError = 0.0;
    for (double e : curvedErrors) meanError += e;
    meanError = curvedErrors.empty() ? -1.0 : meanError / curvedErrors.size();
    const double worstError =
        curvedErrors.empty() ? -1.0 : *std::max_element(curvedErrors.begin(), curvedErrors.end());

    nlohmann::json shapeJson = nlohmann::json::object(), nearJson = nlohmann::json::object(),
                   heldJson = nlohmann::json::object();
    double minShape = 1.0;
    for (const auto& [k, r] : shapes) shapeJson[k] = r.json(), minShape = std::min(minShape, r.rate());
    for (const auto& [k, r] : nearVertical) nearJson[k] = r.json();
    for (const auto& [k, r] : heldAll) heldJson[k] = r.json();
    const double nearRate = nearVertical["all"].rate();
    const nlohmann::json targets = {
        {"shapes_ge_0.95", minShape >= 0.95},
        {"near_vertical_ge_0.95", nearRate >= 0.95},
        {"wrong_class_le_0.02", wrong.rate() <= 0.02},
        {"normal_error_le_2deg", meanError >= 0.0 && meanError <= 2.0}};
    const nlohmann::json out = {
        {"seed", seed_}, {"count", count_}, {"lights", lights_}, {"geometry", geometry_},
        {"size", {width_, height_}}, {"ambient", ambient_}, {"noise", noise_},
        {"shapes", shapeJson},
        {"knife_umbrella_within_45deg", nearJson},
        {"knife_umbrella_all_angles", heldJson},
        {"wrong_class", wrong.json()}, {"uncertain", uncertainAll.json()},
        {"curved_normal_error_deg", {{"items", curvedErrors.size()}, {"mean", meanError},
                                     {"worst", worstError}}},
        {"classify_ms_mean", classified ? classifyMs / classified : 0.0},
        {"targets", targets}, {"failures", failures}, {"ms", millisecondsSince(start)}};
    if (json_) {
      printJson(out);
      return 0;
    }
    for (const auto& [k, r] : shapes)
      std::cout << k << ": " << r.hits << "/" << r.count << " recognised" << std::endl;
    for (const auto& [k, r] : nearVertical)
      std::cout << k << " within 45 deg of vertical: " << r.hits << "/" << r.count << " correct"
                << std::endl;
    std::cout << "wrong class at any angle: " << wrong.hits << "/" << wrong.count
              << "; uncertain: " << uncertainAll.hits << "/" << uncertainAll.count << std::endl;
    std::cout << "curved items, mean normal error: " << meanError << " deg (worst " << worstError
              << ", " << curvedErrors.size() << " items)" << std::endl;
    for (const auto& f : failures)
      std::cout << "  " << f["scene"].get<std::string>() << " seed " << f["scene_seed"] << " angle "
                << f["angle"] << " rectangle " << f["roi"].dump() << ": " << f["truth"].get<std::string>() << " -> "
                << f["verdict"].get<std::string>() << "/" << f["shape"].get<std::string>() << " ("
                << f["reason"].get<std::string>() << ")" << std::endl;
    return 0;
  }

 private:
  // --bench station: the held item of `count_` station cameras (seeds seed_ ...) under one
  // geometry (station_bench.h).
  int runStation(long long start) {
    checkInput(count_ <= 500, "--bench station: --count must lie in 1..500");
    std::map<std::string, Rate> nearVertical;
    Rate wrong, uncertain, depthUsed;
    std::vector<double> distanceErrors;
    int items = 0, skipped = 0;
    nlohmann::json failures = nlohmann::json::array();
    for (int k = 0; k < count_; ++k) {
      const auto seed = static_cast<std::uint32_t>(seed_ + k);
      const std::optional<StationBenchCase> c = stationBenchCase(seed, width_, height_);
      LightCapture capture;
      RegionAnalysisOptions options;
      if (!c || !stationGeometry(*c, geometry_, &capture, &options)) {
        ++skipped;
        continue;
      }
      ++items;
      options.photometric.completeShadows = complete_;
      const RegionAnalysis a = analyseRegion(capture, c->roi, options);
      const bool correct = toString(a.verdict.label) == c->label;
      const bool isWrong = a.verdict.label != VerdictLabel::Uncertain && !correct;
      if (c->observable) {
        nearVertical[c->label].add(correct);
        nearVertical["all"].add(correct);
      }
      wrong.add(isWrong);
      uncertain.add(a.verdict.label == VerdictLabel::Uncertain);
      if (options.depth) depthUsed.add(a.depth.used);
      const double used = a.depth.used ? a.depth.distanceM : options.photometric.nearDistance;
      distanceErrors.push_back(std::abs(used - c->trueDistance));
      if ((isWrong || (c->observable && !correct)) && static_cast<int>(failures.size()) < showFailures_)
        failures.push_back({{"seed", seed}, {"truth", c->label}, {"verdict", toString(a.verdict.label)},
                            {"reason", a.verdict.reason}, {"geometry", toString(a.geometry)},
                            {"distance_m", used}, {"true_distance_m", c->trueDistance}});
    }
    std::sort(distanceErrors.begin(), distanceErrors.end());
    const double medianError = distanceErrors.empty() ? 0.0 : distanceErrors[distanceErrors.size() / 2];
    nlohmann::json nearJson = nlohmann::json::object();
    for (const auto& [label, r] : nearVertical) nearJson[label] = r.json();
    nlohmann::json out = {{"bench", "station"}, {"seed", seed_}, {"count", count_}, {"geometry", geometry_},
                          {"size", {width_, height_}}, {"items", items}, {"skipped", skipped},
                          {"knife_umbrella_within_45deg", nearJson}, {"wrong_class", wrong.json()},
                          {"uncertain", uncertain.json()}, {"median_distance_error_m", medianError},
                          {"failures", failures}, {"ms", millisecondsSince(start)}};
    if (depthUsed.count > 0) out["depth_used"] = depthUsed.json();
    if (json_) {
      printJson(out);
      return 0;
    }
    for (const auto& [label, r] : nearVertical)
      std::cout << label << " within 45 deg of vertical: " << r.hits << "/" << r.count << " correct" << std::endl;
    std::cout << "wrong class at any angle: " << wrong.hits << "/" << wrong.count << "; uncertain: " << uncertain.hits
              << "/" << uncertain.count << "; median distance error " << medianError << " m";
    if (depthUsed.count > 0) std::cout << "; depth used " << depthUsed.hits << "/" << depthUsed.count;
    std::cout << " (" << items << " items, " << skipped << " cameras skipped)" << std::endl;
    return 0;
  }

  CLI::Option* widthOption_ = nullptr;
  CLI::Option* heightOption_ = nullptr;
  int count_ = 20, lights_ = 2, width_ = 640, height_ = 480, showFailures_ = 20;
  long long seed_ = 1;
  double ambient_ = 0.2, noise_ = 2.0;
  bool json_ = false;
  std::string bench_ = "sim";
  std::string geometry_ = "truth";
  bool complete_ = true;
  LabBenchArgs lab_;
};

std::unique_ptr<Command> makeClassifyEvalCommand() { return std::make_unique<ClassifyEvalCommand>(); }
const CommandRegistration kRegistered(makeClassifyEvalCommand);

}  // namespace
}  // namespace vigil::cli
