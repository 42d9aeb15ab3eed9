// FrameRateMeter: (n − 1) frames over the time from the oldest to the newest in the window.
#include "vigil/widgets/common/frame_rate_meter.h"

#include <gtest/gtest.h>

namespace {

using std::chrono::milliseconds;
using vigil::widgets::FrameRateMeter;

TEST(FrameRateMeter, NeedsTwoFrames) {
  FrameRateMeter meter;
  EXPECT_EQ(meter.fps(), 0.0);
  meter.addFrame(FrameRateMeter::Clock::time_point(milliseconds(1000)));
  EXPECT_EQ(meter.fps(), 0.0);
}

TEST(FrameRateMeter, SteadyStream) {
  FrameRateMeter meter(milliseconds(2000));
  const FrameRateMeter::Clock::time_point t0(milliseconds(5000));
  for (int k = 0; k <= 30; ++k) meter.addFrame(t0 + milliseconds(40 * k));  // 25 fps
  EXPECT_NEAR(meter.fps(), 25.0, 1e-9);
}

TEST(FrameRateMeter, OldFramesLeaveTheWindow) {
  FrameRateMeter meter(milliseconds(1000));
  const FrameRateMeter::Clock::time_point t0(milliseconds(0));
  for (int k = 0; k < 20; ++k) meter.addFrame(t0 + milliseconds(100 * k));        // 10 fps
  for (int k = 0; k < 11; ++k) meter.addFrame(t0 + milliseconds(5000 + 50 * k));  // then 20
  EXPECT_NEAR(meter.fps(), 20.0, 1e-9);
  EXPECT_EQ(meter.frameCount(), 11u);
}

TEST(FrameRateMeter, ResetAndIdenticalTimes) {
  FrameRateMeter meter;
  const FrameRateMeter::Clock::time_point t(milliseconds(10));
  meter.addFrame(t);
  meter.addFrame(t);
  EXPECT_EQ(meter.fps(), 0.0);
  meter.reset();
  EXPECT_EQ(meter.frameCount(), 0u);
}

}  // namespace
