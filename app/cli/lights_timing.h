#pragma once
// vigil-cli lights timing and lights test: Calibrate timing and the Test sequence of
// commissioning (hw/capture/timing_calibration.h) on a camera and its lights.
#include <CLI/CLI.hpp>
#include <string>

#include "cli_rig.h"

namespace vigil::cli {

struct TimingArgs {
  RigArgs rig;
  int repeats = 3, maxDelayMs = 2000;
  double marginFrames = 0.5;
  bool json = false;
};

struct TestArgs {
  RigArgs rig;
  int settleMs = 100, timeoutMs = 2000;
  std::string out;
  bool json = false;
};

void defineTiming(CLI::App& app, TimingArgs& args);
void defineTest(CLI::App& app, TestArgs& args);
int runTiming(const TimingArgs& args);
int runTest(const TestArgs& args);

}  // namespace vigil::cli
