#include "vigil/hw/capture/timing_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vigil/core/error.h"
#include "vigil/hw/capture/frame_check.h"

namespace vigil::hw {
namespace {

using std::chrono::milliseconds;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Reads every frame the camera hands over (so that no queue builds up behind the reader) and
// keeps the intervals between their stamps.
class Reader {
 public:
  Reader(FrameSource& camera, Progress& progress) : camera_(camera), progress_(progress) {}

  Frame next(Clock::time_point deadline, const std::string& what) {
    while (true) {
      if (progress_.cancelled()) throw CaptureError(CaptureFailure::Cancelled, "timing calibration cancelled");
      const auto left = std::chrono::ceil<milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) throw CaptureError(CaptureFailure::Timeout, "no frame while " + what);
      std::optional<Frame> f = camera_.grab(std::min(left, milliseconds(500)));
      if (!f) continue;
      if (f->image.empty() || f->image.type() != CV_8UC3)
        throw CaptureError(CaptureFailure::Device, "the camera delivered an unusable frame while " + what);
      if (last_ != Clock::time_point{} && f->exposure > last_) intervals_.push_back(ms(f->exposure - last_));
      last_ = f->exposure;
      return *f;
    }
  }

  // The last frame handed over after `span` of reading.
  Frame settle(milliseconds span, const std::string& what) {
    const auto until = Clock::now() + span;
    Frame f = next(until + milliseconds(2000), what);
    while (Clock::now() < until) f = next(until + milliseconds(2000), what);
    return f;
  }

  double medianIntervalMs() {
    if (intervals_.empty()) return 0.0;
    std::vector<double> v = intervals_;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }

 private:
  FrameSource& camera_;
  Progress& progress_;
  Clock::time_point last_{};
  std::vector<double> intervals_;
};

struct Transition {
  int stale = 0;           // frames stamped after the switch still showing the old state
  double staleMs = -1.0;   // stamp of the last of them after the switch (-1: none)
  double firstMs = 0.0;    // stamp of the first frame showing the new state
};

class Calibrator {
 public:
  Calibrator(FrameSource& camera, LightController& lights, const TimingOptions& o, Progress& p)
      : lights_(lights), options_(o), progress_(p), reader_(camera, p) {}

  TimingCalibration run() {
    const auto start = Clock::now();
    TimingCalibration out;
    const int steps = options_.lights * (options_.repeats + 1) + 1;
    int done = 0;
    auto advance = [&](const std::string& what) {
      progress_.report(static_cast<double>(done++) / steps, what);
    };
    advance("all lights off: the dark frame");
    lights_.allOff();
    dark_ = reader_.settle(options_.maxDelay, "waiting for the dark frame").image;
    std::vector<int> counts;
    for (int k = 1; k <= options_.lights; ++k) {
      LightTiming t;
      t.light = k;
      const std::string name = "light " + std::to_string(k);
      advance(name + " on: its steady rise");
      lights_.set(k, true);
      t.rise = rise(reader_.settle(options_.maxDelay, "waiting for " + name).image);
      if (t.rise < options_.minRise)
        throw CaptureError(CaptureFailure::NotSeen,
                           name + " not seen: " + std::to_string(options_.maxDelay.count()) +
                               " ms after switching it on it is " + number(t.rise) +
                               " grey levels brighter than dark in the region, " + number(options_.minRise) +
                               " needed (aim it at the region, or is it slower than that?)");
      const double threshold = t.rise / 2.0;
      for (int r = 1; r <= options_.repeats; ++r) {
        advance(name + ", switch " + std::to_string(r) + " of " + std::to_string(options_.repeats));
        const Transition off = transition(k, false, threshold, name);
        const Transition on = transition(k, true, threshold, name);
        t.framesToHide.push_back(off.stale);
        t.framesToShow.push_back(on.stale);
        t.msToShow.push_back(on.firstMs);
        counts.push_back(off.stale);
        counts.push_back(on.stale);
        out.staleMs = std::max({out.staleMs, off.staleMs, on.staleMs});
      }
      transition(k, false, threshold, name);  // dark again before the next light
      out.lights.push_back(t);
    }
    lights_.allOff();
    out.delayFrames = *std::max_element(counts.begin(), counts.end());
    out.consistent = std::all_of(counts.begin(), counts.end(), [&](int c) { return c == out.delayFrames; });
    out.framePeriodMs = reader_.medianIntervalMs();
    // A frame stamped up to delay periods after the switch may still be stale: wait past the
    // last one seen and past delay periods, plus the margin.
    const double waitMs = std::max(out.staleMs, out.delayFrames * out.framePeriodMs) +
                          options_.marginFrames * out.framePeriodMs;
    out.settle = milliseconds(static_cast<long long>(std::ceil(waitMs)));
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    progress_.report(1.0, "done");
    return out;
  }

 private:
  double rise(const cv::Mat& frame) const {
    if (frame.size() != dark_.size())
      throw CaptureError(CaptureFailure::Device, "the camera changed its frame size during the calibration");
    return brightnessRise(frame, dark_, options_.region);
  }

  // Switches light k and reads frames until one shows the new state.
  Transition transition(int k, bool on, double threshold, const std::string& name) {
    lights_.set(k, on);
    const std::vector<bool> got = lights_.states();
    if (static_cast<int>(got.size()) < k || got[k - 1] != on)
      throw CaptureError(CaptureFailure::WrongState, name + " reads back " + (on ? "off" : "on") +
                                                         " after switching it " + (on ? "on" : "off"));
    const auto switched = Clock::now();
    const auto deadline = switched + options_.maxDelay;
    Transition t;
    while (true) {
      if (Clock::now() > deadline)
        throw CaptureError(CaptureFailure::NotSeen,
                           name + (on ? " not seen within " : " still seen ") +
                               std::to_string(options_.maxDelay.count()) + " ms " +
                               (on ? "of switching it on" : "after switching it off"));
      const Frame f = reader_.next(deadline + milliseconds(500), "waiting for " + name);
      if (f.exposure < switched) continue;  // stamped before the switch: not a late frame
      const bool lit = rise(f.image) >= threshold;
      if (lit == on) {
        t.firstMs = ms(f.exposure - switched);
        return t;
      }
      ++t.stale;
      t.staleMs = ms(f.exposure - switched);
    }
  }

  LightController& lights_;
  const TimingOptions& options_;
  Progress& progress_;
  Reader reader_;
  cv::Mat dark_;
};

}  // namespace

void TimingOptions::check(const LightController& controller) const {
  checkInput(lights >= 1 && lights <= controller.lightCount(),
             "the calibration needs lights 1.." + std::to_string(lights) + " but " + controller.name() +
                 " has " + std::to_string(controller.lightCount()));
  checkInput(repeats >= 1 && repeats <= 50, "the switches per light must lie in 1..50");
  checkInput(maxDelay.count() >= 50 && maxDelay.count() <= 20000, "the longest delay must lie in 50..20000 ms");
  checkInput(marginFrames >= 0.0 && marginFrames <= 10.0, "the settle margin must lie in 0..10 frames");
  checkInput(minRise > 0.0 && minRise <= 255.0, "the least brightness rise must lie in (0, 255] grey levels");
  checkInput(region.width >= 0 && region.height >= 0, "the check region needs a positive size");
}

TimingCalibration calibrateTiming(FrameSource& camera, LightController& lights,
                                  const TimingOptions& options, Progress& progress) {
  options.check(lights);
  return withLightsOffAfter(lights, [&] { return Calibrator(camera, lights, options, progress).run(); });
}

TestSequenceResult runTestSequence(FrameSource& camera, LightController& lights,
                                   const CaptureOptions& options, Progress& progress) {
  CaptureOptions unchecked = options;
  unchecked.minRise = 0.0;
  TestSequenceResult out;
  out.capture = runCaptureSequence(camera, lights, unchecked, progress);
  const auto weakest = std::min_element(out.capture.rises.begin(), out.capture.rises.end());
  out.weakestRise = *weakest;
  out.suggestedMinRise = std::max(0.0, out.weakestRise / 2.0);
  const int light = static_cast<int>(weakest - out.capture.rises.begin()) + 1;
  // Below 2 grey levels a lit frame is within the sensor noise of a stale one.
  if (out.weakestRise < 2.0)
    out.problem = "light " + std::to_string(light) + " is not seen in the region (" + number(out.weakestRise) +
                  " grey levels brighter than ambient): aim it at the region, choose a region it lights, "
                  "or lengthen the settle time (Calibrate timing)";
  return out;
}

}  // namespace vigil::hw
