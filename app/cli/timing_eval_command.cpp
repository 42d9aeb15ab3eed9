// vigil-cli timing-eval: the capture timing scored end to end on the simulated station. For
// each injected delivery delay (frames handed over late, queued as a stream does), Calibrate
// timing must find the delay exactly; capture + classify with the settle time it sets must
// give the verdicts of an ideal camera (no delay); and with a settle time too short (half the
// delay) the checked sequence must refuse, never give a wrong verdict. The same too-short
// capture without the frame check shows what the check prevents.
#include <map>
#include <random>

#include "command.h"
#include "eval_rate.h"
#include "number_list.h"
#include "sim_cases.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"
#include "vigil/hw/capture/timing_calibration.h"
#include "vigil/hw/sim/sim_station.h"

namespace vigil::cli {
namespace {

struct Region {
  cv::Rect roi;
  std::string truth;
  bool board = false;
};

struct Case {
  SimCase c;
  std::vector<Region> regions;
  cv::Rect check;                      // every region together: where the lights must show
  std::vector<std::string> reference;  // the ideal camera's answers, one per region
};

class TimingEvalCommand : public Command {
 public:
  const char* name() const override { return "timing-eval"; }
  const char* description() const override {
    return "Score Calibrate timing and the capture frame check on simulated cameras that deliver late";
  }

  void define(CLI::App& app) override {
    app.add_option("--delays", delays_, "Injected delivery delays, frames (default 0,1,2,3,4,5)");
    app.add_option("--count", count_, "Cases of each of board, knife, umbrella (default 5)");
    app.add_option("--seed", seed_, "Seed of the case list, 0..4294967295 (default 1)");
    app.add_option("--fps", fps_, "Camera frame rate (default 15)");
    app.add_option("--buffer", buffer_, "Frames the stream queues, 0..600 (default 30)");
    app.add_option("--min-rise", minRise_, "The frame check's margin, grey levels (default 3)");
    app.add_flag("--json", json_, "Print the scores as JSON");
  }

  int run() override {
    const long long start = nowNanoseconds();
    const std::vector<int> delays = parseNumberList<int>(delays_, "--delays \"" + delays_ + "\" is not a list like 0,1,2");
    checkInput(!delays.empty(), "--delays needs at least one delay");
    for (int d : delays) checkInput(d >= 0 && d <= 30, "--delays must lie in 0..30 frames");
    checkInput(count_ >= 1 && count_ <= 200, "--count must lie in 1..200");
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL, "--seed must lie in 0..4294967295");
    checkInput(fps_ >= 5.0 && fps_ <= 60.0, "--fps must lie in 5..60");
    checkInput(buffer_ >= 0 && buffer_ <= 600, "--buffer must lie in 0..600");
    checkInput(minRise_ > 0.0 && minRise_ <= 255.0, "--min-rise must lie in (0, 255]");

    std::vector<Case> cases = makeCases();
    Rate referenceTruth;
    for (Case& k : cases) {  // the ideal camera: no delay, the default settle time
      hw::CaptureOptions o;
      o.region = k.check, o.minRise = minRise_;
      k.reference = answers(k, 0, 0, o, nullptr);
      for (size_t i = 0; i < k.regions.size(); ++i) referenceTruth.add(k.reference[i] == k.regions[i].truth);
    }
    nlohmann::json rows = nlohmann::json::array();
    bool allFound = true, allSame = true, noneWrong = true, allRefused = true;
    for (const int d : delays) {
      hw::SimStationOptions so = stationOptions(sceneOptions(cases[0].c, 640, 480, 2, 0.2, 2.0), d);
      so.scene.kind = sim::SceneKind::Board;
      auto station = std::make_shared<hw::SimStation>(so);
      hw::SimCamera camera(station);
      hw::SimLights lights(station);
      hw::TimingOptions to;
      to.maxDelay = std::chrono::milliseconds(static_cast<int>(1000.0 * (d + 4) / fps_));
      const hw::TimingCalibration t = hw::calibrateTiming(camera, lights, to);
      Rate same, truth, shortRefused, shortWrong, uncheckedWrong;
      int sequencesRefused = 0;
      for (const Case& k : cases) {
        hw::CaptureOptions o;
        o.settle = t.settle, o.region = k.check, o.minRise = minRise_;
        bool refused = false;
        const std::vector<std::string> got = answers(k, d, buffer_, o, &refused);
        sequencesRefused += refused ? 1 : 0;
        for (size_t i = 0; i < k.regions.size(); ++i) {
          same.add(!refused && got[i] == k.reference[i]);
          truth.add(!refused && got[i] == k.regions[i].truth);
        }
        if (d == 0) continue;  // no settle time is too short for an ideal camera
        hw::CaptureOptions tooShort = o;
        tooShort.settle = std::chrono::milliseconds(static_cast<long long>(d * 500.0 / fps_));
        const std::vector<std::string> s = answers(k, d, buffer_, tooShort, &refused);
        shortRefused.add(refused);
        for (size_t i = 0; i < k.regions.size() && !refused; ++i) shortWrong.add(s[i] != k.reference[i]);
        tooShort.minRise = 0.0;
        const std::vector<std::string> u = answers(k, d, buffer_, tooShort, nullptr);
        for (size_t i = 0; i < k.regions.size(); ++i) uncheckedWrong.add(u[i] != k.reference[i]);
      }
      allFound = allFound && t.delayFrames == d;
      allSame = allSame && same.hits == same.count;
      if (d > 0) {
        noneWrong = noneWrong && shortWrong.hits == 0;
        allRefused = allRefused && shortRefused.hits == shortRefused.count;
      }
      rows.push_back({{"delay", d}, {"found", t.delayFrames}, {"consistent", t.consistent},
                      {"settle_ms", t.settle.count()}, {"calibration_s", t.seconds},
                      {"refused_with_settle", sequencesRefused},
                      {"same_as_no_delay", same.json()}, {"correct", truth.json()},
                      {"too_short_settle_ms", d > 0 ? nlohmann::json(static_cast<long long>(d * 500.0 / fps_)) : nlohmann::json(nullptr)},
                      {"too_short_refused", shortRefused.json()}, {"too_short_wrong", shortWrong.json()},
                      {"too_short_unchecked_differs", uncheckedWrong.json()}});
      if (!json_)
        std::cout << "delay " << d << ": found " << t.delayFrames << ", settle " << t.settle.count() << " ms; "
                  << same.hits << "/" << same.count << " answers as with no delay; too short: "
                  << shortRefused.hits << "/" << shortRefused.count << " refused, " << shortWrong.hits
                  << " wrong (unchecked: " << uncheckedWrong.hits << "/" << uncheckedWrong.count
                  << " differ)" << std::endl;
    }
    const nlohmann::json out = {
        {"seed", seed_}, {"count", count_}, {"fps", fps_}, {"buffer", buffer_}, {"min_rise", minRise_},
        {"no_delay_correct", referenceTruth.json()}, {"delays", rows},
        {"targets", {{"delay_found_exactly", allFound}, {"same_verdicts_with_its_settle", allSame},
                     {"too_short_all_refused", allRefused}, {"too_short_none_wrong", noneWrong}}},
        {"ms", millisecondsSince(start)}};
    if (json_) printJson(out);
    else std::cout << "no delay: " << referenceTruth.hits << "/" << referenceTruth.count << " correct" << std::endl;
    return 0;
  }

 private:
  hw::SimStationOptions stationOptions(const sim::SceneOptions& scene, int delay, int buffer = -1) const {
    hw::SimStationOptions o;
    o.scene = scene;
    o.fps = fps_;
    o.deliveryDelayFrames = delay;
    o.streamBuffer = buffer < 0 ? buffer_ : buffer;
    return o;
  }

  std::vector<Case> makeCases() const {
    std::vector<Case> out;
    for (const SimCase& c : makeSimCases(static_cast<std::uint32_t>(seed_), count_)) {
      Case k;
      k.c = c;
      const sim::SimScene world = sim::buildScene(sceneOptions(c, 640, 480, 2, 0.2, 2.0));
      const sim::GeometryBuffers buffers = sim::renderGeometry(world.scene, world.camera, world.rig);
      std::mt19937 rng(c.rectSeed);
      for (const sim::ItemTruth& item : world.items) {
        const cv::Rect box = sim::visibleBox(buffers.objectId, item.objectId);
        if (box.width < 8 || box.height < 8) continue;
        const cv::Rect roi = looseRectangle(box, rng, buffers.objectId.size());
        k.regions.push_back({roi, item.label, c.kind == sim::SceneKind::Board});
        k.check = k.check.empty() ? roi : (k.check | roi);
      }
      if (!k.regions.empty()) out.push_back(k);
    }
    checkInput(!out.empty(), "no case has a visible item");
    return out;
  }

  // Captures the case on a fresh camera handing frames over `delay` late and answers each
  // region (board: the shape; held items: the verdict). Refused sequences answer nothing.
  std::vector<std::string> answers(const Case& k, int delay, int buffer, const hw::CaptureOptions& o,
                                   bool* refused) const {
    auto station = std::make_shared<hw::SimStation>(
        stationOptions(sceneOptions(k.c, 640, 480, 2, 0.2, 2.0), delay, buffer));
    hw::SimCamera camera(station);
    hw::SimLights lights(station);
    hw::CaptureResult r;
    if (refused) *refused = false;
    try {
      r = hw::runCaptureSequence(camera, lights, o);
    } catch (const hw::CaptureError& e) {
      if (!refused || e.kind() != hw::CaptureFailure::NotSeen) throw;
      *refused = true;
      return std::vector<std::string>(k.regions.size(), "refused");
    }
    const LightCapture capture{r.lit, r.ambient, station->world().rig.lights};
    RegionAnalysisOptions analysis;
    analysis.photometric = PhotometricOptions::policy();
    std::vector<std::string> out;
    for (const Region& region : k.regions) {
      const RegionAnalysis a = analyseRegion(capture, region.roi, analysis);
      out.push_back(region.board ? toString(a.fit.best) : toString(a.verdict.label));
    }
    return out;
  }

  std::string delays_ = "0,1,2,3,4,5";
  int count_ = 5, buffer_ = 30;
  long long seed_ = 1;
  double fps_ = 15.0, minRise_ = 3.0;
  bool json_ = false;
};

std::unique_ptr<Command> makeTimingEvalCommand() { return std::make_unique<TimingEvalCommand>(); }
const CommandRegistration kRegistered(makeTimingEvalCommand);

}  // namespace
}  // namespace vigil::cli
