#pragma once
// A camera and its lights for vigil-cli's capture, lights timing and lights test: the
// simulated station (optionally handing frames over late, as streams do) or a real camera
// with a USB relay board. The options are declared once so the commands agree.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "vigil/hw/frame_source.h"
#include "vigil/hw/light_controller.h"
#include "vigil/hw/sim/sim_station.h"

namespace vigil::cli {

struct RigArgs {
  std::string source, serial, scene = "station", roi;
  long long seed = 1;
  int lights = 2, delayFrames = 0, buffer = 0;
  double fps = 15.0, minRise = 3.0;
};

struct CliRig {
  std::shared_ptr<hw::SimStation> station;  // set for --source sim
  std::unique_ptr<hw::FrameSource> camera;
  std::unique_ptr<hw::LightController> lights;
};

// --source (required), --serial, --scene, --seed, --delay, --buffer, --fps.
void addRigOptions(CLI::App& app, RigArgs& args);
// --roi and --min-rise (the frame check).
void addCheckOptions(CLI::App& app, RigArgs& args, const char* minRiseHelp);

// Opens it; InputError (exit 2) for bad values and for devices that are absent.
CliRig openCliRig(const RigArgs& args);
// The --roi value (empty rectangle when none was given).
cv::Rect checkRegion(const RigArgs& args);

}  // namespace vigil::cli
