// vigil-cli depth-eval: the plane extraction and the VP check scored on depth frames with
// their true planes (hw/sim/depth_bench.h): the simulated station's Kinect-class camera and
// a room corner with a box. Per half (tuning seeds 1..N, held-out 1001..1000+N): per true
// plane kind the median and worst normal angle and offset of the found planes matched to
// it, the planes found that match nothing, and (station) the floor's angle to the vertical
// VP and the camera height from the floor against the truth.
#ifdef VIGIL_HAVE_PLANES
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "command.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/depth_bench.h"
#include "vigil/planes/plane_extraction.h"
#include "vigil/planes/vp_agreement.h"

namespace vigil::cli {
namespace {

struct Spread {
  std::vector<double> values;
  nlohmann::json json() const {
    if (values.empty()) return nullptr;
    std::vector<double> v = values;
    std::sort(v.begin(), v.end());
    return {{"count", v.size()}, {"median", v[v.size() / 2]}, {"max", v.back()}};
  }
};

class DepthEvalCommand : public Command {
 public:
  const char* name() const override { return "depth-eval"; }
  const char* description() const override {
    return "Plane accuracy and the VP check on simulated depth frames with true planes (station, corner with a box)";
  }
  void define(CLI::App& app) override {
    app_ = &app;
    app.add_option("--scene", scene_, "station, corner or all (default all)");
    app.add_option("--cases", cases_, "Cases per half, 1..200 (default 10)");
    app.add_option("--half", half_, "tuning, held-out or both (default both)");
    app.add_option("--threshold", options_.threshold, "Inlier distance to the plane, metres (default 0.02)");
    app.add_option("--max-planes", options_.maxPlanes, "At most this many planes, 1..64 (default 8)");
    app.add_option("--min-inliers", options_.minInliers, "A plane with fewer inliers ends the search (default 1500)");
    app.add_option("--normal-cell", options_.normalCell,
                   "Local normals from cubes of this size, metres (0 = off; default 0.05 for the corner, 0 for the station)");
    app.add_option("--normal-angle", options_.normalAngleDeg, "With local normals: the largest angle, degrees (default 10)");
    app.add_flag("--no-corner-refit", noRefit_, "Keep each plane's own least-squares fit (to see the corner pull)");
    app.add_option("--save", save_, "Folder to write each case's depth PNG (16-bit mm) and truth JSON into");
    app.add_flag("--json", json_, "Print JSON");
  }
  int run() override {
    const long long start = nowNanoseconds();
    checkInput(scene_ == "station" || scene_ == "corner" || scene_ == "all",
               "--scene must be station, corner or all, got " + scene_);
    checkInput(half_ == "tuning" || half_ == "held-out" || half_ == "both",
               "--half must be tuning, held-out or both, got " + half_);
    checkInput(cases_ >= 1 && cases_ <= 200, "--cases must lie in 1..200, got " + std::to_string(cases_));
    options_.refitCorners = !noRefit_;
    normalCellGiven_ = app_->get_option("--normal-cell")->count() > 0;
    options_.check();
    if (!save_.empty())
      checkInput(std::filesystem::is_directory(save_), "--save: " + save_ + " is not a folder");
    nlohmann::json out = {{"threshold", options_.threshold}, {"corner_refit", options_.refitCorners}};
    for (const std::string scene : {"station", "corner"}) {
      if (scene_ != "all" && scene_ != scene) continue;
      for (const std::string half : {"tuning", "held-out"}) {
        if (half_ != "both" && half_ != half) continue;
        out[scene][half] = evaluate(scene, half == "tuning" ? 1u : 1001u);
      }
    }
    out["ms"] = millisecondsSince(start);
    if (json_) {
      printJson(out);
    } else {
      for (const auto& [scene, halves] : out.items()) {
        if (!halves.is_object()) continue;
        for (const auto& [half, r] : halves.items()) {
          std::printf("%s, %s half (%d cases):\n", scene.c_str(), half.c_str(), r["cases"].get<int>());
          for (const auto& [kind, s] : r["planes"].items())
            std::printf("  %-10s n=%-3d of %d cases  angle median %.3f max %.3f deg  offset median %.1f max %.1f mm\n",
                        kind.c_str(), s["angle_deg"]["count"].get<int>(), r["cases"].get<int>(),
                        s["angle_deg"]["median"].get<double>(), s["angle_deg"]["max"].get<double>(),
                        1000 * s["offset_m"]["median"].get<double>(), 1000 * s["offset_m"]["max"].get<double>());
          std::printf("  spurious planes %d\n", r["spurious"].get<int>());
          if (r.contains("floor_vs_vertical_deg") && !r["floor_vs_vertical_deg"].is_null())
            std::printf("  floor vs vertical VP median %.3f max %.3f deg; camera height error median %.1f max %.1f mm\n",
                        r["floor_vs_vertical_deg"]["median"].get<double>(), r["floor_vs_vertical_deg"]["max"].get<double>(),
                        1000 * r["height_error_m"]["median"].get<double>(), 1000 * r["height_error_m"]["max"].get<double>());
        }
      }
    }
    return 0;
  }

 private:
  nlohmann::json evaluate(const std::string& scene, std::uint32_t firstSeed) {
    std::map<std::string, Spread> angles, offsets;
    Spread floorAngle, heightError;
    int spurious = 0, noFloor = 0, suspect = 0;
    for (int k = 0; k < cases_; ++k) {
      const sim::DepthCase c = sim::makeDepthCase(scene, firstSeed + static_cast<std::uint32_t>(k));
      if (!save_.empty()) saveCase(c);
      planes::PlaneOptions o = options_;
      if (!normalCellGiven_) o.normalCell = scene == "corner" ? 0.05 : 0.0;
      const planes::PlaneResult r = planes::extractPlanes(sim::depthCasePoints(c), o);
      const std::vector<sim::PlaneMatch> matches = sim::matchPlanes(c, r.planes);
      std::map<int, bool> seen;
      for (const sim::PlaneMatch& m : matches) {
        // A true plane found twice (split by quantisation) counts its first, largest find.
        if (m.truth < 0 || seen[m.truth]) {
          spurious += m.truth < 0;
          continue;
        }
        seen[m.truth] = true;
        angles[c.planes[m.truth].name].values.push_back(m.angleDeg);
        offsets[c.planes[m.truth].name].values.push_back(m.offsetM);
      }
      const planes::VpAgreement check =
          planes::checkPlanesAgainstVps(r.planes, c.colourIntrinsics.K(), c.vps, c.colourFromDepth);
      suspect += check.suspect;
      if (!check.floor || !check.cameraHeight) {
        ++noFloor;
        continue;
      }
      floorAngle.values.push_back(check.angles.front().angleDeg);
      heightError.values.push_back(std::abs(*check.cameraHeight - c.colourCameraHeight));
    }
    nlohmann::json planesJson = nlohmann::json::object();
    for (const auto& [kind, s] : angles) planesJson[kind] = {{"angle_deg", s.json()}, {"offset_m", offsets[kind].json()}};
    return {{"cases", cases_},          {"first_seed", firstSeed},
            {"planes", planesJson},     {"spurious", spurious},
            {"no_floor", noFloor},      {"vp_suspect_cases", suspect},
            {"floor_vs_vertical_deg", floorAngle.json()}, {"height_error_m", heightError.json()}};
  }

  void saveCase(const sim::DepthCase& c) {
    const std::string stem = (std::filesystem::path(save_) / (c.scene + "_" + std::to_string(c.seed))).string();
    if (!cv::imwrite(stem + ".png", c.depthMm)) throw OutputError("cannot write " + stem + ".png");
    nlohmann::json planes = nlohmann::json::array();
    for (const sim::TruePlane& p : c.planes)
      planes.push_back({{"name", p.name}, {"normal", {p.normal.x(), p.normal.y(), p.normal.z()}}, {"d", p.d}});
    const Intrinsics& k = c.depthIntrinsics;
    nlohmann::json vps = nlohmann::json::array();
    for (const VanishingPoint& v : c.vps) vps.push_back({{"x", v.x}, {"y", v.y}, {"w", v.w}, {"label", toString(v.label)}});
    const Eigen::Matrix3d K = c.colourIntrinsics.K();
    const Eigen::Vector3d t = c.colourFromDepth.translation();
    const nlohmann::json truth = {{"depth_intrinsics", {k.fx, k.fy, k.cx, k.cy}},
                                  {"planes", planes},
                                  {"camera_height", c.colourCameraHeight},
                                  {"K", {{K(0, 0), K(0, 1), K(0, 2)}, {K(1, 0), K(1, 1), K(1, 2)}, {K(2, 0), K(2, 1), K(2, 2)}}},
                                  {"vps", vps},
                                  {"depth_offset", {t.x(), t.y(), t.z()}}};
    std::ofstream(stem + ".json") << truth.dump(2) << '\n';
  }

  std::string scene_ = "all", half_ = "both", save_;
  int cases_ = 10;
  bool noRefit_ = false, json_ = false, normalCellGiven_ = false;
  CLI::App* app_ = nullptr;
  planes::PlaneOptions options_ = [] {
    planes::PlaneOptions o;
    o.minInliers = 1500;
    return o;
  }();
};

std::unique_ptr<Command> makeDepthEval() { return std::make_unique<DepthEvalCommand>(); }
const CommandRegistration kRegistered(makeDepthEval);

}  // namespace
}  // namespace vigil::cli
#endif  // VIGIL_HAVE_PLANES
