// vigil-cli geometry-eval: the verdict on the simulated station's held items with the light
// geometry taken four ways, side by side (issues 14 and 16): truth, commissioned, floor and
// depth, as station_bench.h describes them.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "command.h"
#include "eval_rate.h"
#include "station_bench.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"

namespace vigil::cli {
namespace {

struct Column {
  std::map<std::string, Rate> correct;  // knife, umbrella, all (|angle| <= 45°)
  Rate wrong;                           // any angle
  Rate uncertain;
  std::vector<double> distanceErrors;   // m, |used - true|
  Rate depthUsed;                       // depth: the depth taken (not refused)
};

class GeometryEvalCommand : public Command {
 public:
  const char* name() const override { return "geometry-eval"; }
  const char* description() const override {
    return "The station's verdicts with the light geometry from the truth, the commissioning, the floor and depth";
  }
  void define(CLI::App& app) override {
    app.add_option("--count", count_, "Simulated station cameras (seeds), 1..500 (default 20)");
    app.add_option("--seed", seed_, "First seed (default 1)");
    app.add_option("--width", width_, "Render width (default 1280)");
    app.add_option("--height", height_, "Render height (default 960)");
    app.add_flag("--json", json_, "Print JSON");
  }

  int run() override {
    checkInput(count_ >= 1 && count_ <= 500, "--count must lie in 1..500");
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL, "seed must lie in 0..4294967295");
    checkInput(width_ >= 160 && width_ <= 4096 && height_ >= 120 && height_ <= 4096, "--width/--height out of range");
    std::map<std::string, Column> columns{{"truth", {}}, {"commissioned", {}}, {"floor", {}}, {"depth", {}}};
    int uncalibrated = 0, items = 0;
    for (int k = 0; k < count_; ++k) {
      const std::optional<StationBenchCase> c = stationBenchCase(static_cast<std::uint32_t>(seed_ + k), width_, height_);
      if (!c) continue;
      ++items;
      if (!c->camera.calibration) ++uncalibrated;
      for (auto& [name, column] : columns) {
        LightCapture capture;
        RegionAnalysisOptions options;
        if (!stationGeometry(*c, name, &capture, &options)) continue;
        const RegionAnalysis a = analyseRegion(capture, c->roi, options);
        const bool correct = toString(a.verdict.label) == c->label;
        if (c->observable) {
          column.correct[c->label].add(correct);
          column.correct["all"].add(correct);
        }
        column.wrong.add(a.verdict.label != VerdictLabel::Uncertain && !correct);
        column.uncertain.add(a.verdict.label == VerdictLabel::Uncertain);
        const double used = a.depth.used ? a.depth.distanceM : options.photometric.nearDistance;
        column.distanceErrors.push_back(std::abs(used - c->trueDistance));
        if (options.depth) column.depthUsed.add(a.depth.used);
      }
    }
    nlohmann::json out = {{"cameras", count_}, {"items", items}, {"uncalibrated", uncalibrated}};
    for (auto& [name, c] : columns) {
      std::sort(c.distanceErrors.begin(), c.distanceErrors.end());
      const double median = c.distanceErrors.empty() ? 0.0 : c.distanceErrors[c.distanceErrors.size() / 2];
      nlohmann::json correct = nlohmann::json::object();
      for (const auto& [label, rate] : c.correct) correct[label] = rate.json();
      out[name] = {{"correct_within_45deg", correct}, {"wrong", c.wrong.json()}, {"uncertain", c.uncertain.json()},
                   {"median_distance_error_m", median}};
      if (c.depthUsed.count > 0) out[name]["depth_used"] = c.depthUsed.json();
    }
    if (json_) {
      printJson(out);
    } else {
      for (const auto& [name, c] : columns) {
        auto shown = [&](const char* label) {
          const auto it = c.correct.find(label);
          return it == c.correct.end() ? std::string("-")
                                       : std::to_string(it->second.hits) + "/" + std::to_string(it->second.count);
        };
        std::cout << name << ": knife " << shown("knife") << ", umbrella " << shown("umbrella")
                  << " correct within 45 deg; wrong " << c.wrong.hits << "/" << c.wrong.count << "; uncertain "
                  << c.uncertain.hits << "/" << c.uncertain.count << "; median distance error "
                  << (c.distanceErrors.empty() ? 0.0 : c.distanceErrors[c.distanceErrors.size() / 2]) << " m";
        if (c.depthUsed.count > 0) std::cout << "; depth used " << c.depthUsed.hits << "/" << c.depthUsed.count;
        std::cout << "\n";
      }
      std::cout << std::flush;
    }
    return 0;
  }

 private:
  int count_ = 20, width_ = 1280, height_ = 960;
  long long seed_ = 1;
  bool json_ = false;
};

std::unique_ptr<Command> makeGeometryEvalCommand() { return std::make_unique<GeometryEvalCommand>(); }
const CommandRegistration kRegistered(makeGeometryEvalCommand);

}  // namespace
}  // namespace vigil::cli
