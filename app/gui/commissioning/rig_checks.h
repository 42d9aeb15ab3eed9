#pragma once
// The checks the Camera & lights tab runs off the GUI thread, on the devices the camera's
// configuration names (plain C++ over hw/, no widgets): the source alone for a few seconds
// (hw::CameraProbe), the relay boards attached, one relay switched on and off, and the
// capture sequence on the opened rig with each light's brightness rise in a region. Each
// returns its error as one line instead of throwing, so a worker can hand it back.

#include "vigil/hw/camera/camera_probe.h"
#include "vigil/hw/capture/capture_sequence.h"
#include "vigil/hw/capture/timing_calibration.h"
#include "vigil/hw/station/rig.h"
#include "vigil/hw/usb/relay_board.h"
#include "vigil/photometric/light_rise.h"

#include <opencv2/core.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vigil::gui {

using UsbFactory = std::function<std::shared_ptr<hw::UsbTransport>()>;

struct SourceTest {
  std::string error;  // empty: the source answered
  hw::CameraProbeResult probe;
  cv::Mat lastFrame;
};
// Opens only the camera of `camera` (no lights) and probes it for `duration`.
SourceTest testSource(const hw::CameraConfig& camera, std::chrono::milliseconds duration);

struct RelayScan {
  std::string error;  // the USB stack could not start
  std::vector<hw::RelayBoardSummary> boards;
  std::vector<std::string> problems;  // boards seen but not opened (permissions)
};
RelayScan scanRelayBoards(const UsbFactory& usb);

// Switches relay `relay` of board `serial` on for `on`, then off (every relay of the board
// ends off). Empty on success, else the reason.
std::string pulseRelay(const UsbFactory& usb, const std::string& serial, int relay, std::chrono::milliseconds on);

struct SequenceTest {
  std::string error;  // empty: the sequence ran (every light ends off either way)
  cv::Mat ambient;
  std::vector<cv::Mat> lit;
  std::vector<LightRise> rises;
  cv::Rect region;
  std::vector<hw::CaptureStep> steps;
  double totalMs = 0;
};
// Opens the rig of `camera`, runs the capture sequence with its settle time and measures
// each light's rise over ambient in `region` (empty: the picture's central half).
SequenceTest runTestSequence(const hw::CameraConfig& camera, const hw::RigDevices& devices,
                             const std::optional<cv::Rect>& region);

struct TimingTest {
  std::string error;  // empty: calibrated (every light ends off either way)
  hw::TimingCalibration timing;
};
// Opens the rig of `camera` and runs Calibrate timing (each light switched several times, the
// first frame that shows it found) in `region` (empty: the whole frame).
TimingTest runTimingCalibration(const hw::CameraConfig& camera, const hw::RigDevices& devices,
                                const std::optional<cv::Rect>& region);

}  // namespace vigil::gui
