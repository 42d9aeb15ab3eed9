#pragma once
// The simulated station as a live device: a camera (SimCamera, a FrameSource) and its
// lights (SimLights, a LightController) sharing one world. Frames are rendered for their
// exposure time: people walk, and a frame shows the lights as they were when its exposure
// started, so a frame grabbed too soon after a switch shows the old state (as a real camera
// does). Static geometry is rendered once; each frame only re-casts the walking people.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "vigil/hw/frame_source.h"
#include "vigil/hw/light_controller.h"
#include "vigil/hw/sim/sim_clock.h"
#include "vigil/hw/sim/sim_scene.h"

namespace vigil::hw {

struct SimStationOptions {
  sim::SceneOptions scene;  // kind, seed, size, lights...
  double fps = 15.0;
  // The camera's name (FrameSource::name): the workstation keeps per-camera settings under it.
  std::string cameraName = "simulated station";
  // Delivery as real cameras and streams do it (0 and 0: an ideal camera, as before):
  // a frame exposed at slot k reaches the reader only at slot k + deliveryDelayFrames, and
  // with streamBuffer > 0 undelivered frames queue (up to that many, the oldest dropped) and
  // are read oldest first instead of the newest. Such a camera cannot know when a frame was
  // exposed: Frame::exposure is when it was handed over (as the OpenCV source stamps it).
  int deliveryDelayFrames = 0;  // 0..60
  int streamBuffer = 0;         // 0..600 frames
  // Station only: the camera hangs where a Kinect-class depth sensor beside it sees the
  // platform and the back wall within its 4 m (sim::mountForDepth), for a depth source.
  bool depthMount = false;
  // Where the walking people are in a frame exposed at a given time (null: the steady
  // clock); tests step the world forward with a SteppedSimClock.
  std::shared_ptr<const SimClock> clock;
  SimStationOptions() {
    scene.width = 640;
    scene.height = 480;
  }
};

class SimStation {
 public:
  explicit SimStation(const SimStationOptions& options);

  const sim::SimScene& world() const { return world_; }
  const SimStationOptions& options() const { return options_; }
  Clock::time_point start() const { return start_; }
  // The world's time (s since the start, on the station's SimClock) of a frame exposed at t.
  double worldSeconds(Clock::time_point t) const;

  // Light switching (thread-safe). Records the time of the switch.
  void setLight(int index0, bool on);
  std::vector<bool> lightsAt(Clock::time_point t) const;
  std::vector<bool> lightsNow() const;

  // The frame exposed at time t (thread-safe, deterministic in (seed, t, light states)).
  // For a future t it uses the lights as they are now; *lightsUsed tells which.
  cv::Mat render(Clock::time_point t, std::uint64_t noiseSeed,
                 std::vector<bool>* lightsUsed = nullptr) const;
  // The sensor-noise seed of frame slot `slot` (exposed at start() + slot / fps).
  std::uint64_t frameSeed(std::uint64_t slot) const;
  // Ground-truth buffers at t (people moved), for tests and the training mode.
  sim::GeometryBuffers buffersAt(Clock::time_point t) const;

 private:
  SimStationOptions options_;
  std::shared_ptr<const SimClock> clock_;
  sim::SimScene world_;
  sim::GeometryBuffers staticBuffers_;
  Clock::time_point start_;
  mutable std::mutex mutex_;
  mutable std::mutex workMutex_;
  mutable sim::GeometryBuffers work_;  // reused by render() from frame to frame
  struct Switch {
    Clock::time_point when;
    std::vector<bool> states;
  };
  std::vector<Switch> history_;  // light states from `when` on; the first entry: all off
};

// The station's camera: a global-shutter camera on a fixed frame clock (slot k is exposed
// at start + k/fps and delivered as soon as it is rendered, or later: deliveryDelayFrames,
// streamBuffer).
class SimCamera : public FrameSource {
 public:
  explicit SimCamera(std::shared_ptr<SimStation> station);
  std::string name() const override;
  double nominalFps() const override;
  std::optional<Frame> grab(std::chrono::milliseconds timeout) override;
  // Waits for the first slot at or after notBefore: stale slots are never rendered.
  std::optional<Frame> grabExposedAfter(Clock::time_point notBefore,
                                        std::chrono::milliseconds timeout,
                                        int* discarded) override;

 private:
  std::optional<Frame> deliver(std::uint64_t slot, std::chrono::milliseconds timeout);
  bool ideal() const;
  // The oldest slot a reader can get at `t` (queued or newest, delay included); may be
  // below lastIndex_ + 1 before the first frame arrived.
  std::uint64_t firstReadable(Clock::time_point t) const;
  Clock::time_point exposureOf(std::uint64_t slot) const;

  std::shared_ptr<SimStation> station_;
  std::uint64_t lastIndex_ = 0;  // frame slot of the last frame delivered
  std::uint64_t sequence_ = 0;
};

// The station's lights.
class SimLights : public LightController {
 public:
  explicit SimLights(std::shared_ptr<SimStation> station);
  std::string name() const override { return "simulated lights"; }
  int lightCount() const override;
  void set(int light, bool on) override;
  void allOff() noexcept override;
  std::vector<bool> states() const override;

 private:
  std::shared_ptr<SimStation> station_;
};

}  // namespace vigil::hw
