// The camera probe: frames, rate and outages. A fake source on a fake clock stalls, fails
// and comes back on cue (fault injection); real video files, image folders and the
// simulated station check the real parts.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <optional>

#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/hw/camera/camera_probe.h"
#include "vigil/hw/camera_sources.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/sim/sim_station.h"

namespace vigil::hw {
namespace {

using std::chrono::milliseconds;
using Secs = std::chrono::duration<double>;

struct FakeClock {
  Clock::time_point t = Clock::time_point(std::chrono::hours(1));
  Clock::time_point at(double s) const { return origin + std::chrono::duration_cast<Clock::duration>(Secs(s)); }
  Clock::time_point origin = t;
};

// Delivers a frame every 1/fps on the fake clock, nothing while stalled in [from, to), and
// throws DeviceError (lost for good) from `failAt` on.
class FakeSource : public FrameSource {
 public:
  FakeSource(FakeClock& clock, double fps) : clock_(clock), fps_(fps) {}
  FakeSource& stall(double from, double to) { stalls_.push_back({from, to}); return *this; }
  FakeSource& failAt(double s) { failAt_ = s; return *this; }
  // Reads that block until the next frame whatever the time-out (as OpenCV's stream reads do).
  FakeSource& blocking() { blocking_ = true; return *this; }
  std::string name() const override { return "fake camera"; }
  double nominalFps() const override { return fps_; }
  std::optional<Frame> grab(milliseconds timeout) override {
    if (failAt_ && clock_.t >= clock_.at(*failAt_)) throw DeviceError("fake camera was lost");
    Clock::time_point when = std::max(clock_.t, next_);
    for (const auto& [from, to] : stalls_)
      if (when >= clock_.at(from) && when < clock_.at(to)) when = clock_.at(to);
    if (!blocking_ && when >= clock_.t + timeout) {  // a frame due at the end of the wait is not yet here
      clock_.t += timeout;
      return std::nullopt;
    }
    clock_.t = when;
    next_ = when + std::chrono::duration_cast<Clock::duration>(Secs(1.0 / fps_));
    Frame f;
    f.image = cv::Mat(6, 8, CV_8UC3, cv::Scalar::all(90));
    f.exposure = when;
    f.sequence = ++sequence_;
    return f;
  }

 private:
  FakeClock& clock_;
  double fps_;
  std::vector<std::pair<double, double>> stalls_;
  std::optional<double> failAt_;
  bool blocking_ = false;
  Clock::time_point next_{};
  std::uint64_t sequence_ = 0;
};

CameraProbeOptions fakeOptions(FakeClock& clock, double seconds) {
  CameraProbeOptions o;
  o.duration = std::chrono::duration_cast<milliseconds>(Secs(seconds));
  o.now = [&clock] { return clock.t; };
  o.sleep = [&clock](milliseconds d) { clock.t += d; };
  return o;
}

double between(std::chrono::system_clock::time_point a, std::chrono::system_clock::time_point b) {
  return Secs(b - a).count();
}

TEST(CameraProbe, ASteadySourceHasItsRateAndNoOutage) {
  FakeClock clock;
  const auto r = CameraProbe(fakeOptions(clock, 5.0)).run(std::make_unique<FakeSource>(clock, 10.0));
  EXPECT_EQ(r.frames, 50u);
  EXPECT_NEAR(r.fps, 10.0, 1e-6);
  EXPECT_EQ(r.width, 8);
  EXPECT_EQ(r.height, 6);
  EXPECT_TRUE(r.outages.empty());
  EXPECT_TRUE(r.ended.empty());
  EXPECT_NEAR(r.seconds, 5.0, 1e-6);
  EXPECT_EQ(r.source, "fake camera");
}

TEST(CameraProbe, TheGapIsOneSecondOrThreeFrameIntervals) {
  CameraProbe probe(CameraProbeOptions{});
  EXPECT_EQ(probe.outageGap(25.0), std::chrono::seconds(1));
  EXPECT_EQ(probe.outageGap(1.0), std::chrono::seconds(3));
  EXPECT_EQ(probe.outageGap(0.5), std::chrono::seconds(6));
  CameraProbeOptions o;
  o.minGap = milliseconds(250);
  EXPECT_EQ(CameraProbe(o).outageGap(25.0), milliseconds(250));
  EXPECT_EQ(CameraProbe(o).outageGap(4.0), milliseconds(750));
  o.gapFrames = 0;
  EXPECT_THROW(CameraProbe{o}, InputError);
}

TEST(CameraProbe, AStallLongerThanTheGapIsAnOutageFromTheLastFrameToTheNext) {
  FakeClock clock;
  auto source = std::make_unique<FakeSource>(clock, 10.0);
  source->stall(2.0, 3.5);
  const auto r = CameraProbe(fakeOptions(clock, 5.0)).run(std::move(source));
  ASSERT_EQ(r.outages.size(), 1u);
  ASSERT_TRUE(r.outages[0].end);
  EXPECT_NEAR(between(r.outages[0].start, *r.outages[0].end), 1.6, 1e-3);  // 1.9 s to 3.5 s
  EXPECT_EQ(r.frames, 20u + 15u);                                          // 0..1.9 and 3.5..4.9
  EXPECT_NEAR(r.fps, 10.0, 1e-6);  // the rate while it delivered: the outage is left out
}

TEST(CameraProbe, AReadThatBlocksThroughTheGapStillCountsAsAnOutage) {
  FakeClock clock;
  auto source = std::make_unique<FakeSource>(clock, 10.0);
  source->blocking().stall(2.0, 3.5).stall(4.0, 4.8);
  const auto r = CameraProbe(fakeOptions(clock, 6.0)).run(std::move(source));
  ASSERT_EQ(r.outages.size(), 1u);  // the 0.9 s stall is none
  ASSERT_TRUE(r.outages[0].end);
  EXPECT_NEAR(between(r.outages[0].start, *r.outages[0].end), 1.6, 1e-3);
}

TEST(CameraProbe, AStallShorterThanTheGapIsNoOutage) {
  FakeClock clock;
  auto fast = std::make_unique<FakeSource>(clock, 10.0);
  fast->stall(2.0, 2.8);  // 0.9 s without a frame
  EXPECT_TRUE(CameraProbe(fakeOptions(clock, 5.0)).run(std::move(fast)).outages.empty());
  // At 1 fps the gap is 3 s: 2.5 s without a frame is no outage, 3.5 s is one.
  FakeClock slowClock;
  auto slow = std::make_unique<FakeSource>(slowClock, 1.0);
  slow->stall(3.0, 4.5).stall(9.8, 13.0);
  const auto r = CameraProbe(fakeOptions(slowClock, 20.0)).run(std::move(slow));
  ASSERT_EQ(r.outages.size(), 1u);
  EXPECT_NEAR(between(r.outages[0].start, *r.outages[0].end), 3.5, 1e-3);  // 9.5 s to 13 s
}

TEST(CameraProbe, AnOutageThatLastsToTheEndHasNoEnd) {
  FakeClock clock;
  auto source = std::make_unique<FakeSource>(clock, 10.0);
  source->stall(3.0, 100.0);
  const auto r = CameraProbe(fakeOptions(clock, 5.0)).run(std::move(source));
  EXPECT_EQ(r.frames, 30u);
  ASSERT_EQ(r.outages.size(), 1u);
  EXPECT_FALSE(r.outages[0].end);
  // A stall that starts just before the end, shorter than the gap, is not one.
  FakeClock late;
  auto tail = std::make_unique<FakeSource>(late, 10.0);
  tail->stall(4.5, 100.0);
  EXPECT_TRUE(CameraProbe(fakeOptions(late, 5.0)).run(std::move(tail)).outages.empty());
}

TEST(CameraProbe, ASourceThatNeverAnswersHasNoFrameAndOneOpenOutage) {
  FakeClock clock;
  auto source = std::make_unique<FakeSource>(clock, 25.0);
  source->stall(0.0, 1000.0);
  const auto r = CameraProbe(fakeOptions(clock, 3.0)).run(std::move(source));
  EXPECT_EQ(r.frames, 0u);
  EXPECT_EQ(r.fps, 0.0);
  ASSERT_EQ(r.outages.size(), 1u);
  EXPECT_FALSE(r.outages[0].end);
  EXPECT_NEAR(r.seconds, 3.0, 1e-6);
}

TEST(CameraProbe, AFailureEndsTheProbeWhenTheSourceCannotBeReopened) {
  FakeClock clock;
  auto source = std::make_unique<FakeSource>(clock, 10.0);
  source->failAt(2.0);
  const auto r = CameraProbe(fakeOptions(clock, 5.0)).run(std::move(source));
  EXPECT_EQ(r.frames, 21u);  // 0 s .. 2 s, then the next grab fails
  EXPECT_NE(r.ended.find("lost"), std::string::npos);
  EXPECT_TRUE(r.outages.empty());
}

TEST(CameraProbe, ALostSourceIsReopenedAndItsOutageEnds) {
  FakeClock clock;
  auto source = std::make_unique<FakeSource>(clock, 10.0);
  source->failAt(2.0);
  int attempts = 0;
  const SourceReopener reopen = [&](milliseconds left) -> std::unique_ptr<FrameSource> {
    ++attempts;
    EXPECT_GT(left.count(), 0);
    EXPECT_LE(left, milliseconds(6000));
    clock.t += milliseconds(300);  // opening takes time
    if (clock.t < clock.at(4.0)) throw DeviceError("fake camera does not answer");
    return std::make_unique<FakeSource>(clock, 10.0);
  };
  const auto r = CameraProbe(fakeOptions(clock, 8.0)).run(std::move(source), reopen);
  EXPECT_EQ(r.reopened, 1);
  EXPECT_GE(attempts, 3);
  EXPECT_TRUE(r.ended.empty());
  ASSERT_EQ(r.outages.size(), 1u);
  ASSERT_TRUE(r.outages[0].end);
  const double gap = between(r.outages[0].start, *r.outages[0].end);
  EXPECT_GT(gap, 2.0);  // from 1.9 s to the first frame after 4 s
  EXPECT_LT(gap, 3.0);
  EXPECT_GT(r.frames, 20u + 30u);
}

TEST(CameraProbe, TimesAreIso8601Utc) {
  const auto t = std::chrono::system_clock::time_point(std::chrono::milliseconds(1781913723456LL));
  EXPECT_EQ(toIso8601Utc(t), "2026-06-20T00:02:03.456Z");
}

// The real parts: a video file written with OpenCV, delivered at its own 15 fps.
TEST(CameraProbeOnRealSources, AVideoFileAtItsFrameRate) {
  test::TempDir dir;
  const std::string path = dir.file("clip.avi");
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15.0, cv::Size(96, 64));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 30; ++i) writer.write(cv::Mat(64, 96, CV_8UC3, cv::Scalar(8 * i, 80, 120)));
  }
  OpenCvSourceOptions o;
  o.spec = path;
  o.realTime = true;
  CameraProbeOptions po;
  po.duration = std::chrono::seconds(4);
  const auto r = CameraProbe(po).run(openOpenCvSource(o));
  EXPECT_EQ(r.frames, 30u);
  EXPECT_EQ(r.width, 96);
  EXPECT_EQ(r.height, 64);
  EXPECT_NE(r.ended.find("ended after 30 frames"), std::string::npos);
  EXPECT_LE(r.fps, 15.0 * 1.02);  // paced: never faster than the file
  EXPECT_GT(r.fps, 5.0);
  EXPECT_TRUE(r.outages.empty());
}

TEST(CameraProbeOnRealSources, AnImageFolder) {
  test::TempDir dir;
  for (int i = 0; i < 6; ++i)
    cv::imwrite(dir.file("f" + std::to_string(i) + ".png"), cv::Mat(12, 16, CV_8UC3, cv::Scalar(i * 40, 0, 0)));
  CameraProbeOptions po;
  po.duration = std::chrono::seconds(2);
  const auto r = CameraProbe(po).run(openFolderSource(dir.path(), 20.0, false));
  EXPECT_EQ(r.frames, 6u);
  EXPECT_EQ(r.width, 16);
  EXPECT_EQ(r.height, 12);
  EXPECT_LE(r.fps, 20.0 * 1.02);
  EXPECT_GT(r.fps, 5.0);
  EXPECT_NE(r.ended.find("no more images"), std::string::npos);
}

TEST(CameraProbeOnRealSources, TheSimulatedStation) {
  SimStationOptions so;
  auto station = std::make_shared<SimStation>(so);
  CameraProbeOptions po;
  po.duration = std::chrono::seconds(1);
  const auto r = CameraProbe(po).run(std::make_unique<SimCamera>(station));
  EXPECT_GT(r.frames, 1u);
  EXPECT_GT(r.width, 0);
  EXPECT_LE(r.fps, so.fps * 1.02);
  EXPECT_TRUE(r.ended.empty());
}

}  // namespace
}  // namespace vigil::hw
