#pragma once
// The capture sequence of the photometric rig (SPEC.md "Hardware"):
//   all lights off → ambient frame → light 1 on, settle, grab, off → light 2 on, settle,
//   grab, off (→ more lights).
// Every switch is checked against the state read back; a frame is used only if its
// exposure started at least `settle` after the last switch (stale frames are discarded).
// Each light frame must show its light: its brightness rise over ambient in the region must
// reach minRise, and switching light k − 1 off waits for a dark frame that shows it gone (a frame
// delivered late shows the old state; without the dark frame a late frame of light 2 could
// pass on light 1's rise). On any failure every light ends off and a CaptureError says what
// went wrong: a bad sequence never yields frames.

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
  // The frame check: where to look (empty: the whole frame; clipped to it) and the least
  // rise, in grey levels, that counts as the light seen (0: no check, no dark frames). The
  // test sequence (timing_calibration.h) measures each light's rise to set it.
  cv::Rect region;
  double minRise = 3.0;
  void check(const LightController& controller) const;  // throws InputError
};

// NotSeen: a light frame did not show its light (or a dark frame still showed the last one).
enum class CaptureFailure { Timeout, Unplugged, WrongState, Device, Cancelled, NotSeen };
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
  std::vector<double> rises;   // per light: its frame's rise over ambient in the region
  std::vector<CaptureStep> steps;
  double totalMs = 0;
};

// Runs `work` (anything that switches the rig's lights) and leaves every light off, whether it
// returns or throws; device failures come out as CaptureError (Unplugged, Device).
template <typename Work>
auto withLightsOffAfter(LightController& lights, Work&& work) -> decltype(work()) {
  try {
    auto result = work();
    lights.allOff();
    return result;
  } catch (const CaptureError&) {
    lights.allOff();
    throw;
  } catch (const DeviceUnplugged& e) {
    lights.allOff();
    throw CaptureError(CaptureFailure::Unplugged, e.what());
  } catch (const DeviceError& e) {
    lights.allOff();
    throw CaptureError(CaptureFailure::Device, e.what());
  } catch (...) {
    lights.allOff();
    throw;
  }
}

// Runs the sequence. Throws CaptureError (all lights off by then) or InputError for bad
// options; Progress cancellation ends the sequence with CaptureFailure::Cancelled.
CaptureResult runCaptureSequence(FrameSource& camera, LightController& lights,
                                 const CaptureOptions& options,
                                 Progress& progress = Progress::none());

}  // namespace vigil::hw
