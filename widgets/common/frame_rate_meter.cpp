#include "vigil/widgets/common/frame_rate_meter.h"

namespace vigil::widgets {

void FrameRateMeter::addFrame(Clock::time_point t) {
  times_.push_back(t);
  while (times_.size() > 2 && t - times_.front() > window_) times_.pop_front();
}

double FrameRateMeter::fps() const {
  if (times_.size() < 2) return 0.0;
  const double seconds = std::chrono::duration<double>(times_.back() - times_.front()).count();
  if (seconds <= 0.0) return 0.0;
  return static_cast<double>(times_.size() - 1) / seconds;
}

}  // namespace vigil::widgets
