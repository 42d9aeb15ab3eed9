// Calibrate timing on simulated cameras that hand frames over 0..5 frames late (with and
// without a stream buffer): the delay is found exactly, and the settle time it sets makes
// the checked capture sequence pass where a shorter one is refused. The test sequence
// reports each light's rise and a margin between stale and lit frames.
#include <gtest/gtest.h>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/capture/timing_calibration.h"
#include "vigil/hw/sim/sim_station.h"

namespace vigil::hw {
namespace {

std::shared_ptr<SimStation> lateRig(int delayFrames, int buffer) {
  SimStationOptions o;
  o.scene.kind = sim::SceneKind::Board;
  o.scene.width = 96;
  o.scene.height = 72;
  o.fps = 60.0;
  o.deliveryDelayFrames = delayFrames;
  o.streamBuffer = buffer;
  return std::make_shared<SimStation>(o);
}

TimingOptions quick() {
  TimingOptions o;
  o.repeats = 2;
  o.maxDelay = std::chrono::milliseconds(300);
  return o;
}

TEST(TimingCalibration, FindsTheInjectedDelayExactly) {
  for (const int delay : {0, 2, 5}) {
    auto station = lateRig(delay, delay == 2 ? 0 : 20);
    SimCamera camera(station);
    SimLights lights(station);
    const TimingCalibration t = calibrateTiming(camera, lights, quick());
    EXPECT_EQ(t.delayFrames, delay);
    EXPECT_TRUE(t.consistent) << "delay " << delay;
    ASSERT_EQ(t.lights.size(), 2u);
    EXPECT_GT(t.lights[0].rise, 10.0);
    EXPECT_EQ(t.lights[1].framesToShow, (std::vector<int>{delay, delay}));
    EXPECT_NEAR(t.framePeriodMs, 1000.0 / 60.0, 2.0);
    EXPECT_GE(t.settle.count(), delay * 1000.0 / 60.0);
    EXPECT_EQ(station->lightsNow(), (std::vector<bool>{false, false}));
    std::cout << "delay " << delay << ": settle " << t.settle.count() << " ms, stale up to " << t.staleMs
              << " ms, " << t.seconds << " s\n";

    CaptureOptions capture;
    capture.settle = t.settle;
    EXPECT_NO_THROW(runCaptureSequence(camera, lights, capture)) << "delay " << delay;
    if (delay >= 2) {
      capture.settle = std::chrono::milliseconds(static_cast<long long>((delay - 1) * t.framePeriodMs) - 5);
      EXPECT_THROW(runCaptureSequence(camera, lights, capture), CaptureError) << "delay " << delay;
    }
    EXPECT_EQ(station->lightsNow(), (std::vector<bool>{false, false}));
  }
}

// Lights that never reach the picture (aimed elsewhere): a clear refusal, lights off.
class DarkCamera : public FrameSource {
 public:
  std::uint64_t seq = 0;
  std::string name() const override { return "dark camera"; }
  double nominalFps() const override { return 100; }
  std::optional<Frame> grab(std::chrono::milliseconds) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    Frame f;
    f.image = cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(30));
    f.exposure = Clock::now();
    f.sequence = ++seq;
    return f;
  }
};

TEST(TimingCalibration, ALightNeverSeenIsRefusedWithLightsOff) {
  auto station = lateRig(0, 0);
  SimLights lights(station);
  DarkCamera camera;
  try {
    calibrateTiming(camera, lights, quick());
    FAIL();
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureFailure::NotSeen);
    EXPECT_NE(std::string(e.what()).find("light 1 not seen"), std::string::npos) << e.what();
  }
  EXPECT_EQ(station->lightsNow(), (std::vector<bool>{false, false}));
  TimingOptions bad = quick();
  bad.repeats = 0;
  EXPECT_THROW(calibrateTiming(camera, lights, bad), InputError);
  bad = quick();
  bad.lights = 3;
  EXPECT_THROW(calibrateTiming(camera, lights, bad), InputError);
}

TEST(TestSequence, ReportsEachLightsRiseAndAMargin) {
  auto station = lateRig(0, 0);
  SimCamera camera(station);
  SimLights lights(station);
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(20);
  const TestSequenceResult r = runTestSequence(camera, lights, o);
  ASSERT_EQ(r.capture.rises.size(), 2u);
  EXPECT_TRUE(r.problem.empty()) << r.problem;
  EXPECT_DOUBLE_EQ(r.weakestRise, std::min(r.capture.rises[0], r.capture.rises[1]));
  EXPECT_DOUBLE_EQ(r.suggestedMinRise, r.weakestRise / 2.0);
  // Too short a settle on a late camera: the frames show no light, and the test says so
  // instead of refusing (it is the technician's look at the frames).
  auto late = lateRig(4, 0);
  SimCamera lateCamera(late);
  SimLights lateLights(late);
  const TestSequenceResult stale = runTestSequence(lateCamera, lateLights, o);
  EXPECT_LT(stale.weakestRise, 2.0);
  EXPECT_NE(stale.problem.find("not seen in the region"), std::string::npos) << stale.problem;
  EXPECT_EQ(late->lightsNow(), (std::vector<bool>{false, false}));
}

}  // namespace
}  // namespace vigil::hw
