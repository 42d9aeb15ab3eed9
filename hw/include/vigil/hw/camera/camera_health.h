#pragma once
// A camera's health, kept by a FrameSource wrapper that also brings a lost camera back:
// online or offline (and since when), frames per second, dropped frames, the age of the last
// frame, reconnections and the outages with their times. When the camera stops delivering
// for longer than the outage gap it goes offline (the outage starts at its last frame);
// when the source fails it is reopened with back-off; the first frame after that ends the
// outage. Every change is also an event (offline / online with its UTC time) for the
// incident store's camera events. health() may be polled from any thread (the GUI's table);
// grab() runs on the camera's thread. Qt-free.

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "vigil/hw/frame_source.h"

namespace vigil::hw {

using WallClock = std::chrono::system_clock;

struct HealthOutage {
  WallClock::time_point start;              // the last frame before it
  std::optional<WallClock::time_point> end;  // the first frame after it; empty while out
};

struct CameraHealth {
  std::string camera;
  bool online = false;                       // false until the first frame
  std::optional<WallClock::time_point> offlineSince;
  double fps = 0.0;                          // frames over the last fpsWindow
  std::uint64_t frames = 0;
  // Frames the source reports skipping (gaps in its sequence numbers). Sources that number
  // every frame they deliver (OpenCV, the simulator) report none; frames lost on the way
  // show as a lower fps.
  std::uint64_t dropped = 0;
  double lastFrameAgeMs = -1.0;              // -1: no frame yet
  int reconnects = 0;                        // times the source was reopened and delivered
  std::vector<HealthOutage> outages;         // the latest maxOutages, oldest first
  std::string lastError;                     // why the source last failed; empty if never
};

struct CameraEvent {
  enum class Kind { Offline, Online } kind;
  std::string camera;
  WallClock::time_point atUtc;  // offline: the last frame; online: the first frame back
  std::string detail;           // "no frame for 1.2 s", "stream lost: ...", "back after 3.4 s"
};
const char* toString(CameraEvent::Kind kind);  // "offline", "online"

struct CameraHealthOptions {
  std::chrono::milliseconds minGap{1000};     // offline after max(minGap, gapFrames periods)
  double gapFrames = 3.0;
  std::chrono::milliseconds fpsWindow{5000};
  std::chrono::milliseconds firstBackoff{200};  // reopening: 200 ms, doubling up to maxBackoff
  std::chrono::milliseconds maxBackoff{2000};
  int maxOutages = 50;
};

// Opens the camera again (throws DeviceError while it cannot).
using CameraOpener = std::function<std::unique_ptr<FrameSource>()>;

class MonitoredCamera : public FrameSource {
 public:
  // `source` may be null (the camera was absent at start: it is reopened like a lost one).
  MonitoredCamera(std::string name, std::unique_ptr<FrameSource> source, CameraOpener reopen,
                  CameraHealthOptions options = {});

  std::string name() const override { return name_; }
  double nominalFps() const override;
  // Never throws for a lost source: it returns nothing while the camera is out and tries to
  // reopen it; frames flow again once it is back.
  std::optional<Frame> grab(std::chrono::milliseconds timeout) override;
  std::optional<Frame> grabExposedAfter(Clock::time_point notBefore, std::chrono::milliseconds timeout,
                                        int* discarded) override;

  CameraHealth health() const;
  // Called on the grabbing thread (or the polling one, for an outage noticed by health()).
  void setEventListener(std::function<void(const CameraEvent&)> listener);

 private:
  std::optional<Frame> guarded(const std::function<std::optional<Frame>(FrameSource&)>& read,
                               std::chrono::milliseconds timeout);
  void noteGap(Clock::time_point now, std::vector<CameraEvent>& events) const;  // mutex held
  void emitAll(const std::vector<CameraEvent>& events) const;
  WallClock::time_point wall(Clock::time_point t) const;
  Clock::duration gap() const;

  const std::string name_;
  const CameraOpener reopen_;
  const CameraHealthOptions options_;
  const Clock::time_point steadyStart_ = Clock::now();
  const WallClock::time_point wallStart_ = WallClock::now();
  std::unique_ptr<FrameSource> source_;  // the camera thread's
  double fps_ = 15.0;
  Clock::time_point nextReopen_{};
  std::chrono::milliseconds backoff_;
  bool reopened_ = false;

  mutable std::mutex mutex_;
  std::function<void(const CameraEvent&)> listener_;
  mutable CameraHealth health_;  // health() notices outages too
  Clock::time_point lastFrame_{};
  std::uint64_t lastSequence_ = 0;
  mutable std::deque<Clock::time_point> recent_;  // frame times within fpsWindow
};

}  // namespace vigil::hw
