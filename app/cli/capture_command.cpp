// vigil-cli capture: one ambient frame and one frame per light, through the capture
// sequence, from the simulated station or a real camera with USB relay lights.
#include <filesystem>

#include "command.h"
#include "vigil/core/error.h"
#include "vigil/core/output_folder.h"
#include "vigil/hw/camera_sources.h"
#include "vigil/hw/capture/capture_sequence.h"
#include "vigil/hw/capture/emergency_off.h"
#include "vigil/hw/capture/light_watchdog.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/hw/usb/usb_relay_lights.h"

namespace vigil::cli {
namespace {

class CaptureCommand : public Command {
 public:
  const char* name() const override { return "capture"; }
  const char* description() const override {
    return "Run the capture sequence (ambient, then each light) and save the frames";
  }
  void define(CLI::App& app) override {
    app.add_option("--source", source_, "sim, a video file, an image folder, a URL or a camera index")
        ->required();
    app.add_option("--lights", lights_, "Number of lights in the sequence (default 2)");
    app.add_option("--settle", settleMs_, "Settle time after each switch, ms (default 100)");
    app.add_option("--timeout", timeoutMs_, "Longest wait for a fresh frame, ms (default 2000)");
    app.add_option("--serial", serial_, "Relay board serial (real cameras)");
    app.add_option("--scene", scene_, "Simulated scene for --source sim (default station)");
    app.add_option("--seed", seed_, "Simulated station seed (default 1)");
    app.add_option("--out", out_, "Output folder")->required();
    app.add_flag("--json", json_, "Print the step log as JSON");
  }

  int run() override {
    checkInput(lights_ >= 1 && lights_ <= 8, "--lights must lie in 1..8");
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL, "seed must lie in 0..4294967295");
    std::unique_ptr<hw::FrameSource> camera;
    std::unique_ptr<hw::LightController> relays;
    std::shared_ptr<hw::SimStation> station;
    if (source_ == "sim") {
      hw::SimStationOptions o;
      o.scene.kind = sim::sceneKindFromString(scene_);
      o.scene.seed = static_cast<std::uint32_t>(seed_);
      o.scene.lightCount = std::max(2, lights_);
      station = std::make_shared<hw::SimStation>(o);
      camera = std::make_unique<hw::SimCamera>(station);
      relays = std::make_unique<hw::SimLights>(station);
    } else {
      try {
        if (std::filesystem::is_directory(source_)) {
          camera = hw::openFolderSource(source_);
        } else {
          hw::OpenCvSourceOptions o;
          o.spec = source_;
          camera = hw::openOpenCvSource(o);
        }
        std::optional<std::string> serial;
        if (!serial_.empty()) serial = serial_;
        relays = std::make_unique<hw::UsbRelayLights>(std::shared_ptr<hw::UsbTransport>(hw::makeLibusbTransport()), serial);
      } catch (const hw::DeviceError& e) {
        throw InputError(e.what());
      }
    }
    hw::LightWatchdog watchdog(*relays);
    hw::EmergencyOffGuard guard(watchdog);
    hw::CaptureOptions options;
    options.lights = lights_;
    options.settle = std::chrono::milliseconds(settleMs_);
    options.frameTimeout = std::chrono::milliseconds(timeoutMs_);
    hw::CaptureResult result;
    try {
      result = hw::runCaptureSequence(*camera, watchdog, options);
    } catch (const hw::CaptureError& e) {
      std::cerr << "vigil-cli: capture failed (" << hw::toString(e.kind()) << "): " << e.what()
                << "; all lights are off" << std::endl;
      return 1;
    }
    nlohmann::json log = {{"source", camera->name()}, {"lights", relays->name()},
                          {"settle_ms", settleMs_}, {"total_ms", result.totalMs}, {"steps", nlohmann::json::array()}};
    for (const auto& s : result.steps)
      log["steps"].push_back({{"step", s.name}, {"start_ms", s.startMs}, {"end_ms", s.endMs}, {"detail", s.detail}});
    OutputFolder out(out_);
    out.writeImage("ambient.png", result.ambient);
    for (size_t k = 0; k < result.lit.size(); ++k)
      out.writeImage("light" + std::to_string(k + 1) + ".png", result.lit[k]);
    out.writeText("capture.json", log.dump(2) + "\n");
    out.commit();
    if (json_) printJson(log);
    else std::cout << "captured " << result.lit.size() + 1 << " frames in " << result.totalMs << " ms into " << out_ << std::endl;
    return 0;
  }

 private:
  std::string source_, serial_, out_, scene_ = "station";
  int lights_ = 2, settleMs_ = 100, timeoutMs_ = 2000;
  long long seed_ = 1;
  bool json_ = false;
};

std::unique_ptr<Command> makeCaptureCommand() { return std::make_unique<CaptureCommand>(); }
const CommandRegistration kRegistered(makeCaptureCommand);

}  // namespace
}  // namespace vigil::cli
