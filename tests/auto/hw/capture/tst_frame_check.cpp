// The capture sequence's frame check: each light frame must rise over ambient in the region,
// and a dark frame must show the last light gone. A simulated camera that hands frames over
// late is refused with a too-short settle time (all lights off, no frames) and accepted with
// a settle time past its delay; a camera whose light lingers is caught by the dark frame.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "vigil/core/error.h"
#include "vigil/hw/capture/capture_sequence.h"
#include "vigil/hw/capture/frame_check.h"
#include "vigil/hw/sim/sim_station.h"

namespace vigil::hw {
namespace {

std::shared_ptr<SimStation> lateRig(int delayFrames, int buffer = 0) {
  SimStationOptions o;
  o.scene.kind = sim::SceneKind::Board;
  o.scene.width = 160;
  o.scene.height = 120;
  o.fps = 30.0;
  o.deliveryDelayFrames = delayFrames;
  o.streamBuffer = buffer;
  return std::make_shared<SimStation>(o);
}

TEST(FrameCheck, BrightnessRiseIsTheMeanDifferenceInTheRegion) {
  cv::Mat base(10, 20, CV_8UC3, cv::Scalar(10, 10, 10));
  cv::Mat lit = base.clone();
  lit(cv::Rect(0, 0, 10, 10)).setTo(cv::Scalar(40, 40, 40));
  EXPECT_DOUBLE_EQ(brightnessRise(lit, base, cv::Rect(0, 0, 10, 10)), 30.0);
  EXPECT_DOUBLE_EQ(brightnessRise(lit, base), 15.0) << "no region: the whole frame";
  EXPECT_DOUBLE_EQ(brightnessRise(base, lit, cv::Rect(-5, -5, 15, 15)), -30.0) << "clipped";
  EXPECT_THROW(brightnessRise(lit, base, cv::Rect(50, 50, 4, 4)), InputError);
  EXPECT_THROW(brightnessRise(lit, cv::Mat(5, 5, CV_8UC3)), InputError);
}

TEST(FrameCheck, TooShortASettleTimeIsRefusedWithLightsOff) {
  auto station = lateRig(4, 30);
  SimCamera camera(station);
  SimLights lights(station);
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(30);  // one frame; the camera is four late
  try {
    runCaptureSequence(camera, lights, o);
    FAIL() << "light 1's frame was handed over before it could show the light";
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureFailure::NotSeen);
    EXPECT_NE(std::string(e.what()).find("light 1 not seen in its frame (settle time too short?)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(station->lightsNow(), (std::vector<bool>{false, false}));
}

TEST(FrameCheck, ASettleTimePastTheDelayPasses) {
  auto station = lateRig(4, 30);
  SimCamera camera(station);
  SimLights lights(station);
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(4 * 34 + 17);  // four periods and a half
  const CaptureResult r = runCaptureSequence(camera, lights, o);
  ASSERT_EQ(r.rises.size(), 2u);
  EXPECT_GT(r.rises[0], 10.0);
  EXPECT_GT(r.rises[1], 10.0);
  ASSERT_EQ(r.steps.size(), 8u);
  EXPECT_EQ(r.steps[4].name, "light 1 off");
  EXPECT_EQ(r.steps[4].detail.rfind("dark frame ", 0), 0u) << "switching light 1 off waits for a dark frame: "
                                                           << r.steps[4].detail;
  EXPECT_EQ(station->lightsNow(), (std::vector<bool>{false, false}));
}

TEST(FrameCheck, TheRegionDecides) {
  auto station = lateRig(0);
  SimCamera camera(station);
  SimLights lights(station);
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(20);
  o.minRise = 254.0;  // no light can rise this much
  try {
    runCaptureSequence(camera, lights, o);
    FAIL();
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureFailure::NotSeen);
  }
  o.minRise = 3.0;
  o.region = cv::Rect(1000, 1000, 10, 10);
  EXPECT_THROW(runCaptureSequence(camera, lights, o), InputError) << "outside the frame";
  EXPECT_EQ(station->lightsNow(), (std::vector<bool>{false, false}));
  o.minRise = -1.0;
  o.region = {};
  EXPECT_THROW(runCaptureSequence(camera, lights, o), InputError);
}

// Light 1 lingers in the picture for two frames after it is switched off (a slow lamp, a
// camera that is late only sometimes): light 2's frame could pass on light 1's rise; the
// dark frame after light 1 catches it.
class LingeringCamera : public FrameSource {
 public:
  explicit LingeringCamera(const LightController& lights) : lights_(lights) {}
  std::string name() const override { return "lingering camera"; }
  double nominalFps() const override { return 1000; }
  std::optional<Frame> grab(std::chrono::milliseconds) override {
    const std::vector<bool> s = lights_.states();
    if (s[0]) linger_ = 2;
    const bool one = s[0] || linger_-- > 0;
    Frame f;
    f.image = cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(20 + (one ? 50 : 0) + (s[1] ? 40 : 0)));
    f.exposure = Clock::now();
    f.sequence = ++seq_;
    return f;
  }

 private:
  const LightController& lights_;
  int linger_ = 0;
  std::uint64_t seq_ = 0;
};

class PlainLights : public LightController {
 public:
  std::vector<bool> state{false, false};
  std::string name() const override { return "plain lights"; }
  int lightCount() const override { return 2; }
  void set(int light, bool on) override { state[light - 1] = on; }
  void allOff() noexcept override { state.assign(2, false); }
  std::vector<bool> states() const override { return state; }
};

TEST(FrameCheck, ALingeringLightIsCaughtByTheDarkFrame) {
  PlainLights lights;
  LingeringCamera camera(lights);
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(0);
  try {
    runCaptureSequence(camera, lights, o);
    FAIL() << "the dark frame still shows light 1";
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureFailure::NotSeen);
    EXPECT_NE(std::string(e.what()).find("light 1 still seen after it was switched off"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(lights.states(), (std::vector<bool>{false, false}));
  o.minRise = 0.0;  // no check: the sequence takes light 2's frame with light 1 in it
  LingeringCamera fresh(lights);
  const CaptureResult r = runCaptureSequence(fresh, lights, o);
  EXPECT_DOUBLE_EQ(r.rises[1], 90.0);
}

}  // namespace
}  // namespace vigil::hw
