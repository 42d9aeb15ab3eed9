// The simulated station as a device: frame timing slots, light switching seen only by
// frames exposed after the switch, walking people and the clock they walk by.

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <cmath>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/sim/sim_station.h"

namespace vigil::hw {
namespace {

std::shared_ptr<SimStation> station(sim::SceneKind kind = sim::SceneKind::Knife,
                                    std::shared_ptr<const SimClock> clock = nullptr) {
  SimStationOptions o;
  o.clock = std::move(clock);
  o.scene.kind = kind;
  o.scene.width = 160;
  o.scene.height = 120;
  o.fps = 30.0;
  return std::make_shared<SimStation>(o);
}

TEST(SimStation, FramesComeInOrderOnTheFrameClock) {
  auto s = station();
  SimCamera camera(s);
  std::optional<Frame> prev;
  const double period = 1.0 / 30.0;
  for (int i = 0; i < 5; ++i) {
    auto f = camera.grab(std::chrono::milliseconds(1000));
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->image.size(), cv::Size(160, 120));
    EXPECT_EQ(f->image.type(), CV_8UC3);
    if (prev) {
      EXPECT_EQ(f->sequence, prev->sequence + 1);
      const double gap = std::chrono::duration<double>(f->exposure - prev->exposure).count();
      EXPECT_GT(gap, 0.0);
      // Exposures start on the frame clock: whole periods apart.
      EXPECT_NEAR(gap / period, std::round(gap / period), 1e-6);
    }
    prev = f;
  }
}

TEST(SimStation, ALightShowsOnlyInFramesExposedAfterTheSwitch) {
  auto s = station();
  SimCamera camera(s);
  SimLights lights(s);
  EXPECT_EQ(lights.lightCount(), 2);
  const auto dark = camera.grab(std::chrono::milliseconds(1000));
  ASSERT_TRUE(dark);
  lights.set(1, true);
  const auto switched = Clock::now();
  EXPECT_EQ(lights.states(), (std::vector<bool>{true, false}));
  std::optional<Frame> lit;
  for (int i = 0; i < 10; ++i) {
    auto f = camera.grab(std::chrono::milliseconds(1000));
    ASSERT_TRUE(f);
    const bool after = f->exposure >= switched;
    const double gain = cv::mean(f->image)[1] - cv::mean(dark->image)[1];
    if (after) {
      EXPECT_GT(gain, 10.0);
      lit = f;
      break;
    }
    EXPECT_LT(std::abs(gain), 1.0) << "a frame exposed before the switch shows the old state";
  }
  ASSERT_TRUE(lit);
  lights.allOff();
  EXPECT_EQ(lights.states(), (std::vector<bool>{false, false}));
  EXPECT_THROW(lights.set(3, true), InputError);
  EXPECT_THROW(lights.set(0, true), InputError);
}

TEST(SimStation, PeopleWalk) {
  auto s = station(sim::SceneKind::Station);
  const auto a = s->buffersAt(s->start() + std::chrono::seconds(1));
  const auto b = s->buffersAt(s->start() + std::chrono::seconds(4));
  EXPECT_GT(cv::countNonZero(a.objectId != b.objectId), 20);
  // Deterministic in time.
  const auto a2 = s->buffersAt(s->start() + std::chrono::seconds(1));
  EXPECT_EQ(cv::countNonZero(a.objectId != a2.objectId), 0);
}

TEST(SimStation, TheWorldFollowsTheSteadyClockUnlessAClockIsGiven) {
  auto s = station(sim::SceneKind::Station);
  EXPECT_DOUBLE_EQ(s->worldSeconds(s->start() + std::chrono::seconds(3)), 3.0);
  EXPECT_DOUBLE_EQ(s->worldSeconds(s->start() - std::chrono::seconds(3)), 0.0);
}

TEST(SimStation, ASteppedClockMovesThePeopleOnlyInFramesExposedAfterTheStep) {
  auto clock = std::make_shared<SteppedSimClock>();
  auto s = station(sim::SceneKind::Station, clock);
  const auto atStart = s->buffersAt(s->start());
  const auto later = s->buffersAt(s->start() + std::chrono::seconds(25));  // no step yet
  clock->step(15.0);
  clock->step(5.0);
  EXPECT_DOUBLE_EQ(clock->stepped(), 20.0);
  // Exposed before the steps: as it was.
  EXPECT_DOUBLE_EQ(s->worldSeconds(s->start()), 0.0);
  EXPECT_EQ(cv::countNonZero(s->buffersAt(s->start()).objectId != atStart.objectId), 0);
  // After them: 20 s further on, people where they would have walked by then.
  // (5 s after the start: well after the steps, however slow the machine.)
  EXPECT_DOUBLE_EQ(s->worldSeconds(s->start() + std::chrono::seconds(5)), 25.0);
  EXPECT_EQ(cv::countNonZero(s->buffersAt(s->start() + std::chrono::seconds(5)).objectId != later.objectId), 0);
  EXPECT_GT(cv::countNonZero(later.objectId != atStart.objectId), 20);
}

TEST(SteppedSimClock, RefusesStepsBackOrOutOfRange) {
  SteppedSimClock clock;
  EXPECT_THROW(clock.step(-1.0), InputError);
  EXPECT_THROW(clock.step(std::nan("")), InputError);
  EXPECT_THROW(clock.step(4000.0), InputError);
  EXPECT_DOUBLE_EQ(clock.stepped(), 0.0);
}

TEST(SimStation, TimesOutInsteadOfHanging) {
  SimStationOptions o;
  o.scene.kind = sim::SceneKind::Knife;
  o.scene.width = 64;
  o.scene.height = 48;
  o.fps = 0.5;  // one frame every two seconds
  SimCamera camera(std::make_shared<SimStation>(o));
  EXPECT_FALSE(camera.grab(std::chrono::milliseconds(50)).has_value());
}

// A camera that delivers late (as streams do): frames stamped after a switch still show the
// old state for exactly the delay, then the new one.
TEST(SimStation, DeliveryDelayShowsTheOldStateForThatManyFrames) {
  for (const int delay : {1, 3}) {
    SimStationOptions o;
    o.scene.kind = sim::SceneKind::Board;
    o.scene.width = 80;
    o.scene.height = 60;
    o.fps = 30.0;
    o.deliveryDelayFrames = delay;
    auto s = std::make_shared<SimStation>(o);
    SimCamera camera(s);
    SimLights lights(s);
    std::optional<Frame> dark;
    for (int i = 0; i < delay + 2; ++i) dark = camera.grab(std::chrono::milliseconds(1000));
    ASSERT_TRUE(dark);
    lights.set(1, true);
    const auto switched = Clock::now();
    int stale = 0;
    for (int i = 0; i < delay + 3; ++i) {
      const auto f = camera.grab(std::chrono::milliseconds(1000));
      ASSERT_TRUE(f);
      if (f->exposure < switched) continue;  // handed over before the switch
      if (cv::mean(f->image)[1] - cv::mean(dark->image)[1] > 10.0) break;
      ++stale;
    }
    EXPECT_EQ(stale, delay) << "delay " << delay;
  }
}

// A stream-like buffer: a reader that paused gets the queued (old) frames first, stamped
// when it reads them; grabExposedAfter skips them.
TEST(SimStation, StreamBufferQueuesFramesForASlowReader) {
  SimStationOptions o;
  o.scene.kind = sim::SceneKind::Board;
  o.scene.width = 80;
  o.scene.height = 60;
  o.fps = 30.0;
  o.streamBuffer = 10;
  auto s = std::make_shared<SimStation>(o);
  SimCamera camera(s);
  SimLights lights(s);
  const auto dark = camera.grab(std::chrono::milliseconds(1000));
  ASSERT_TRUE(dark);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // six frames queue up
  lights.set(1, true);
  const auto switched = Clock::now();
  const auto queued = camera.grab(std::chrono::milliseconds(1000));
  ASSERT_TRUE(queued);
  EXPECT_GE(queued->exposure, switched) << "stamped when read";
  EXPECT_LT(std::abs(cv::mean(queued->image)[1] - cv::mean(dark->image)[1]), 1.0)
      << "but exposed before the switch";
  EXPECT_EQ(queued->sequence, dark->sequence + 1);
  int discarded = 0;
  const auto fresh = camera.grabExposedAfter(Clock::now() + std::chrono::milliseconds(50),
                                             std::chrono::milliseconds(1000), &discarded);
  ASSERT_TRUE(fresh);
  EXPECT_GT(discarded, 3) << "the queued frames are skipped";
  EXPECT_GT(cv::mean(fresh->image)[1] - cv::mean(dark->image)[1], 10.0);
  SimStationOptions bad = o;
  bad.deliveryDelayFrames = -1;
  EXPECT_THROW(SimStation{bad}, InputError);
}

}  // namespace
}  // namespace vigil::hw
