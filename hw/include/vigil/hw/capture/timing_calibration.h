#pragma once
// Commissioning the capture timing of a camera and its lights (the technician's Calibrate
// timing and Test sequence). Real cameras and streams hand frames over late: a frame read
// just after a switch shows the old light state. Calibrate timing switches each light on
// and off several times, reading every frame, and counts the frames handed over after the
// switch that still show the old state: that is the delivery delay in frames, and the
// settle time of the capture sequence is derived from it with a margin. The test sequence
// runs the capture sequence without its frame check and reports each light's brightness
// rise over ambient in the region, from which the check's margin (CaptureOptions::minRise)
// is set. Both switch every light off on every way out. Qt-free.

#include <chrono>
#include <string>
#include <vector>

#include "vigil/core/progress.h"
#include "vigil/hw/capture/capture_sequence.h"

namespace vigil::hw {

struct TimingOptions {
  int lights = 2;                             // lights 1..lights
  int repeats = 3;                            // on/off switches per light
  std::chrono::milliseconds maxDelay{2000};   // longest a switch may take to show
  double marginFrames = 0.5;                  // settle = worst stale frame + this many periods
  cv::Rect region;                            // where to look (empty: the whole frame)
  double minRise = 3.0;                       // a light rising less is not seen at all
  void check(const LightController& controller) const;  // throws InputError
};

struct LightTiming {
  int light = 0;
  double rise = 0.0;              // steady rise over the dark frame in the region
  std::vector<int> framesToShow;  // per switch on: frames still dark after the switch
  std::vector<int> framesToHide;  // per switch off: frames still lit after the switch
  std::vector<double> msToShow;   // per switch on: switch to the first lit frame's stamp
};

struct TimingCalibration {
  int delayFrames = 0;          // the worst count over every light and switch
  bool consistent = true;       // every switch, on and off, gave that same count
  double framePeriodMs = 0.0;   // median interval between the frames read
  double staleMs = 0.0;         // the latest stamp, after its switch, of a stale frame
  std::chrono::milliseconds settle{0};  // what the capture sequence should wait
  std::vector<LightTiming> lights;
  double seconds = 0.0;         // how long the calibration took
};

// Throws CaptureError (lights off) when a light never shows within maxDelay, rises less
// than minRise, or the camera or the lights fail; InputError for bad options.
TimingCalibration calibrateTiming(FrameSource& camera, LightController& lights,
                                  const TimingOptions& options,
                                  Progress& progress = Progress::none());

struct TestSequenceResult {
  CaptureResult capture;      // ambient and one frame per light, rises filled in
  double weakestRise = 0.0;   // the least of capture.rises
  // Half the weakest light's rise: halfway between a stale frame (no rise) and a lit one.
  double suggestedMinRise = 0.0;
  // Empty when every light is seen; otherwise which light is too weak and what to do.
  std::string problem;
};

// The capture sequence with `options` (its settle and region) but no frame check.
TestSequenceResult runTestSequence(FrameSource& camera, LightController& lights,
                                   const CaptureOptions& options,
                                   Progress& progress = Progress::none());

}  // namespace vigil::hw
