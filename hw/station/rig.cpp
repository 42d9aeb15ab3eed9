#include "vigil/hw/station/rig.h"

#include <filesystem>

#include "vigil/core/error.h"
#include "vigil/hw/camera_sources.h"
#include "vigil/hw/capture/light_watchdog.h"
#include "vigil/hw/depth_source.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/hw/usb/usb_relay_lights.h"
#include "vigil/hw/usb/usb_transport.h"

namespace vigil::hw {
namespace {

SimStationOptions simOptions(const CameraConfig& c, int downscale, std::shared_ptr<const SimClock> clock) {
  SimStationOptions o;
  o.clock = std::move(clock);
  o.scene.kind = sim::sceneKindFromString(c.source.sim.scene);
  o.scene.seed = c.source.sim.seed;
  o.scene.width = std::max(64, c.source.sim.width / std::max(1, downscale));
  o.scene.height = std::max(48, c.source.sim.height / std::max(1, downscale));
  o.scene.lightCount = std::max(2, c.lightCount());
  o.fps = c.source.fps;
  o.cameraName = c.name;
  o.deliveryDelayFrames = c.source.sim.deliveryDelayFrames;
  o.depthMount = c.source.sim.depthMount;
  o.streamBuffer = c.source.sim.streamBufferFrames;
  return o;
}

std::unique_ptr<FrameSource> openSource(const CameraConfig& c) {
  switch (c.source.kind) {
    case SourceKind::Folder: return openFolderSource(c.source.location, c.source.fps, true);
    case SourceKind::Usb: {
      OpenCvSourceOptions o;
      o.spec = std::to_string(c.source.usbIndex);
      return openOpenCvSource(o);
    }
    case SourceKind::Url:
    case SourceKind::VideoFile: {
      OpenCvSourceOptions o;
      o.spec = c.source.location;
      o.realTime = c.source.kind == SourceKind::VideoFile;
      o.maxReconnects = 0;  // the watched camera reopens it, with back-off and its events
      return openOpenCvSource(o);
    }
    case SourceKind::Sim: break;
  }
  throw InputError("camera \"" + c.name + "\": no source");
}

}  // namespace

RelayMappedLights::RelayMappedLights(std::unique_ptr<LightController> board, std::vector<int> relays)
    : board_(std::move(board)), relays_(std::move(relays)) {
  for (int r : relays_)
    if (r < 1 || r > board_->lightCount())
      throw DeviceError(board_->name() + " has " + std::to_string(board_->lightCount()) + " relays; relay " +
                        std::to_string(r) + " is not one of them");
}

std::string RelayMappedLights::name() const { return board_->name(); }

void RelayMappedLights::set(int light, bool on) {
  checkInput(light >= 1 && light <= lightCount(),
             "light " + std::to_string(light) + " is not one of this rig's lights (1.." + std::to_string(lightCount()) + ")");
  board_->set(relays_[static_cast<std::size_t>(light - 1)], on);
}

void RelayMappedLights::allOff() noexcept { board_->allOff(); }

std::vector<bool> RelayMappedLights::states() const {
  const std::vector<bool> board = board_->states();
  std::vector<bool> out;
  for (int r : relays_)
    out.push_back(static_cast<std::size_t>(r - 1) < board.size() && board[static_cast<std::size_t>(r - 1)]);
  return out;
}

Rig::~Rig() {
  if (lights_) lights_->allOff();
  lights_.reset();
  if (board_) board_->allOff();
}

cv::Mat Rig::previewFrame(std::chrono::milliseconds timeout) {
  if (simulation_) {
    const Clock::time_point now = Clock::now();
    const auto slot = static_cast<std::uint64_t>(
        std::max(0.0, std::chrono::duration<double>(now - simulation_->start()).count() * simulation_->options().fps));
    return simulation_->render(now, simulation_->frameSeed(slot));
  }
  std::optional<Frame> frame = camera_->grab(timeout);
  return frame ? frame->image : cv::Mat();
}

std::optional<Clock::time_point> Rig::simulatedClockStart() const {
  if (!simulation_) return std::nullopt;
  return simulation_->start();
}

std::vector<cv::Point2d> Rig::simulatedDangerBand() const {
  std::vector<cv::Point2d> out;
  if (!simulation_) return out;
  for (const Eigen::Vector2d& p : sim::bandInImage(simulation_->world(), 0.0)) out.emplace_back(p.x(), p.y());
  return out;
}

std::optional<cv::Rect> Rig::simulatedHeldItem() const {
  if (!simulation_ || simulation_->world().items.empty()) return std::nullopt;
  const sim::GeometryBuffers buffers = simulation_->buffersAt(Clock::now());
  const cv::Rect r = sim::visibleBox(buffers.objectId, simulation_->world().items.front().objectId);
  if (r.empty()) return std::nullopt;
  return r;
}

std::unique_ptr<DepthSource> openCameraDepth(const CameraConfig& camera, std::shared_ptr<const SimClock> simClock) {
  checkInput(camera.depth.has_value(), "camera \"" + camera.name + "\" has no depth sensor in the station file");
  const DepthConfig& d = *camera.depth;
  DepthSourceSpec spec;
  spec.kind = d.kind;
  spec.path = d.path;
  spec.fps = d.fps;
  spec.loop = d.loop;
  if (d.intrinsics) {
    const auto& k = *d.intrinsics;
    spec.intrinsics = DepthIntrinsicsPx{k[0], k[1], k[2], k[3], static_cast<int>(k[4]), static_cast<int>(k[5])};
  }
  if (d.rotation || d.translation) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (d.rotation) pose.linear() = *d.rotation;
    if (d.translation) pose.translation() = *d.translation;
    spec.colourFromDepth = pose;
  }
  if (d.kind == "sim") {
    checkInput(camera.source.kind == SourceKind::Sim && camera.source.sim.depthMount,
               "camera \"" + camera.name + "\": a simulated depth sensor needs a simulated camera hung for it (depth_mount)");
    spec.station = std::make_shared<SimStation>(simOptions(camera, 1, std::move(simClock)));
  }
  return openDepthSource(spec);
}

std::vector<LightSource> Rig::lightSources() const { return lightSourcesOf(config_); }

std::vector<LightSource> lightSourcesOf(const CameraConfig& camera) {
  std::vector<LightSource> out;
  for (const auto& p : camera.placements)
    out.push_back(p.distant ? LightSource::distant(p.position - p.aim, p.intensity)
                            : LightSource::near(p.position, p.aim, p.intensity));
  return out;
}

std::unique_ptr<Rig> openRig(const CameraConfig& camera, const RigDevices& devices) {
  StationConfig alone;
  alone.cameras.push_back(camera);
  const std::vector<std::string> problems = alone.cameraProblems(0);
  if (!problems.empty()) throw InputError(problems.front());
  const bool simSource = camera.source.kind == SourceKind::Sim;
  if (simSource != (camera.lights.kind == LightsKind::Sim) && camera.lights.kind != LightsKind::None)
    throw InputError("camera \"" + camera.name + "\": simulated lights go with a simulated camera only");

  std::unique_ptr<Rig> rig(new Rig());
  rig->config_ = camera;
  try {
    if (simSource) {
      rig->simulation_ = std::make_shared<SimStation>(simOptions(camera, devices.simDownscale, devices.simClock));
      rig->camera_ = std::make_unique<MonitoredCamera>(camera.name, std::make_unique<SimCamera>(rig->simulation_),
                                                       nullptr);
      if (camera.lights.kind == LightsKind::Sim && devices.lights) rig->board_ = std::make_unique<SimLights>(rig->simulation_);
    } else {
      // Absent now is not an error: the watched camera reopens it until it answers.
      std::unique_ptr<FrameSource> source;
      try {
        source = openSource(camera);
      } catch (const DeviceError&) {
        // Reopened by the watched camera; health() says why it is out meanwhile.
      }
      rig->camera_ = std::make_unique<MonitoredCamera>(camera.name, std::move(source),
                                                       [camera] { return openSource(camera); });
      if (camera.lights.kind == LightsKind::Dcttech && devices.lights) {
        std::shared_ptr<UsbTransport> usb = devices.usb ? devices.usb() : std::shared_ptr<UsbTransport>(makeLibusbTransport());
        std::optional<std::string> serial;
        if (!camera.lights.serial.empty()) serial = camera.lights.serial;
        rig->board_ = std::make_unique<RelayMappedLights>(std::make_unique<UsbRelayLights>(usb, serial),
                                                          camera.lights.relays);
      }
    }
  } catch (const DeviceError& e) {
    throw DeviceError("camera \"" + camera.name + "\": " + e.what());
  }
  if (rig->board_) {
    rig->board_->allOff();
    rig->lights_ = std::make_unique<LightWatchdog>(*rig->board_, std::chrono::milliseconds(camera.watchdogMs));
  }
  return rig;
}

}  // namespace vigil::hw
