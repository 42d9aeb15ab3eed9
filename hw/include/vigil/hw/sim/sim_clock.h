#pragma once
// The simulated world's time: how far the world (its walking people) has moved in a frame
// exposed at a given moment of the steady clock. The product follows the steady clock: a
// second of video is a second of the world. Tests step the world forward instead of waiting
// for it in real time (the walkers reach the yellow band at t = 22 s).

#include <mutex>
#include <vector>

#include "vigil/hw/frame_source.h"

namespace vigil::hw {

class SimClock {
 public:
  virtual ~SimClock() = default;
  // The world's time (s, >= 0) shown by a frame exposed at `exposure`, on a station whose
  // frame clock started at `start`. Thread-safe; non-decreasing in `exposure`.
  virtual double worldSeconds(Clock::time_point exposure, Clock::time_point start) const = 0;
};

// The product's clock: the steady time since the station's start.
class SteadySimClock : public SimClock {
 public:
  double worldSeconds(Clock::time_point exposure, Clock::time_point start) const override;
};

// For tests: the steady clock plus every step taken by the time of the exposure. The world
// keeps moving in real time (so the zone watch's background model sees people walk, as on a
// real platform) and jumps forward at each step; frames keep their real exposure times, so
// the frame clock, the lights and the capture sequence are unchanged. One clock may drive
// several stations (a station's cameras and previews): a step moves all of them.
class SteppedSimClock : public SimClock {
 public:
  // Moves the world forward by `seconds` for every frame exposed from now on. Throws
  // InputError unless 0 <= seconds <= 3600.
  void step(double seconds);
  // The steps taken so far, s.
  double stepped() const;
  double worldSeconds(Clock::time_point exposure, Clock::time_point start) const override;

 private:
  struct Step {
    Clock::time_point when;
    double total;  // s, this step and every one before it
  };
  mutable std::mutex mutex_;
  std::vector<Step> steps_;
};

}  // namespace vigil::hw
