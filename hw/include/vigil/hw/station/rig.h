#pragma once
// A camera's rig, built from its entry in the station configuration: the frame source, the
// lights (switched through a watchdog, relays mapped to light numbers) and the geometry the
// photometric solve needs, all from what the technician commissioned. The simulated station
// is one kind of source among the others; its ground truth is reachable only through
// simulation(), for the demo script and the tests.

#include <opencv2/core.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vigil/core/light.h"
#include "vigil/hw/camera/camera_health.h"
#include "vigil/hw/frame_source.h"
#include "vigil/hw/light_controller.h"
#include "vigil/hw/station/station_config.h"

namespace vigil::hw {

class SimClock;
class SimStation;
class UsbTransport;

// Where the rig's devices come from; tests inject a fake USB transport here.
struct RigDevices {
  std::function<std::shared_ptr<UsbTransport>()> usb;  // empty: libusb
  // Simulated cameras at a fraction of their size (previews): 1 = full size.
  int simDownscale = 1;
  // False: the camera only (previews): the lights are left to the live rig.
  bool lights = true;
  // The simulated cameras' world time (null: the steady clock); tests step it.
  std::shared_ptr<const SimClock> simClock;
};

// Light k (1-based) of the rig is relay relays[k-1] of the board.
class RelayMappedLights : public LightController {
 public:
  RelayMappedLights(std::unique_ptr<LightController> board, std::vector<int> relays);
  std::string name() const override;
  int lightCount() const override { return static_cast<int>(relays_.size()); }
  void set(int light, bool on) override;
  void allOff() noexcept override;
  std::vector<bool> states() const override;

 private:
  std::unique_ptr<LightController> board_;
  std::vector<int> relays_;
};

class Rig {
 public:
  ~Rig();  // every light off
  const CameraConfig& config() const { return config_; }
  // The camera, watched: a lost or absent camera is reopened on its own, with its health
  // and its offline / online events.
  FrameSource& camera() { return *camera_; }
  CameraHealth health() const { return camera_->health(); }
  // Called on the grabbing thread (or the polling one) for each offline / online event.
  void setCameraEventListener(std::function<void(const CameraEvent&)> listener) {
    camera_->setEventListener(std::move(listener));
  }
  // Null when the camera has no lights.
  LightController* lights() { return lights_.get(); }
  // The lights as the photometric solve needs them: near lights at the commissioned
  // positions, aimed at the commissioned points.
  std::vector<LightSource> lightSources() const;
  // The simulated station behind a sim source (null otherwise): the demo finds its held
  // item with it, the tests score against its truth. The analysis never reads it.
  const SimStation* simulation() const { return simulation_.get(); }
  // A picture for a preview tile: a simulated camera renders this moment (without waiting for
  // its frame clock), another gives its next frame, waiting at most `timeout`; empty if none.
  cv::Mat previewFrame(std::chrono::milliseconds timeout);
  // Simulated cameras only, empty for the others: the yellow band's outline in the image (as
  // `vigil-cli zones init` paints it), and the held item's visible box now (the demo's
  // rectangle).
  std::vector<cv::Point2d> simulatedDangerBand() const;
  std::optional<cv::Rect> simulatedHeldItem() const;
  // A simulated camera's frame clock: its frames' exposures count from here.
  std::optional<Clock::time_point> simulatedClockStart() const;
  std::shared_ptr<SimStation> sharedSimulation() const { return simulation_; }

 private:
  friend std::unique_ptr<Rig> openRig(const CameraConfig&, const RigDevices&);
  Rig() = default;
  CameraConfig config_;
  std::shared_ptr<SimStation> simulation_;
  std::unique_ptr<MonitoredCamera> camera_;
  std::unique_ptr<LightController> board_;   // the device
  std::unique_ptr<LightController> lights_;  // the watchdog over it
};

class DepthSource;

// The camera's depth sensor (CameraConfig::depth), opened on its own: a simulated one on a
// simulated station of its own (the camera's scene, seed and mount). Throws InputError when
// the camera has none or its settings are bad (kind, folder, intrinsics). `simClock`: the
// simulated sensor's world time (null: the steady clock), as RigDevices::simClock.
std::unique_ptr<DepthSource> openCameraDepth(const CameraConfig& camera,
                                             std::shared_ptr<const SimClock> simClock = nullptr);

// The lights of a camera as the photometric solve needs them (near lights at the
// commissioned positions aimed at the commissioned points; distant ones by direction).
std::vector<LightSource> lightSourcesOf(const CameraConfig& camera);

// Opens the camera and its lights. Throws InputError for a configuration problem of this
// camera (StationConfig::cameraProblems) and DeviceError naming the camera when its lights
// cannot be opened (the relay board's serial not plugged in). A camera that cannot be opened
// (no such index, a URL that never answers) is not an error: the rig starts with it offline,
// says why in health().lastError, and keeps trying to reopen it.
std::unique_ptr<Rig> openRig(const CameraConfig& camera, const RigDevices& devices = {});

}  // namespace vigil::hw
