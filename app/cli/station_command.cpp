// vigil-cli station: the station configuration file (issue 14).
//   station init --sim [--scene S] [--seed N] [--cameras K] [--uncalibrated] --out FILE
//       writes the built-in simulated station, commissioned from its own pictures;
//   station check FILE [--json]: loads and validates a file, lists what makes cameras unusable
//       and every zones file a camera names that is missing or not a valid zones file;
//   station calibration-eval [--count N] [--seed S] [--json]: how close the calibration from
//       the detected and accepted VPs comes to the simulator's truth (focal length, a 1 m
//       floor distance).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "command.h"
#include "vigil/calib/vp_calibration.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/hw/station/station_config.h"
#include "vigil/hw/station/station_zones.h"

namespace vigil::cli {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Where the floor point seen at pixel (x, y) lies, in the calibrated station frame (m).
std::optional<Eigen::Vector3d> floorPoint(const hw::CameraCalibration& c, double x, double y) {
  const Eigen::Vector3d ray((x - c.cx) / c.focalPx, (y - c.cy) / c.focalPx, 1.0);
  const double along = ray.dot(c.upCv());
  if (along > -1e-9 || !c.heightM) return std::nullopt;
  return c.rotation.transpose() * (ray * (*c.heightM / -along));
}

class StationCommand : public Command {
 public:
  const char* name() const override { return "station"; }
  const char* description() const override { return "The station configuration: write, check, evaluate the calibration"; }
  void define(CLI::App& app) override {
    app.require_subcommand(1);
    init_ = app.add_subcommand("init", "Write the built-in simulated station, commissioned from its own pictures");
    init_->add_flag("--sim", sim_, "The simulated station (the only kind init writes; real stations are commissioned in vigil)")
        ->required();
    init_->add_option("--scene", scene_, "Simulated scene (default station)");
    init_->add_option("--seed", seed_, "Seed of the first camera; camera k has seed + k - 1 (default 1)");
    init_->add_option("--cameras", cameras_, "Number of cameras, 1..16 (default 3)");
    init_->add_flag("--uncalibrated", uncalibrated_, "Leave the cameras uncalibrated (no VP check done)");
    init_->add_option("--out", out_, "The station file to write (refused if it exists)")->required();
    init_->add_flag("--json", json_, "Print JSON");
    check_ = app.add_subcommand(
        "check", "Load and validate a station file; list what makes cameras unusable and zones files that cannot be used");
    check_->add_option("FILE", file_, "The station file")->required();
    check_->add_flag("--json", json_, "Print JSON");
    eval_ = app.add_subcommand("calibration-eval",
                               "Calibration from the detected, accepted VPs against the simulator's truth");
    eval_->add_option("--count", count_, "Simulated station cameras (seeds), 1..500 (default 20)");
    eval_->add_option("--seed", seed_, "First seed (default 1)");
    eval_->add_flag("--json", json_, "Print JSON");
  }

  int run() override {
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL, "seed must lie in 0..4294967295");
    if (*init_) return runInit();
    if (*check_) return runCheck();
    return runEval();
  }

 private:
  int runInit() {
    checkInput(!std::filesystem::exists(out_), "\"" + out_ + "\" exists: choose another file (nothing was written)");
    hw::SimulatedStationRequest r;
    r.scene = scene_;
    r.seed = static_cast<std::uint32_t>(seed_);
    r.cameras = cameras_;
    r.calibrate = !uncalibrated_;
    const hw::StationConfig config = hw::simulatedStation(r);
    hw::saveStationConfig(config, out_);
    nlohmann::json cams = nlohmann::json::array();
    for (const auto& c : config.cameras) cams.push_back({{"name", c.name}, {"calibrated", c.calibration.has_value()}});
    if (json_) printJson({{"file", out_}, {"cameras", cams}});
    else std::cout << "wrote " << out_ << " (" << config.cameras.size() << " cameras)" << std::endl;
    return 0;
  }

  int runCheck() {
    const hw::StationConfig config = hw::loadStationConfig(file_);
    std::vector<std::string> problems;
    nlohmann::json cams = nlohmann::json::array();
    for (std::size_t k = 0; k < config.cameras.size(); ++k) {
      const auto& c = config.cameras[k];
      std::vector<std::string> own = config.cameraProblems(k);
      // A zones file that cannot be used leaves the camera running without zones: a problem all the same.
      const std::string zones = hw::zonesFileProblem(config, k);
      if (!zones.empty()) own.push_back(zones);
      const std::string zonesFile = hw::resolvedZonesFile(config, c);
      cams.push_back({{"name", c.name}, {"source", c.source.describe()}, {"lights", c.lightCount()},
                      {"calibrated", c.calibration.has_value()},
                      {"metric", c.calibration && c.calibration->heightM.has_value()},
                      {"zones_file", zonesFile.empty() ? nlohmann::json() : nlohmann::json(zonesFile)},
                      {"problems", own}});
      problems.insert(problems.end(), own.begin(), own.end());
    }
    if (json_) {
      printJson({{"file", file_}, {"version", hw::StationConfig::kVersion}, {"cameras", cams}, {"problems", problems}});
    } else {
      for (const auto& c : cams)
        std::cout << c["name"].get<std::string>() << ": " << c["source"].get<std::string>()
                  << (c["calibrated"].get<bool>() ? ", calibrated" : ", NOT calibrated")
                  << (c["zones_file"].is_null() ? std::string(", no zones file named")
                                                : ", zones " + c["zones_file"].get<std::string>())
                  << "\n";
      for (const auto& p : problems) std::cout << "problem: " << p << "\n";
    }
    return problems.empty() ? 0 : 1;
  }

  int runEval() {
    checkInput(count_ >= 1 && count_ <= 500, "--count must lie in 1..500");
    std::vector<double> focalErr, floorErr;
    int uncalibrated = 0, focalOk = 0, floorOk = 0, floorMeasured = 0;
    for (int k = 0; k < count_; ++k) {
      hw::CameraConfig c;
      c.name = "eval";
      c.source.kind = hw::SourceKind::Sim;
      c.source.sim.seed = static_cast<std::uint32_t>(seed_ + k);
      c.lights.kind = hw::LightsKind::Sim;
      hw::commissionSimulatedCamera(c);
      if (!c.calibration) {
        ++uncalibrated;
        continue;
      }
      // The truth, read here only to score.
      sim::SceneOptions o;
      o.seed = c.source.sim.seed;
      o.width = c.source.sim.width;
      o.height = c.source.sim.height;
      const sim::SimScene truth = sim::buildScene(o);
      const double f = truth.camera.intrinsics().fx;
      // Scored at the live stream's size, as the analysis uses it.
      const hw::CameraCalibration live = c.calibration->scaledTo(o.width, o.height);
      focalErr.push_back(std::abs(live.focalPx - f) / f);
      focalOk += focalErr.back() <= 0.02;
      // A 1 m stretch on the platform, 3 m in front of the camera's foot, across and along.
      const double floorZ = sim::floorLevel(o.kind).value_or(0.0);
      const Eigen::Vector3d foot(truth.camera.centre().x(), truth.camera.centre().y(), floorZ);
      for (const Eigen::Vector3d& step : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
        const Eigen::Vector3d a = foot + Eigen::Vector3d(0, 5, 0), b = a + step;
        const auto pa = truth.camera.project(a), pb = truth.camera.project(b);
        if (!pa || !pb) continue;
        const auto fa = floorPoint(live, pa->x(), pa->y()), fb = floorPoint(live, pb->x(), pb->y());
        if (!fa || !fb) continue;
        ++floorMeasured;
        floorErr.push_back(std::abs((*fa - *fb).norm() - 1.0));
        floorOk += floorErr.back() <= 0.03;
      }
    }
    const int calibrated = count_ - uncalibrated;
    nlohmann::json out = {
        {"cameras", count_}, {"calibrated", calibrated},
        {"focal", {{"within_2pct", focalOk}, {"median_rel_error", median(focalErr)},
                   {"max_rel_error", focalErr.empty() ? 0.0 : *std::max_element(focalErr.begin(), focalErr.end())}}},
        {"floor_1m", {{"measured", floorMeasured}, {"within_3pct", floorOk}, {"median_error_m", median(floorErr)},
                      {"max_error_m", floorErr.empty() ? 0.0 : *std::max_element(floorErr.begin(), floorErr.end())}}}};
    if (json_) {
      printJson(out);
    } else {
      std::cout << "calibrated " << calibrated << "/" << count_ << "; focal within 2 %: " << focalOk << "/" << calibrated
                << " (median " << 100 * median(focalErr) << " %); 1 m on the floor within 3 %: " << floorOk << "/"
                << floorMeasured << " (median " << 1000 * median(floorErr) << " mm)" << std::endl;
    }
    return 0;
  }

  CLI::App *init_ = nullptr, *check_ = nullptr, *eval_ = nullptr;
  bool sim_ = false, uncalibrated_ = false, json_ = false;
  std::string scene_ = "station", out_, file_;
  long long seed_ = 1;
  int cameras_ = 3, count_ = 20;
};

std::unique_ptr<Command> makeStationCommand() { return std::make_unique<StationCommand>(); }
const CommandRegistration kRegistered(makeStationCommand);

}  // namespace
}  // namespace vigil::cli
