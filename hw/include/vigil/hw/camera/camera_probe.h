#pragma once
// The technician's check of a camera with no lights: for a while, count the frames the
// source delivers, their rate and size, and the outages (gaps with no frame). Qt-free.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vigil/hw/frame_source.h"

namespace vigil::hw {

struct CameraProbeOptions {
  std::chrono::milliseconds duration{10000};
  // A gap with no frame longer than max(minGap, gapFrames frame intervals) is an outage.
  std::chrono::milliseconds minGap{1000};
  double gapFrames = 3.0;
  // Longest single wait for a frame, so outages are noticed while they last.
  std::chrono::milliseconds poll{200};
  // Pause between attempts to reopen a source that failed.
  std::chrono::milliseconds reopenBackoff{500};
  // Injectable for tests; the probe's times come from these.
  std::function<Clock::time_point()> now = [] { return Clock::now(); };
  std::function<void(std::chrono::milliseconds)> sleep;  // empty: std::this_thread::sleep_for
};

struct CameraOutage {
  std::chrono::system_clock::time_point start;  // the last frame before the gap
  std::optional<std::chrono::system_clock::time_point> end;  // the next frame; empty while out
};

struct CameraProbeResult {
  std::string source;
  std::uint64_t frames = 0;
  double fps = 0.0;  // frame intervals per second while the source delivered (outages left out)
  int width = 0, height = 0;  // of the last frame
  double seconds = 0.0;       // how long the probe ran
  std::vector<CameraOutage> outages;
  int reopened = 0;           // times the source was reopened after it failed
  std::string ended;          // why the probe stopped before its duration; empty if it did not
};

// Opens the source again after it failed (a stream lost for good), taking at most
// `timeLeft` (what is left of the probe); throws DeviceError when it cannot.
using SourceReopener = std::function<std::unique_ptr<FrameSource>(std::chrono::milliseconds timeLeft)>;

class CameraProbe {
 public:
  explicit CameraProbe(CameraProbeOptions options);
  // Probes `source` for the duration. A DeviceError from the source ends the probe (a file
  // or folder that ended), unless `reopen` is given: then the outage lasts until a reopened
  // source delivers again.
  CameraProbeResult run(std::unique_ptr<FrameSource> source, const SourceReopener& reopen = {});

  // The gap after which no frame counts as an outage, for a source of `fps`.
  Clock::duration outageGap(double fps) const;

 private:
  CameraProbeOptions options_;
};

// ISO 8601 UTC with milliseconds: 2026-12-20T01:02:03.456Z.
std::string toIso8601Utc(std::chrono::system_clock::time_point t);

}  // namespace vigil::hw
