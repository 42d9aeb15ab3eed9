// vigil-cli capture: one ambient frame and one frame per light, through the capture
// sequence, from the simulated station or a real camera with USB relay lights.
#include "cli_rig.h"
#include "command.h"
#include "vigil/core/error.h"
#include "vigil/core/output_folder.h"
#include "vigil/hw/capture/capture_sequence.h"
#include "vigil/hw/capture/emergency_off.h"
#include "vigil/hw/capture/light_watchdog.h"

namespace vigil::cli {
namespace {

class CaptureCommand : public Command {
 public:
  const char* name() const override { return "capture"; }
  const char* description() const override {
    return "Run the capture sequence (ambient, then each light) and save the frames";
  }
  void define(CLI::App& app) override {
    addRigOptions(app, rig_);
    addCheckOptions(app, rig_,
                    "Least rise over ambient in --roi, grey levels, that shows a light (default 3; 0: no check; "
                    "`lights test` measures it)");
    app.add_option("--settle", settleMs_, "Settle time after each switch, ms (default 100; `lights timing` measures it)");
    app.add_option("--timeout", timeoutMs_, "Longest wait for a fresh frame, ms (default 2000)");
    app.add_option("--out", out_, "Output folder")->required();
    app.add_flag("--json", json_, "Print the step log as JSON");
  }

  int run() override {
    const cv::Rect region = checkRegion(rig_);
    CliRig rig = openCliRig(rig_);
    std::unique_ptr<hw::FrameSource>& camera = rig.camera;
    std::unique_ptr<hw::LightController>& relays = rig.lights;
    hw::LightWatchdog watchdog(*relays);
    hw::EmergencyOffGuard guard(watchdog);
    hw::CaptureOptions options;
    options.lights = rig_.lights;
    options.region = region;
    options.minRise = rig_.minRise;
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
                          {"settle_ms", settleMs_}, {"min_rise", rig_.minRise},
                          {"rises", result.rises}, {"total_ms", result.totalMs}, {"steps", nlohmann::json::array()}};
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
  RigArgs rig_;
  std::string out_;
  int settleMs_ = 100, timeoutMs_ = 2000;
  bool json_ = false;
};

std::unique_ptr<Command> makeCaptureCommand() { return std::make_unique<CaptureCommand>(); }
const CommandRegistration kRegistered(makeCaptureCommand);

}  // namespace
}  // namespace vigil::cli
