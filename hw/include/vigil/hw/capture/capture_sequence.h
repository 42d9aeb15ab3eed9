#pragma once
// The capture sequence of the photometric rig (SPEC.md "Hardware"):
//   all lights off → ambient frame → light 1 on, settle, grab, off → light 2 on, settle,
//   grab, off (→ more lights).
// Every switch is checked against the state read back; a frame is used only if its
// exposure started at least `settle` after the last switch (stale frames are discarded).
// On any failure every light ends off and a CaptureError says what went wrong: a bad
// sequence never yields frames.

#include <opencv2/core.hpp>
#include <chrono>
#include <string>
#include <vector>

#include "vigil/core/progress.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/frame_source.h"
#include "vigil/hw/light_controller.h"

namespace vigil::hw {

struct CaptureOptions {
  int lights = 2;                                  // lights 1..lights, in turn
  std::chrono::milliseconds settle{100};           // after a switch, before a usable exposure
  std::chrono::milliseconds frameTimeout{2000};    // longest wait for a fresh frame
  int maxStaleFrames = 30;                         // discarded frames before giving up
  void check(const LightController& controller) const;  // throws InputError
};

enum class CaptureFailure { Timeout, Unplugged, WrongState, Device, Cancelled };
const char* toString(CaptureFailure failure);

class CaptureError : public DeviceError {
 public:
  CaptureError(CaptureFailure kind, const std::string& message)
      : DeviceError(message), kind_(kind) {}
  CaptureFailure kind() const { return kind_; }

 private:
  CaptureFailure kind_;
};

struct CaptureStep {
  std::string name;     // "all off", "grab ambient", "light 1 on", ...
  double startMs = 0;   // since the sequence started
  double endMs = 0;
  std::string detail;   // "frame 42, 2 stale discarded"
};

struct CaptureResult {
  cv::Mat ambient;             // BGR 8-bit
  std::vector<cv::Mat> lit;    // one per light
  std::vector<CaptureStep> steps;
  double totalMs = 0;
};

// Runs the sequence. Throws CaptureError (all lights off by then) or InputError for bad
// options; Progress cancellation ends the sequence with CaptureFailure::Cancelled.
CaptureResult runCaptureSequence(FrameSource& camera, LightController& lights,
                                 const CaptureOptions& options,
                                 Progress& progress = Progress::none());

}  // namespace vigil::hw
