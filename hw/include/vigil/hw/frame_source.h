#pragma once
// A camera: anything that delivers timestamped frames (USB camera, stream, video file, image
// folder, the simulated station).

#include <opencv2/core.hpp>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace vigil::hw {

using Clock = std::chrono::steady_clock;

struct Frame {
  cv::Mat image;                 // 8-bit BGR
  Clock::time_point exposure;    // when the exposure started
  std::uint64_t sequence = 0;    // increases by one per delivered frame
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // A name for people: "simulated station", "rtsp://…", "/dev/video0".
  virtual std::string name() const = 0;
  // Nominal frame rate (frames per second).
  virtual double nominalFps() const = 0;
  // Waits for the next frame for at most `timeout`; empty on time-out. Throws DeviceError
  // when the source failed (stream lost, file ended).
  virtual std::optional<Frame> grab(std::chrono::milliseconds timeout) = 0;

  // The first frame whose exposure started at or after `notBefore`, waiting at most
  // `timeout`; older (stale) frames are discarded and counted in *discarded. Sources that
  // know their frame clock override it to skip stale frames without delivering them.
  virtual std::optional<Frame> grabExposedAfter(Clock::time_point notBefore,
                                                std::chrono::milliseconds timeout,
                                                int* discarded);
};

}  // namespace vigil::hw
