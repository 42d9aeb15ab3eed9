#include "vigil/hw/frame_source.h"

namespace vigil::hw {

std::optional<Frame> FrameSource::grabExposedAfter(Clock::time_point notBefore,
                                                   std::chrono::milliseconds timeout,
                                                   int* discarded) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    std::optional<Frame> frame = grab(left);
    if (!frame) continue;
    if (frame->exposure >= notBefore) return frame;
    if (discarded) ++*discarded;
  }
}

}  // namespace vigil::hw
