#include "vigil/hw/sim/sim_clock.h"

#include <algorithm>
#include <cmath>

#include "vigil/core/error.h"

namespace vigil::hw {
namespace {

double secondsSince(Clock::time_point start, Clock::time_point t) {
  return std::max(0.0, std::chrono::duration<double>(t - start).count());
}

}  // namespace

double SteadySimClock::worldSeconds(Clock::time_point exposure, Clock::time_point start) const {
  return secondsSince(start, exposure);
}

void SteppedSimClock::step(double seconds) {
  checkInput(std::isfinite(seconds) && seconds >= 0.0 && seconds <= 3600.0,
             "a step of the simulated clock must lie in [0, 3600] s, got " + std::to_string(seconds));
  std::lock_guard<std::mutex> lock(mutex_);
  const double before = steps_.empty() ? 0.0 : steps_.back().total;
  steps_.push_back({Clock::now(), before + seconds});
}

double SteppedSimClock::stepped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return steps_.empty() ? 0.0 : steps_.back().total;
}

double SteppedSimClock::worldSeconds(Clock::time_point exposure, Clock::time_point start) const {
  double offset = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // The last step taken by the exposure (steps are in time order).
    const auto after = std::upper_bound(steps_.begin(), steps_.end(), exposure,
                                        [](Clock::time_point t, const Step& s) { return t < s.when; });
    if (after != steps_.begin()) offset = std::prev(after)->total;
  }
  return secondsSince(start, exposure) + offset;
}

}  // namespace vigil::hw
