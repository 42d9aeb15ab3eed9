// vigil-cli geometry-eval: the verdict on the simulated station's held items with the light
// geometry taken three ways, side by side (issue 14):
//   truth         the simulator's camera (focal length, centre) and the item's true distance;
//   commissioned  the camera's commissioning only: the calibration from its detected and
//                 accepted VPs (focal length, principal point) and the lights' aim distance;
//   floor         the same calibration, the distance from the calibrated floor under the
//                 holder's feet (the true foot point stands in for the zone watch's).
// The lights' positions are the rig's as mounted, in all three. The truth is read here only to
// score and for the truth column.
#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <algorithm>
#include <map>

#include "command.h"
#include "eval_rate.h"
#include "vigil/calib/item_distance.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/hw/station/rig.h"
#include "vigil/hw/station/simulated_station.h"

namespace vigil::cli {
namespace {

struct Column {
  std::map<std::string, Rate> correct;  // knife, umbrella, all (|angle| <= 45°)
  Rate wrong;                           // any angle
  Rate uncertain;
  std::vector<double> distanceErrors;   // m, |used - true|
};

class GeometryEvalCommand : public Command {
 public:
  const char* name() const override { return "geometry-eval"; }
  const char* description() const override {
    return "The station's verdicts with the light geometry from the truth, the commissioning and the floor";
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
    std::map<std::string, Column> columns{{"truth", {}}, {"commissioned", {}}, {"floor", {}}};
    int uncalibrated = 0, items = 0;
    for (int k = 0; k < count_; ++k) {
      const auto seed = static_cast<std::uint32_t>(seed_ + k);
      sim::SceneOptions o;
      o.seed = seed;
      o.width = width_;
      o.height = height_;
      const sim::RenderedSet set = sim::renderSet(o);
      hw::CameraConfig camera;
      camera.name = "eval";
      camera.source.kind = hw::SourceKind::Sim;
      camera.source.sim.seed = seed;
      camera.source.sim.width = width_;
      camera.source.sim.height = height_;
      camera.lights.kind = hw::LightsKind::Sim;
      hw::commissionSimulatedCamera(camera);
      if (!camera.calibration) ++uncalibrated;
      const sim::ItemTruth& truth = set.sim.items.front();  // the held item
      const cv::Rect box = sim::visibleBox(set.buffers.objectId, truth.objectId);
      if (box.width < 4 || box.height < 8) continue;
      ++items;
      const cv::Rect roi = operatorRectangle(box, set.ambient.size());
      const double trueDistance = -truth.centre.z();
      const bool observable = std::abs(set.sim.options.angleDeg.value_or(truth.angleDeg)) <= 45.0;
      auto score = [&](const std::string& column, const LightCapture& capture, const RegionAnalysisOptions& options) {
        const RegionAnalysis a = analyseRegion(capture, roi, options);
        Column& c = columns[column];
        const bool correct = toString(a.verdict.label) == truth.label;
        if (observable) {
          c.correct[truth.label].add(correct);
          c.correct["all"].add(correct);
        }
        c.wrong.add(a.verdict.label != VerdictLabel::Uncertain && !correct);
        c.uncertain.add(a.verdict.label == VerdictLabel::Uncertain);
        c.distanceErrors.push_back(std::abs(options.photometric.nearDistance - trueDistance));
      };
      // The truth.
      RegionAnalysisOptions t;
      t.photometric = PhotometricOptions::policy();
      t.photometric.focalPx = set.sim.camera.intrinsics().fx;
      t.photometric.principalPoint = cv::Point2d(set.sim.camera.intrinsics().cx, set.sim.camera.intrinsics().cy);
      t.photometric.nearDistance = trueDistance;
      score("truth", {set.lit, set.ambient, set.sim.rig.lights}, t);
      // The commissioning.
      LightCapture commissioned{set.lit, set.ambient, hw::lightSourcesOf(camera)};
      RegionAnalysisOptions c;
      c.photometric = PhotometricOptions::policy();
      if (camera.calibration) {
        const hw::CameraCalibration cal = camera.calibration->scaledTo(width_, height_);
        c.photometric.focalPx = cal.focalPx;
        c.photometric.principalPoint = cv::Point2d(cal.cx, cal.cy);
        c.photometric.nearDistance = camera.aimDistanceM;
        c.geometry = GeometrySource::LightsAim;
        score("commissioned", commissioned, c);
        // The floor under the holder's feet.
        RegionAnalysisOptions f = c;
        f.geometry = GeometrySource::Floor;
        const auto foot = set.sim.camera.project(set.sim.people.front().foot);
        std::optional<double> depth;
        if (foot && cal.heightM)
          depth = floorDepth({cal.focalPx, cal.cx, cal.cy, cal.upCv(), *cal.heightM}, foot->x(), foot->y());
        if (depth) {
          f.photometric.nearDistance = *depth;
          score("floor", commissioned, f);
        }
      } else {
        // Uncalibrated: distant lights, as the workstation does.
        for (LightSource& l : commissioned.lights) l = LightSource::distant(l.direction, l.intensity);
        c.geometry = GeometrySource::Uncalibrated;
        score("commissioned", commissioned, c);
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
                  << c.uncertain.hits << "/" << c.uncertain.count << "\n";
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
