// vigil-cli vp-eval: a VP method scored on a folder of images with a ground-truth CSV (the
// Eurasian Cities format, data/README.md), or on rendered station scenes (--station N).
//
// Per ground-truth VP: the nearest (thesis ratio) of the image's k strongest detections,
// k = the image's number of ground-truth VPs; a hit when the ratio ≤ t (0.02, 0.05, 0.10),
// reported per kind. Horizon: through the two strongest non-vertical detections
// (vp_metrics.h), AUC of the error up to 0.25. Station renders (1280×960, seeds 1..N,
// dark frames with the lights off for even seeds, lit for odd ones, people walking,
// noise 1–4): the detection with the ground truth's label (tracks, horizontal, vertical),
// its thesis ratio and 3D angular error with the render's K; for manhattan also with the
// render's focal length given ("hits_known_focal"), as calibration would give it.
// Bench (--bench N, vp_bench_scenes.h): N scenes of each half (tuning, held-back; or one
// with --half), scored like the station renders (per label, plus "secondary" for the
// non-Manhattan VPs against the detections labelled other), only the VPs the image shows
// enough of; and the detector's own horizon against the exact one.
// The horizon scored everywhere is the detector's own (VpResult::horizon); folders also
// report "horizon_from_vps", the line through the two best non-vertical VPs, for comparison.
#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <cmath>
#include <filesystem>
#include <limits>


#include "command.h"
#include "quiet_stderr.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/vp/vp_bench_scenes.h"
#include "vigil/vp/vp_detector.h"
#include "vigil/vp/vp_ground_truth.h"
#include "vigil/vp/vp_metrics.h"

namespace vigil::cli {
namespace {

cv::Mat readQuietly(const std::string& path) {
  QuietStderr quiet;
  return readVpImage(path);
}

const double kThresholds[3] = {0.02, 0.05, 0.10};

struct Tally {
  int total = 0;
  int hits[3] = {0, 0, 0};
  std::vector<double> angles;  // degrees (station only)
  void add(double ratio) {
    ++total;
    for (int t = 0; t < 3; ++t) hits[t] += ratio <= kThresholds[t] ? 1 : 0;
  }
  nlohmann::json json() const {
    nlohmann::json j = {{"count", total}};
    for (int t = 0; t < 3; ++t)
      j["hit_" + std::to_string(kThresholds[t]).substr(0, 4)] = total ? double(hits[t]) / total : 0.0;
    if (!angles.empty()) {
      j["median_angle_deg"] = percentile(angles, 50);
      j["p90_angle_deg"] = percentile(angles, 90);
    }
    return j;
  }
};

class VpEvalCommand : public Command {
 public:
  const char* name() const override { return "vp-eval"; }
  const char* description() const override {
    return "Score a VP method on images with a ground-truth CSV, or on rendered station scenes";
  }
  void define(CLI::App& app) override {
    app.add_option("--images", images_, "Folder of the images named in the CSV");
    app.add_option("--gt", gt_, "Ground-truth CSV (Eurasian Cities format)");
    app.add_option("--station", station_, "Render and score N station scenes (seeds 1..N)");
    app.add_option("--bench", bench_, "Generate and score N bench scenes of each half (tuning, held-back)");
    app.add_option("--save", save_, "With --bench: also write each scene's image into this folder");
    app.add_option("--half", half_, "With --bench: tuning, held-back or both (default)");
    app.add_option("--method", method_, "manhattan (default), station, station-thesis");
    app.add_option("--limit", limit_, "Score only the first N images of the CSV");
    app.add_flag("--per-image", perImage_, "List every image's scores in the JSON");
    app.add_flag("--json", json_, "Print JSON");
  }

  int run() override {
    const VpMethod method = vpMethodFromString(method_);
    checkInput(station_ > 0 || bench_ > 0 || (!images_.empty() && !gt_.empty()),
               "give --images DIR and --gt CSV, --station N or --bench N");
    checkInput(station_ >= 0 && station_ <= 10000, "--station must lie in 0..10000");
    checkInput(bench_ >= 0 && bench_ <= 10000, "--bench must lie in 0..10000");
    checkInput(half_ == "both" || half_ == "tuning" || half_ == "held-back",
               "--half must be tuning, held-back or both, got \"" + half_ + "\"");
    nlohmann::json out;
    if (bench_ > 0) {
      out["scenes_per_half"] = bench_;
      if (half_ != "held-back") out["tuning"] = evalBench(method, VpBenchHalf::Tuning);
      if (half_ != "tuning") out["held_back"] = evalBench(method, VpBenchHalf::HeldBack);
    } else {
      out = station_ > 0 ? evalStation(method) : evalFolder(method);
    }
    out["method"] = toString(method);
    if (json_) {
      printJson(out);
    } else {
      std::cout << out.dump(2) << std::endl;
    }
    return 0;
  }

 private:
  nlohmann::json evalFolder(VpMethod method) {
    const std::vector<GtImage> gt = readVpGroundTruth(gt_);
    checkInput(std::filesystem::is_directory(images_), "--images \"" + images_ + "\" is not a folder");
    std::map<std::string, Tally> byKind;
    std::vector<std::optional<double>> horizon, horizonFromVps;
    std::vector<double> times;
    nlohmann::json perImage = nlohmann::json::array();
    int done = 0;
    for (const GtImage& g : gt) {
      if (limit_ > 0 && done >= limit_) break;
      ++done;
      const cv::Mat image = readQuietly((std::filesystem::path(images_) / g.image).string());
      checkInput(image.cols == g.width && image.rows == g.height,
                 g.image + " is " + sizeToString(image.cols, image.rows) + " but the CSV says " +
                     sizeToString(g.width, g.height));
      const long long start = nowNanoseconds();
      const VpResult r = detectVanishingPoints(image, {method, std::nullopt});
      times.push_back(millisecondsSince(start));
      const double cx = (g.width - 1) / 2.0, cy = (g.height - 1) / 2.0;
      const size_t k = std::min(g.vps.size(), r.vps.size());
      nlohmann::json ratios = nlohmann::json::array();
      for (const VanishingPoint& t : g.vps) {
        double best = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < k; ++i) best = std::min(best, thesisRatio(r.vps[i], t, cx, cy));
        byKind[toString(t.label)].add(best);
        byKind["all"].add(best);
        ratios.push_back(std::isfinite(best) ? nlohmann::json(best) : nlohmann::json(nullptr));
      }
      const std::optional<double> e =
          r.horizon ? horizonLineError(r.horizon->line, g.horizonY0, g.horizonYW, g.width, g.height) : std::nullopt;
      horizon.push_back(e);
      horizonFromVps.push_back(horizonError(r.vps, g.horizonY0, g.horizonYW, g.width, g.height));
      if (perImage_)
        perImage.push_back({{"image", g.image}, {"ratios", ratios}, {"detections", r.vps.size()},
                            {"horizon_error", e ? nlohmann::json(*e) : nlohmann::json(nullptr)},
                            {"ms", times.back()}});
    }
    nlohmann::json hits;
    for (const auto& [kind, t] : byKind) hits[kind] = t.json();
    std::vector<double> herr;
    for (const auto& e : horizon) herr.push_back(e ? *e : 1e3);
    nlohmann::json out = {{"images", done}, {"hits", hits},
                          {"horizon", {{"auc_0.25", horizonAuc(horizon)}, {"median_error", percentile(herr, 50)},
                                       {"failures", std::count(horizon.begin(), horizon.end(), std::nullopt)}}},
                          {"horizon_from_vps", {{"auc_0.25", horizonAuc(horizonFromVps)}}},
                          {"ms", {{"p50", percentile(times, 50)}, {"p90", percentile(times, 90)},
                                  {"max", percentile(times, 100)}}}};
    if (perImage_) out["per_image"] = perImage;
    return out;
  }

  nlohmann::json evalStation(VpMethod method) {
    std::map<std::string, Tally> byLabel, byLabelKnown;
    std::vector<double> times;
    nlohmann::json perImage = nlohmann::json::array();
    for (int i = 1; i <= station_; ++i) {
      sim::SceneOptions o;
      o.seed = std::uint32_t(i);
      o.width = 1280, o.height = 960;
      o.timeSeconds = 2.5 * i;
      o.noiseSigma = 1.0 + (i % 4);
      o.ambient = (i % 3 == 0) ? 0.08 : 0.2;
      const sim::RenderedSet set = sim::renderSet(o);
      const bool dark = i % 2 == 0;
      const cv::Mat& frame = dark ? set.ambient : set.lit.front();
      const Intrinsics& K = set.sim.camera.intrinsics();
      nlohmann::json scores;
      std::optional<double> focalUsed;
      // Unknown focal (the detector estimates it), then the render's focal as calibration
      // would give it.
      for (int known = 0; known < 2; ++known) {
        if (known && method != VpMethod::Manhattan) break;
        const long long start = nowNanoseconds();
        const VpResult r = detectVanishingPoints(frame, {method, known ? std::optional<double>(K.fx) : std::nullopt});
        if (!known) times.push_back(millisecondsSince(start)), focalUsed = r.focal;
        for (const VanishingPoint& t : set.sim.vps) {
          const VanishingPoint* found = nullptr;
          for (const VanishingPoint& d : r.vps)
            if (d.label == t.label) { found = &d; break; }
          const double ratio = found ? thesisRatio(*found, t, K.cx, K.cy) : std::numeric_limits<double>::infinity();
          const double angle = found ? angularErrorDeg(*found, t, K.fx, K.cx, K.cy) : 90.0;
          Tally& tally = (known ? byLabelKnown : byLabel)[toString(t.label)];
          tally.add(ratio);
          tally.angles.push_back(angle);
          if (!known)
            scores[toString(t.label)] = {{"ratio", std::isfinite(ratio) ? nlohmann::json(ratio) : nlohmann::json(nullptr)},
                                         {"angle_deg", angle}};
        }
      }
      if (perImage_)
        perImage.push_back({{"seed", i}, {"dark", dark}, {"scores", scores}, {"ms", times.back()},
                            {"focal", focalUsed ? nlohmann::json(*focalUsed) : nlohmann::json(nullptr)}});
    }
    nlohmann::json hits;
    for (const auto& [label, t] : byLabel) hits[label] = t.json();
    nlohmann::json hitsKnown;
    for (const auto& [label, t] : byLabelKnown) hitsKnown[label] = t.json();
    nlohmann::json out = {{"scenes", station_}, {"hits", hits}, {"hits_known_focal", hitsKnown},
                          {"ms", {{"p50", percentile(times, 50)}, {"p90", percentile(times, 90)},
                                  {"max", percentile(times, 100)}}}};
    if (perImage_) out["per_image"] = perImage;
    return out;
  }

  static nlohmann::json truthJson(const VpBenchScene& scene) {
    nlohmann::json t = nlohmann::json::array();
    for (const VpBenchTruth& g : scene.truth)
      t.push_back({{"name", g.name}, {"x", g.vp.x}, {"y", g.vp.y}, {"w", g.vp.w}, {"segments", g.segments},
                   {"scorable", g.scorable}});
    return t;
  }

  nlohmann::json evalBench(VpMethod method, VpBenchHalf half) {
    std::map<std::string, Tally> byLabel, byLabelKnown;
    std::vector<double> times, horizonErrors;
    std::vector<std::optional<double>> horizon;
    nlohmann::json perImage = nlohmann::json::array();
    for (int i = 0; i < bench_; ++i) {
      const VpBenchScene scene = makeVpBenchScene(half, i);
      if (!save_.empty()) {
        std::filesystem::create_directories(save_);
        const std::string file = (std::filesystem::path(save_) / (std::string(toString(half)) + "_" + std::to_string(i) + ".png")).string();
        checkInput(cv::imwrite(file, scene.image), "cannot write " + file);
      }
      const int W = scene.image.cols, H = scene.image.rows;
      nlohmann::json scores;
      for (int known = 0; known < 2; ++known) {
        if (known && method != VpMethod::Manhattan) break;
        const long long start = nowNanoseconds();
        const VpResult r =
            detectVanishingPoints(scene.image, {method, known ? std::optional<double>(scene.focal) : std::nullopt});
        if (!known) {
          times.push_back(millisecondsSince(start));
          const Eigen::Vector3d& g = scene.horizon;
          const std::optional<double> e =
              r.horizon ? horizonLineError(r.horizon->line, -g.z() / g.y(), -(g.x() * W + g.z()) / g.y(), W, H)
                        : std::nullopt;
          horizon.push_back(e);
          horizonErrors.push_back(e ? *e : 1e3);
          scores["horizon_error"] = e ? nlohmann::json(*e) : nlohmann::json(nullptr);
        }
        for (const VpBenchTruth& t : scene.truth) {
          if (!t.scorable) continue;
          double ratio = std::numeric_limits<double>::infinity(), angle = 90.0;
          for (const VanishingPoint& d : r.vps) {
            if (d.label != t.vp.label) continue;
            const double a = angularErrorDeg(d, t.vp, scene.focal, scene.cx, scene.cy);
            // The labelled VP; among the secondary ones, the nearest.
            if (t.vp.label != VpLabel::Other || a < angle)
              angle = a, ratio = thesisRatio(d, t.vp, scene.cx, scene.cy);
            if (t.vp.label != VpLabel::Other) break;
          }
          const std::string kind = t.vp.label == VpLabel::Other ? "secondary" : toString(t.vp.label);
          Tally& tally = (known ? byLabelKnown : byLabel)[kind];
          tally.add(ratio);
          tally.angles.push_back(angle);
          if (!known)
            scores[t.name] = {{"ratio", std::isfinite(ratio) ? nlohmann::json(ratio) : nlohmann::json(nullptr)},
                              {"angle_deg", angle}};
        }
      }
      if (perImage_)
        perImage.push_back({{"index", i}, {"render", scene.render}, {"clutter", scene.clutter},
                            {"occluders", scene.occluders}, {"sparse", scene.sparse}, {"dark", scene.dark},
                            {"focal", scene.focal}, {"pitch", scene.pitchDeg}, {"roll", scene.rollDeg},
                            {"yaw", scene.yawDeg}, {"scores", scores}, {"ms", times.back()}, {"truth", truthJson(scene)}});
    }
    nlohmann::json hits, hitsKnown;
    for (const auto& [label, t] : byLabel) hits[label] = t.json();
    for (const auto& [label, t] : byLabelKnown) hitsKnown[label] = t.json();
    nlohmann::json out = {{"scenes", bench_}, {"hits", hits}, {"hits_known_focal", hitsKnown},
                          {"horizon", {{"auc_0.25", horizonAuc(horizon)}, {"median_error", percentile(horizonErrors, 50)},
                                       {"failures", std::count(horizon.begin(), horizon.end(), std::nullopt)}}},
                          {"ms", {{"p50", percentile(times, 50)}, {"p90", percentile(times, 90)},
                                  {"max", percentile(times, 100)}}}};
    if (perImage_) out["per_image"] = perImage;
    return out;
  }

  std::string images_, gt_, method_ = "manhattan", half_ = "both", save_;
  int station_ = 0, limit_ = 0, bench_ = 0;
  bool perImage_ = false, json_ = false;
};

std::unique_ptr<Command> makeVpEvalCommand() { return std::make_unique<VpEvalCommand>(); }
const CommandRegistration kRegistered(makeVpEvalCommand);

}  // namespace
}  // namespace vigil::cli
