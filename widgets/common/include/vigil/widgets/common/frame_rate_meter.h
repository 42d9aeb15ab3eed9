#pragma once
// The measured frame rate shown next to the picture: frames per second over a sliding
// window of recent frame times. A display helper (no Qt, no clock of its own: the caller
// passes the frame times, so tests are exact).

#include <chrono>
#include <cstddef>
#include <deque>

namespace vigil::widgets {

class FrameRateMeter {
 public:
  using Clock = std::chrono::steady_clock;

  // `window`: how far back frames count. At least two frames are needed for a rate.
  explicit FrameRateMeter(std::chrono::milliseconds window = std::chrono::milliseconds(2000))
      : window_(window) {}

  // Records a frame exposed or delivered at `t` (non-decreasing times).
  void addFrame(Clock::time_point t);
  // Frames per second over the window: (n − 1) / (newest − oldest); 0 with fewer than two
  // frames or no elapsed time.
  double fps() const;
  void reset() { times_.clear(); }
  std::size_t frameCount() const { return times_.size(); }

 private:
  std::chrono::milliseconds window_;
  std::deque<Clock::time_point> times_;
};

}  // namespace vigil::widgets
