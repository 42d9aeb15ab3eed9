#include "rig_checks.h"

#include "vigil/core/error.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/usb/usb_relay_lights.h"

#include <thread>

namespace vigil::gui {

namespace {

// The rig's camera as a source of its own, for the probe, keeping the last frame to show.
class RigCamera : public hw::FrameSource {
 public:
  explicit RigCamera(std::unique_ptr<hw::Rig> rig, cv::Mat* last) : rig_(std::move(rig)), last_(last) {}
  std::string name() const override { return rig_->camera().name(); }
  double nominalFps() const override { return rig_->camera().nominalFps(); }
  std::optional<hw::Frame> grab(std::chrono::milliseconds timeout) override {
    std::optional<hw::Frame> f = rig_->camera().grab(timeout);
    if (f) *last_ = f->image;
    return f;
  }

 private:
  std::unique_ptr<hw::Rig> rig_;
  cv::Mat* last_;
};

}  // namespace

SourceTest testSource(const hw::CameraConfig& camera, std::chrono::milliseconds duration) {
  SourceTest out;
  hw::CameraConfig alone = camera;
  alone.lights = hw::LightsConfig{hw::LightsKind::None, {}, {}};  // the camera only
  try {
    hw::CameraProbeOptions o;
    o.duration = duration;
    o.minGap = std::chrono::milliseconds(500);
    out.probe = hw::CameraProbe(o).run(std::make_unique<RigCamera>(hw::openRig(alone), &out.lastFrame));
    out.lastFrame = out.lastFrame.clone();
    if (out.probe.frames == 0) out.error = "the source delivered no frame in " + std::to_string(duration.count()) + " ms";
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

RelayScan scanRelayBoards(const UsbFactory& usb) {
  RelayScan out;
  try {
    std::shared_ptr<hw::UsbTransport> transport = usb ? usb() : std::shared_ptr<hw::UsbTransport>(hw::makeLibusbTransport());
    out.boards = hw::listRelayBoards(*transport, &out.problems);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

std::string pulseRelay(const UsbFactory& usb, const std::string& serial, int relay, std::chrono::milliseconds on) {
  try {
    std::shared_ptr<hw::UsbTransport> transport = usb ? usb() : std::shared_ptr<hw::UsbTransport>(hw::makeLibusbTransport());
    hw::UsbRelayLights board(transport, serial.empty() ? std::nullopt : std::optional<std::string>(serial));
    checkInput(relay >= 1 && relay <= board.lightCount(),
               "relay " + std::to_string(relay) + " is not on the board (1.." + std::to_string(board.lightCount()) + ")");
    board.set(relay, true);
    std::this_thread::sleep_for(on);
    board.set(relay, false);
    return {};  // the board's destructor switches everything off in any case
  } catch (const std::exception& e) {
    return e.what();
  }
}

SequenceTest runTestSequence(const hw::CameraConfig& camera, const hw::RigDevices& devices,
                             const std::optional<cv::Rect>& region) {
  SequenceTest out;
  try {
    std::unique_ptr<hw::Rig> rig = hw::openRig(camera, devices);
    if (!rig->lights()) throw InputError("camera \"" + camera.name + "\" has no lights to test");
    hw::CaptureOptions o;
    o.lights = rig->lights()->lightCount();
    o.settle = std::chrono::milliseconds(camera.settleMs);
    // Unchecked: the test is there to measure each light's rise, however weak.
    const hw::CaptureResult r = hw::runTestSequence(rig->camera(), *rig->lights(), o).capture;
    out.ambient = r.ambient;
    out.lit = r.lit;
    out.steps = r.steps;
    out.totalMs = r.totalMs;
    const cv::Size size = r.ambient.size();
    out.region = region && region->area() > 0
                     ? *region
                     : cv::Rect(size.width / 4, size.height / 4, size.width / 2, size.height / 2);
    out.rises = lightRises(out.ambient, out.lit, out.region);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

TimingTest runTimingCalibration(const hw::CameraConfig& camera, const hw::RigDevices& devices,
                                const std::optional<cv::Rect>& region) {
  TimingTest out;
  try {
    std::unique_ptr<hw::Rig> rig = hw::openRig(camera, devices);
    if (!rig->lights()) throw InputError("camera \"" + camera.name + "\" has no lights to time");
    hw::TimingOptions o;
    o.lights = rig->lights()->lightCount();
    if (region) o.region = *region;
    out.timing = hw::calibrateTiming(rig->camera(), *rig->lights(), o);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace vigil::gui
