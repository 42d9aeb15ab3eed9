#include "cli_rig.h"

#include <filesystem>

#include "option_parsers.h"
#include "vigil/core/error.h"
#include "vigil/hw/camera_sources.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/usb/usb_relay_lights.h"

namespace vigil::cli {

void addRigOptions(CLI::App& app, RigArgs& a) {
  app.add_option("--source", a.source, "sim, a video file, an image folder, a URL or a camera index")->required();
  app.add_option("--lights", a.lights, "Number of lights in the sequence (default 2)");
  app.add_option("--serial", a.serial, "Relay board serial (real cameras)");
  app.add_option("--scene", a.scene, "Simulated scene for --source sim (default station)");
  app.add_option("--seed", a.seed, "Simulated station seed (default 1)");
  app.add_option("--delay", a.delayFrames,
                 "--source sim: hand frames over this many frames late, 0..60 (default 0)");
  app.add_option("--buffer", a.buffer,
                 "--source sim: queue up to this many undelivered frames, as a stream, 0..600 (default 0)");
  app.add_option("--fps", a.fps, "--source sim: frame rate (default 15)");
}

void addCheckOptions(CLI::App& app, RigArgs& a, const char* minRiseHelp) {
  app.add_option("--roi", a.roi, "Region x,y,w,h where the lights must show (default: the whole frame)");
  app.add_option("--min-rise", a.minRise, minRiseHelp);
}

cv::Rect checkRegion(const RigArgs& a) {
  if (a.roi.empty()) return {};
  const cv::Rect r = parseRoi(a.roi);
  checkInput(r.width > 0 && r.height > 0, "--roi \"" + a.roi + "\" needs a positive width and height");
  return r;
}

CliRig openCliRig(const RigArgs& a) {
  checkInput(a.lights >= 1 && a.lights <= 8, "--lights must lie in 1..8");
  checkInput(a.seed >= 0 && a.seed <= 4294967295LL, "seed must lie in 0..4294967295");
  checkInput(a.fps > 0.0 && a.fps <= 120.0, "--fps must lie in (0, 120]");
  const bool sim = a.source == "sim";
  checkInput(sim || (a.delayFrames == 0 && a.buffer == 0), "--delay and --buffer are for --source sim");
  CliRig rig;
  if (sim) {
    hw::SimStationOptions o;
    o.scene.kind = sim::sceneKindFromString(a.scene);
    o.scene.seed = static_cast<std::uint32_t>(a.seed);
    o.scene.lightCount = std::max(2, a.lights);
    o.fps = a.fps;
    o.deliveryDelayFrames = a.delayFrames;
    o.streamBuffer = a.buffer;
    rig.station = std::make_shared<hw::SimStation>(o);
    rig.camera = std::make_unique<hw::SimCamera>(rig.station);
    rig.lights = std::make_unique<hw::SimLights>(rig.station);
    return rig;
  }
  try {
    if (std::filesystem::is_directory(a.source)) {
      rig.camera = hw::openFolderSource(a.source);
    } else {
      hw::OpenCvSourceOptions o;
      o.spec = a.source;
      rig.camera = hw::openOpenCvSource(o);
    }
    std::optional<std::string> serial;
    if (!a.serial.empty()) serial = a.serial;
    rig.lights = std::make_unique<hw::UsbRelayLights>(
        std::shared_ptr<hw::UsbTransport>(hw::makeLibusbTransport()), serial);
  } catch (const hw::DeviceError& e) {
    throw InputError(e.what());
  }
  return rig;
}

}  // namespace vigil::cli
