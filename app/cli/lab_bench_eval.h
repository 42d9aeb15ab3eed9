#pragma once
// classify-eval --bench lab: the analytic two-light bench of hw/sim/lab_cases.h scored like the
// simulated renders (shapes, knife/umbrella within 45° of vertical, wrong class at any angle),
// split by the steeper light's angle (under 45° / 45° and more).
#include <cstdint>
#include <string>

namespace vigil::cli {

struct LabBenchArgs {
  std::uint32_t seed = 1;
  int count = 40;                 // cases of each of the five classes
  std::string recipe = "issue";   // issue | varied
  std::string half = "held";      // tune | held
  int showFailures = 20;
  bool json = false;
  bool completeShadows = true;    // the solver's attached-shadow completion
};

// Prints the scores (text or JSON); returns the exit code. Throws InputError on bad values.
int runLabBench(const LabBenchArgs& args);

}  // namespace vigil::cli
