// vigil-cli cameras probe --source SPEC [--seconds N] --json: the technician's check of a
// camera with no lights: frames, rate, size and outages over N seconds.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "command.h"
#include "quiet_stderr.h"
#include "vigil/core/error.h"
#include "vigil/hw/camera/camera_probe.h"
#include "vigil/hw/camera_sources.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/sim/sim_station.h"

namespace vigil::cli {
namespace {

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool isIndex(const std::string& s) {
  return !s.empty() && s.size() < 4 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool isStream(const std::string& s) {
  return startsWith(s, "rtsp://") || startsWith(s, "http://") || startsWith(s, "https://");
}

class CamerasCommand : public Command {
 public:
  const char* name() const override { return "cameras"; }
  const char* description() const override { return "Cameras without lights: probe a source"; }
  void define(CLI::App& app) override {
    app.require_subcommand(1);
    probe_ = app.add_subcommand("probe", "Count a source's frames, rate, size and outages for a while");
    probe_->add_option("--source", source_, "sim, a USB index, a video file, an image folder or an rtsp://, http(s):// URL")
        ->required();
    probe_->add_option("--seconds", seconds_, "How long to probe, 1..3600 (default 10)");
    probe_->add_option("--open-timeout", openTimeoutMs_, "Longest wait for a camera or stream to open or send a frame, ms (default 5000)");
    probe_->add_option("--min-gap", minGapMs_,
                       "Shortest gap counted as an outage, ms (default 1000; at least 3 frame intervals)");
    probe_->add_option("--fps", folderFps_, "Frame rate of an image folder (default 15)");
    probe_->add_option("--scene", scene_, "Simulated scene for --source sim (default station)");
    probe_->add_option("--seed", seed_, "Simulated station seed (default 1)");
    probe_->add_flag("--json", json_, "Print JSON");
  }

  int run() override {
    checkInput(seconds_ >= 1 && seconds_ <= 3600, "--seconds must lie in 1..3600");
    checkInput(openTimeoutMs_ >= 100 && openTimeoutMs_ <= 60000, "--open-timeout must lie in 100..60000 ms");
    checkInput(minGapMs_ >= 100 && minGapMs_ <= 600000, "--min-gap must lie in 100..600000 ms");
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL, "seed must lie in 0..4294967295");
    hw::CameraProbeResult r;
    {
      QuietStderr quiet;  // FFmpeg and the decoders complain on stderr; our error is the one line
      hw::SourceReopener reopen;
      std::unique_ptr<hw::FrameSource> source;
      try {
        source = open(&reopen);
      } catch (const hw::DeviceError& e) {
        throw InputError(e.what());  // names the source
      }
      hw::CameraProbeOptions options;
      options.duration = std::chrono::seconds(seconds_);
      options.minGap = std::chrono::milliseconds(minGapMs_);
      r = hw::CameraProbe(options).run(std::move(source), reopen);
    }
    if (r.frames == 0) {
      if (!r.ended.empty()) throw InputError(r.ended);
      throw InputError("source " + r.source + " never answered: no frame in " + std::to_string(seconds_) + " s");
    }
    nlohmann::json outages = nlohmann::json::array();
    for (const auto& o : r.outages)
      outages.push_back({{"start", hw::toIso8601Utc(o.start)},
                         {"end", o.end ? nlohmann::json(hw::toIso8601Utc(*o.end)) : nlohmann::json(nullptr)}});
    const nlohmann::json out = {{"source", r.source}, {"frames", r.frames}, {"fps", r.fps},
                                {"width", r.width}, {"height", r.height}, {"seconds", r.seconds},
                                {"outages", outages}, {"reopened", r.reopened},
                                {"ended", r.ended.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.ended)}};
    if (json_) {
      printJson(out);
    } else {
      std::cout << r.source << ": " << r.frames << " frames of " << r.width << "x" << r.height << " at "
                << r.fps << " fps in " << r.seconds << " s, " << r.outages.size() << " outage(s)";
      if (!r.ended.empty()) std::cout << "; ended early: " << r.ended;
      std::cout << std::endl;
    }
    return 0;
  }

 private:
  // The source SPEC names, opened; streams and USB cameras get a way to be reopened.
  std::unique_ptr<hw::FrameSource> open(hw::SourceReopener* reopen) {
    namespace fs = std::filesystem;
    if (source_ == "sim") {
      hw::SimStationOptions o;
      o.scene.kind = sim::sceneKindFromString(scene_);
      o.scene.seed = static_cast<std::uint32_t>(seed_);
      return std::make_unique<hw::SimCamera>(std::make_shared<hw::SimStation>(o));
    }
    hw::OpenCvSourceOptions o;
    o.spec = source_;
    o.openTimeout = std::chrono::milliseconds(openTimeoutMs_);
    o.realTime = true;
    if (isIndex(source_) || isStream(source_)) {
      // The probe reconnects itself, so that a lost stream is an outage and no reconnect
      // outlasts the probe.
      o.maxReconnects = 0;
      *reopen = [o](std::chrono::milliseconds left) {
        hw::OpenCvSourceOptions again = o;
        again.openTimeout = std::clamp(left, std::chrono::milliseconds(100), o.openTimeout);
        return hw::openOpenCvSource(again);
      };
      return hw::openOpenCvSource(o);
    }
    checkInput(source_.find("://") == std::string::npos,
               "unknown source kind " + source_ + " (want sim, a USB index, a video file, an image folder, "
               "rtsp://, http:// or https://)");
    std::error_code ec;
    if (fs::is_directory(source_, ec)) return hw::openFolderSource(source_, folderFps_, false);
    checkInput(fs::is_regular_file(source_, ec), "no such video file or image folder: " + source_);
    return hw::openOpenCvSource(o);
  }

  CLI::App* probe_ = nullptr;
  std::string source_, scene_ = "station";
  int seconds_ = 10, openTimeoutMs_ = 5000, minGapMs_ = 1000;
  double folderFps_ = 15.0;
  long long seed_ = 1;
  bool json_ = false;
};

std::unique_ptr<Command> makeCamerasCommand() { return std::make_unique<CamerasCommand>(); }
const CommandRegistration kRegistered(makeCamerasCommand);

}  // namespace
}  // namespace vigil::cli
