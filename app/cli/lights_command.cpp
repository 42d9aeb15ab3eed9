// vigil-cli lights list|on N|off N|all-off [--serial S]: the USB relay boards; lights
// timing|test --source SPEC: commissioning a camera with its lights (lights_timing.cpp).
#include "command.h"
#include "lights_timing.h"
#include "vigil/core/error.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/usb/usb_relay_lights.h"

namespace vigil::cli {
namespace {

class LightsCommand : public Command {
 public:
  const char* name() const override { return "lights"; }
  const char* description() const override {
    return "The lights: relay boards (list, on N, off N, all-off), capture timing and the test sequence";
  }
  void define(CLI::App& app) override {
    app.require_subcommand(1);
    list_ = app.add_subcommand("list", "List the relay boards, their serials and relay states");
    list_->add_flag("--json", json_, "Print JSON");
    on_ = app.add_subcommand("on", "Switch relay N on");
    off_ = app.add_subcommand("off", "Switch relay N off");
    allOff_ = app.add_subcommand("all-off", "Switch every relay off");
    timing_ = app.add_subcommand("timing", "Calibrate timing: switch each light several times, find the "
                                           "first frame showing it, set the settle time");
    test_ = app.add_subcommand("test", "Test sequence: ambient and one frame per light, each light's rise in the "
                                       "region and the margin for the frame check");
    defineTiming(*timing_, timingArgs_);
    defineTest(*test_, testArgs_);
    for (CLI::App* sub : {on_, off_}) {
      sub->add_option("N", relay_, "Relay number (1-based)")->required();
    }
    for (CLI::App* sub : {on_, off_, allOff_}) {
      sub->add_option("--serial", serial_, "The board's serial (needed with several boards)");
      sub->add_flag("--json", json_, "Print JSON");
    }
  }
  int run() override {
    if (timing_->parsed()) return runTiming(timingArgs_);
    if (test_->parsed()) return runTest(testArgs_);
    std::shared_ptr<hw::UsbTransport> transport;
    try {
      transport = hw::makeLibusbTransport();
    } catch (const hw::DeviceError& e) {
      if (!list_->parsed()) throw InputError(std::string("no relay board found: ") + e.what());
      std::cout << "no relay board found (" << e.what() << ")" << std::endl;  // not an error
      return 0;
    }
    if (list_->parsed()) return list(*transport);
    std::optional<std::string> serial;
    if (!serial_.empty()) serial = serial_;
    std::unique_ptr<hw::UsbRelayLights> lights;
    try {
      lights = std::make_unique<hw::UsbRelayLights>(transport, serial);
    } catch (const hw::DeviceError& e) {
      throw InputError(e.what());  // no board / wrong serial: the user's to fix
    }
    if (allOff_->parsed()) {
      lights->allOff();
    } else {
      lights->set(relay_, on_->parsed());
    }
    const std::vector<bool> states = lights->states();
    if (json_) {
      printJson({{"board", lights->name()}, {"states", states}});
    } else {
      std::cout << lights->name() << ":";
      for (size_t k = 0; k < states.size(); ++k) std::cout << " " << k + 1 << (states[k] ? "=on" : "=off");
      std::cout << std::endl;
    }
    return 0;
  }

 private:
  int list(hw::UsbTransport& transport) {
    std::vector<std::string> problems;
    const auto boards = hw::listRelayBoards(transport, &problems);
    if (json_) {
      nlohmann::json out = {{"boards", nlohmann::json::array()}, {"problems", problems}};
      for (const auto& b : boards)
        out["boards"].push_back({{"serial", b.serial}, {"location", b.location}, {"relays", b.relays},
                                 {"states", b.states}});
      printJson(out);
      return 0;
    }
    if (boards.empty()) std::cout << "no relay board found" << std::endl;
    for (const auto& b : boards) {
      std::cout << b.serial << " at " << b.location << ", " << b.relays << " relays:";
      for (size_t k = 0; k < b.states.size(); ++k) std::cout << " " << k + 1 << (b.states[k] ? "=on" : "=off");
      std::cout << std::endl;
    }
    for (const auto& p : problems) std::cout << "problem: " << p << std::endl;
    return 0;
  }

  CLI::App* list_ = nullptr;
  CLI::App* on_ = nullptr;
  CLI::App* off_ = nullptr;
  CLI::App* allOff_ = nullptr;
  CLI::App* timing_ = nullptr;
  CLI::App* test_ = nullptr;
  TimingArgs timingArgs_;
  TestArgs testArgs_;
  int relay_ = 0;
  std::string serial_;
  bool json_ = false;
};

std::unique_ptr<Command> makeLightsCommand() { return std::make_unique<LightsCommand>(); }
const CommandRegistration kRegistered(makeLightsCommand);

}  // namespace
}  // namespace vigil::cli
