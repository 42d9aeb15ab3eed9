#include "vigil/hw/capture/capture_sequence.h"

#include <cstdio>

#include "vigil/core/error.h"
#include "vigil/hw/capture/frame_check.h"

namespace vigil::hw {
namespace {

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

class Sequence {
 public:
  Sequence(FrameSource& camera, LightController& lights, const CaptureOptions& options,
           Progress& progress)
      : camera_(camera), lights_(lights), options_(options), progress_(progress) {}

  CaptureResult run() {
    const bool check = options_.minRise > 0.0;
    const int steps = 2 + 3 * options_.lights;
    int done = 0;
    auto advance = [&](const std::string& what) {
      if (progress_.cancelled()) throw CaptureError(CaptureFailure::Cancelled, "capture cancelled");
      progress_.report(static_cast<double>(done++) / steps, what);
    };
    advance("switching all lights off");
    step("all off", [&] {
      lights_.allOff();
      expectStates(std::vector<bool>(static_cast<size_t>(lights_.lightCount()), false));
    });
    advance("grabbing the ambient frame");
    step("grab ambient", [&] { result_.ambient = freshFrame("the ambient frame"); });
    for (int k = 1; k <= options_.lights; ++k) {
      std::vector<bool> want(static_cast<size_t>(lights_.lightCount()), false);
      want[k - 1] = true;
      advance("light " + std::to_string(k) + " on");
      step("light " + std::to_string(k) + " on", [&] {
        lights_.set(k, true);
        expectStates(want);
      });
      advance("grabbing under light " + std::to_string(k));
      step("grab light " + std::to_string(k), [&] {
        result_.lit.push_back(freshFrame("light " + std::to_string(k)));
        const double r = rise(result_.lit.back(), result_.ambient);
        result_.rises.push_back(r);
        if (check && r < options_.minRise)
          throw CaptureError(CaptureFailure::NotSeen,
                             "light " + std::to_string(k) + " not seen in its frame (settle time too short?): it is " +
                                 number(r) + " grey levels brighter than ambient in the region, " +
                                 number(options_.minRise) + " needed");
        detail_ += ", rise " + number(r);
      });
      advance("light " + std::to_string(k) + " off");
      step("light " + std::to_string(k) + " off", [&] {
        lights_.set(k, false);
        expectStates(std::vector<bool>(want.size(), false));
        if (check && k < options_.lights) expectDark(k);
      });
    }
    result_.totalMs = msSince(start_);
    progress_.report(1.0, "done");
    return std::move(result_);
  }

 private:
  template <typename F>
  void step(const std::string& name, F&& body) {
    CaptureStep s;
    s.name = name;
    s.startMs = msSince(start_);
    detail_.clear();
    body();
    s.endMs = msSince(start_);
    s.detail = detail_;
    result_.steps.push_back(s);
  }

  // Before the next light: a frame that shows light k gone (a late frame could otherwise
  // let light k's picture pass as the next light's).
  void expectDark(int k) {
    const std::string name = "light " + std::to_string(k);
    const cv::Mat dark = freshFrame("the dark frame after " + name);
    const double fall = rise(result_.lit.back(), dark);
    if (fall < options_.minRise)
      throw CaptureError(CaptureFailure::NotSeen,
                         name + " still seen after it was switched off (settle time too short?): its frame is " +
                             number(fall) + " grey levels brighter than the next one in the region, " +
                             number(options_.minRise) + " needed");
    detail_ = "dark " + detail_ + ", " + number(fall) + " darker";
  }

  double rise(const cv::Mat& frame, const cv::Mat& base) const {
    if (frame.size() != base.size())
      throw CaptureError(CaptureFailure::Device, "the camera changed its frame size during the sequence");
    return brightnessRise(frame, base, options_.region);
  }

  static std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
  }

  void expectStates(const std::vector<bool>& want) {
    const std::vector<bool> got = lights_.states();
    if (got.size() < want.size())
      throw CaptureError(CaptureFailure::WrongState, "the light controller reports " +
                                                         std::to_string(got.size()) + " lights, " +
                                                         std::to_string(want.size()) + " expected");
    for (size_t i = 0; i < want.size(); ++i) {
      if (got[i] != want[i])
        throw CaptureError(CaptureFailure::WrongState,
                           "light " + std::to_string(i + 1) + " reads back " +
                               (got[i] ? "on" : "off") + ", expected " + (want[i] ? "on" : "off"));
    }
  }

  // The first frame whose exposure started at least `settle` after the last switch.
  cv::Mat freshFrame(const std::string& what) {
    const Clock::time_point usable = Clock::now() + options_.settle;
    const auto wait = options_.settle + options_.frameTimeout;
    int stale = 0;
    std::optional<Frame> frame = camera_.grabExposedAfter(usable, wait, &stale);
    if (progress_.cancelled()) throw CaptureError(CaptureFailure::Cancelled, "capture cancelled");
    if (!frame)
      throw CaptureError(CaptureFailure::Timeout,
                         "no fresh frame for " + what + " within " +
                             std::to_string(options_.frameTimeout.count()) + " ms of settling (" +
                             std::to_string(stale) + " stale frames discarded)");
    if (stale > options_.maxStaleFrames)
      throw CaptureError(CaptureFailure::Timeout, "only stale frames for " + what + " (" +
                                                      std::to_string(stale) + " discarded)");
    if (frame->image.empty() || frame->image.type() != CV_8UC3)
      throw CaptureError(CaptureFailure::Device, "the camera delivered an unusable frame for " + what);
    detail_ = "frame " + std::to_string(frame->sequence) + ", " + std::to_string(stale) +
              " stale discarded";
    return frame->image.clone();
  }

  FrameSource& camera_;
  LightController& lights_;
  const CaptureOptions& options_;
  Progress& progress_;
  const Clock::time_point start_ = Clock::now();
  CaptureResult result_;
  std::string detail_;
};

}  // namespace

const char* toString(CaptureFailure failure) {
  switch (failure) {
    case CaptureFailure::Timeout: return "timeout";
    case CaptureFailure::Unplugged: return "unplugged";
    case CaptureFailure::WrongState: return "wrong state";
    case CaptureFailure::Device: return "device";
    case CaptureFailure::Cancelled: return "cancelled";
    case CaptureFailure::NotSeen: return "light not seen";
  }
  return "device";
}

void CaptureOptions::check(const LightController& controller) const {
  checkInput(lights >= 1 && lights <= controller.lightCount(),
             "the sequence needs lights 1.." + std::to_string(lights) + " but " + controller.name() +
                 " has " + std::to_string(controller.lightCount()));
  checkInput(settle.count() >= 0 && settle.count() <= 10000, "settle time must lie in 0..10000 ms");
  checkInput(frameTimeout.count() > 0 && frameTimeout.count() <= 60000,
             "frame time-out must lie in 1..60000 ms");
  checkInput(maxStaleFrames >= 0, "maxStaleFrames must be >= 0");
  checkInput(minRise >= 0.0 && minRise <= 255.0, "the least brightness rise must lie in 0..255 grey levels");
  checkInput(region.width >= 0 && region.height >= 0, "the check region needs a positive size");
}

CaptureResult runCaptureSequence(FrameSource& camera, LightController& lights,
                                 const CaptureOptions& options, Progress& progress) {
  options.check(lights);
  return withLightsOffAfter(lights, [&] { return Sequence(camera, lights, options, progress).run(); });
}

}  // namespace vigil::hw
