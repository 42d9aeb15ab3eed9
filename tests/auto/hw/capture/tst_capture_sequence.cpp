// The capture sequence on the simulated rig, and under injected faults: lights off after
// every failure, stale frames rejected, the watchdog fires, and 1,000 sequences with random
// faults each end with all lights off and either every frame or a typed error.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <algorithm>
#include <random>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/capture/capture_sequence.h"
#include "vigil/hw/capture/light_watchdog.h"
#include "vigil/hw/sim/sim_station.h"

namespace vigil::hw {
namespace {

std::shared_ptr<SimStation> rig() {
  SimStationOptions o;
  o.scene.kind = sim::SceneKind::Board;
  o.scene.width = 160;
  o.scene.height = 120;
  o.fps = 30.0;
  return std::make_shared<SimStation>(o);
}

TEST(CaptureSequence, SimulatedRigGivesAmbientAndOneFramePerLight) {
  auto station = rig();
  SimCamera camera(station);
  SimLights lights(station);
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(50);
  const CaptureResult r = runCaptureSequence(camera, lights, o);
  ASSERT_EQ(r.lit.size(), 2u);
  EXPECT_EQ(lights.states(), (std::vector<bool>{false, false}));
  // Each lit frame is brighter than ambient, on its own side of the half-cylinder.
  const double ambient = cv::mean(r.ambient)[1];
  EXPECT_GT(cv::mean(r.lit[0])[1], ambient + 20);
  EXPECT_GT(cv::mean(r.lit[1])[1], ambient + 20);
  ASSERT_GE(r.steps.size(), 8u);
  EXPECT_EQ(r.steps.front().name, "all off");
  // Three grabs each wait for settle + up to one frame: within 3 × (settle + period) + 50 ms
  // plus rendering; reported, not asserted (no wall-clock assertions in unit tests).
  std::cout << "sequence took " << r.totalMs << " ms (settle 50 ms, 30 fps)\n";
}

// The simulated rig's lights behind a read-back that lies about light 2 (a board fault):
// the sequence must fail while light 2 is physically on, and leave every light off.
class LyingReadback : public LightController {
 public:
  explicit LyingReadback(LightController& inner) : inner_(inner) {}
  std::string name() const override { return "lying read-back"; }
  int lightCount() const override { return inner_.lightCount(); }
  void set(int light, bool on) override { inner_.set(light, on); }
  void allOff() noexcept override { inner_.allOff(); }
  std::vector<bool> states() const override {
    std::vector<bool> s = inner_.states();
    s[1] = false;
    return s;
  }

 private:
  LightController& inner_;
};

TEST(CaptureSequence, SimulatedRigFailureEndsWithLightsOff) {
  auto station = rig();
  SimCamera camera(station);
  SimLights lights(station);
  LyingReadback faulty(lights);
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(10);
  try {
    runCaptureSequence(camera, faulty, o);
    FAIL() << "light 2's read-back is wrong";
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureFailure::WrongState);
  }
  EXPECT_EQ(lights.states(), (std::vector<bool>{false, false})) << "the rig's lights are off";
  EXPECT_EQ(station->lightsNow(), (std::vector<bool>{false, false}));
}

// A camera that can deliver old frames (a buffering driver) or none at all.
class ScriptedCamera : public FrameSource {
 public:
  int staleFirst = 0;        // the next n frames carry an exposure before the request
  bool dead = false;
  std::uint64_t seq = 0;
  // The lights it sees (each one on adds 40 grey levels), so that light frames show them.
  const std::vector<bool>* lit = nullptr;
  std::string name() const override { return "scripted camera"; }
  double nominalFps() const override { return 1000; }
  std::optional<Frame> grab(std::chrono::milliseconds timeout) override {
    if (dead) {
      std::this_thread::sleep_for(std::min(timeout, std::chrono::milliseconds(5)));
      return std::nullopt;
    }
    Frame f;
    const int on = lit ? static_cast<int>(std::count(lit->begin(), lit->end(), true)) : 0;
    f.image = cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30) + cv::Scalar::all(40.0 * on));
    f.sequence = ++seq;
    f.exposure = staleFirst-- > 0 ? Clock::now() - std::chrono::seconds(1) : Clock::now();
    return f;
  }
};

// Lights whose faults are scripted: a relay that does not switch, an unplug.
class FaultyLights : public LightController {
 public:
  std::vector<bool> state{false, false};
  int stuck = 0;          // this light ignores "on"
  int unplugAtCall = -1;  // throw DeviceUnplugged at this set() call
  int calls = 0;
  std::string name() const override { return "faulty lights"; }
  int lightCount() const override { return 2; }
  void set(int light, bool on) override {
    if (calls++ == unplugAtCall) throw DeviceUnplugged("board unplugged");
    checkInput(light >= 1 && light <= 2, "no such light");
    if (!(on && light == stuck)) state[light - 1] = on;
  }
  void allOff() noexcept override { state.assign(2, false); }
  std::vector<bool> states() const override { return state; }
};

TEST(CaptureSequence, StaleFramesAreDiscarded) {
  ScriptedCamera camera;
  camera.staleFirst = 3;
  FaultyLights lights;
  camera.lit = &lights.state;
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(0);
  const CaptureResult r = runCaptureSequence(camera, lights, o);
  EXPECT_NE(r.steps[1].detail.find("3 stale discarded"), std::string::npos) << r.steps[1].detail;
}

TEST(CaptureSequence, EveryFailureEndsWithLightsOffAndATypedError) {
  CaptureOptions o;
  o.settle = std::chrono::milliseconds(0);
  o.frameTimeout = std::chrono::milliseconds(50);
  {
    ScriptedCamera camera;
    FaultyLights lights;
    camera.lit = &lights.state;
    lights.stuck = 2;
    try {
      runCaptureSequence(camera, lights, o);
      FAIL();
    } catch (const CaptureError& e) {
      EXPECT_EQ(e.kind(), CaptureFailure::WrongState);
      EXPECT_NE(std::string(e.what()).find("light 2"), std::string::npos);
    }
    EXPECT_EQ(lights.states(), (std::vector<bool>{false, false}));
  }
  {
    ScriptedCamera camera;
    FaultyLights lights;
    camera.lit = &lights.state;
    lights.unplugAtCall = 2;  // the third switch: light 2 on
    try {
      runCaptureSequence(camera, lights, o);
      FAIL();
    } catch (const CaptureError& e) {
      EXPECT_EQ(e.kind(), CaptureFailure::Unplugged);
    }
    EXPECT_EQ(lights.states(), (std::vector<bool>{false, false}));
  }
  {
    ScriptedCamera camera;
    camera.dead = true;
    FaultyLights lights;
    camera.lit = &lights.state;
    try {
      runCaptureSequence(camera, lights, o);
      FAIL();
    } catch (const CaptureError& e) {
      EXPECT_EQ(e.kind(), CaptureFailure::Timeout);
    }
    EXPECT_EQ(lights.states(), (std::vector<bool>{false, false}));
  }
  {
    ScriptedCamera camera;
    FaultyLights lights;
    camera.lit = &lights.state;
    CaptureOptions three = o;
    three.lights = 3;
    EXPECT_THROW(runCaptureSequence(camera, lights, three), InputError);
  }
}

TEST(CaptureSequence, CancelEndsWithLightsOff) {
  ScriptedCamera camera;
  FaultyLights lights;
  camera.lit = &lights.state;
  CancellableProgress progress;
  progress.cancel();
  try {
    runCaptureSequence(camera, lights, CaptureOptions{}, progress);
    FAIL();
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureFailure::Cancelled);
  }
  EXPECT_EQ(lights.states(), (std::vector<bool>{false, false}));
}

TEST(CaptureSequence, ThousandSequencesWithRandomFaults) {
  std::mt19937 rng(2026);
  int good = 0, failed = 0;
  for (int i = 0; i < 1000; ++i) {
    ScriptedCamera camera;
    FaultyLights lights;
    camera.lit = &lights.state;
    const int fault = static_cast<int>(rng() % 5);
    if (fault == 1) lights.stuck = 1 + static_cast<int>(rng() % 2);
    if (fault == 2) lights.unplugAtCall = static_cast<int>(rng() % 4);
    if (fault == 3) camera.dead = true;
    if (fault == 4) camera.staleFirst = static_cast<int>(rng() % 5);
    CaptureOptions o;
    o.settle = std::chrono::milliseconds(0);
    o.frameTimeout = std::chrono::milliseconds(20);
    o.maxStaleFrames = 2;
    try {
      const CaptureResult r = runCaptureSequence(camera, lights, o);
      ASSERT_FALSE(r.ambient.empty());
      ASSERT_EQ(r.lit.size(), 2u);
      ++good;
    } catch (const CaptureError&) {
      ++failed;
    }
    ASSERT_EQ(lights.states(), (std::vector<bool>{false, false})) << "sequence " << i;
  }
  std::cout << good << " good sequences, " << failed << " typed errors\n";
  EXPECT_EQ(good + failed, 1000);
  EXPECT_GT(good, 100);
  EXPECT_GT(failed, 100);
}

TEST(LightWatchdog, SwitchesOffALightLeftOn) {
  FaultyLights inner;
  LightWatchdog dog(inner, std::chrono::milliseconds(50));
  dog.set(1, true);
  EXPECT_TRUE(inner.state[0]);
  for (int i = 0; i < 200 && dog.trips() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(dog.trips(), 1);
  EXPECT_FALSE(inner.state[0]);
}

TEST(LightWatchdog, DoesNotFireWithinTheLimit) {
  FaultyLights inner;
  LightWatchdog dog(inner, std::chrono::seconds(30));
  dog.set(2, true);
  dog.set(2, false);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(dog.trips(), 0);
}

}  // namespace
}  // namespace vigil::hw
