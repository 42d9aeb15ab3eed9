// The camera health wrapper on a scripted source: frames counted, dropped frames from the
// source's sequence, an outage when the source fails (offline from its last frame, events
// offline then online), reopening with back-off until it works, and a camera absent at start.
#include <gtest/gtest.h>
#include <atomic>
#include <thread>

#include "vigil/core/error.h"
#include "vigil/hw/camera/camera_health.h"
#include "vigil/hw/device_error.h"

namespace vigil::hw {
namespace {

using std::chrono::milliseconds;

// 100 fps; fails (DeviceError) once `failAfter` frames were delivered; skips a sequence
// number every `skipEvery` frames.
class ScriptedSource : public FrameSource {
 public:
  int failAfter = -1, skipEvery = 0, delivered = 0;
  std::uint64_t seq = 0;
  std::string name() const override { return "scripted"; }
  double nominalFps() const override { return 100; }
  std::optional<Frame> grab(milliseconds) override {
    if (failAfter >= 0 && delivered >= failAfter) throw DeviceError("stream lost");
    std::this_thread::sleep_for(milliseconds(10));
    Frame f;
    f.image = cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(9));
    f.exposure = Clock::now();
    ++seq;
    if (skipEvery > 0 && delivered % skipEvery == skipEvery - 1) ++seq;
    f.sequence = seq;
    ++delivered;
    return f;
  }
};

CameraHealthOptions quick() {
  CameraHealthOptions o;
  o.minGap = milliseconds(150);
  o.firstBackoff = milliseconds(20);
  o.maxBackoff = milliseconds(80);
  return o;
}

TEST(CameraHealth, CountsFramesRateAndDroppedFrames) {
  auto source = std::make_unique<ScriptedSource>();
  source->skipEvery = 5;
  MonitoredCamera camera("platform 1", std::move(source), {}, quick());
  EXPECT_FALSE(camera.health().online);
  EXPECT_EQ(camera.health().lastFrameAgeMs, -1.0);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(camera.grab(milliseconds(100)));
  const CameraHealth h = camera.health();
  EXPECT_TRUE(h.online);
  EXPECT_EQ(h.frames, 20u);
  EXPECT_EQ(h.dropped, 4u) << "frames 5, 10, 15 and 20 each come one number late";
  EXPECT_GT(h.fps, 40.0);
  EXPECT_LT(h.fps, 110.0);
  EXPECT_GE(h.lastFrameAgeMs, 0.0);
  EXPECT_LT(h.lastFrameAgeMs, 100.0);
  EXPECT_TRUE(h.outages.empty());
}

TEST(CameraHealth, AnOutageIsRecordedAndTheCameraComesBackOnItsOwn) {
  std::atomic<int> attempts{0};
  std::atomic<bool> serverBack{false};
  auto first = std::make_unique<ScriptedSource>();
  first->failAfter = 10;
  MonitoredCamera camera("platform 2", std::move(first), [&]() -> std::unique_ptr<FrameSource> {
    ++attempts;
    if (!serverBack) throw DeviceError("connection refused");
    return std::make_unique<ScriptedSource>();
  }, quick());
  std::vector<CameraEvent> events;
  camera.setEventListener([&](const CameraEvent& e) { events.push_back(e); });
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(camera.grab(milliseconds(100)));
  const auto lastFrame = WallClock::now();
  const auto until = Clock::now() + milliseconds(400);
  while (Clock::now() < until) EXPECT_FALSE(camera.grab(milliseconds(50)));
  CameraHealth h = camera.health();
  EXPECT_FALSE(h.online);
  ASSERT_TRUE(h.offlineSince);
  EXPECT_LT(std::chrono::abs(*h.offlineSince - lastFrame), milliseconds(30)) << "offline since its last frame";
  EXPECT_EQ(h.lastError, "connection refused");
  EXPECT_GE(attempts.load(), 3) << "reopened with back-off";
  EXPECT_LE(attempts.load(), 12) << "but not in a busy loop";
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, CameraEvent::Kind::Offline);
  EXPECT_EQ(events[0].atUtc, *h.offlineSince);
  serverBack = true;
  const auto backAt = WallClock::now();
  std::optional<Frame> f;
  for (int i = 0; i < 50 && !f; ++i) f = camera.grab(milliseconds(50));
  ASSERT_TRUE(f) << "back on its own";
  h = camera.health();
  EXPECT_TRUE(h.online);
  EXPECT_FALSE(h.offlineSince);
  EXPECT_EQ(h.reconnects, 1);
  ASSERT_EQ(h.outages.size(), 1u);
  ASSERT_TRUE(h.outages[0].end);
  EXPECT_LT(*h.outages[0].end - backAt, milliseconds(200)) << "within the longest back-off";
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].kind, CameraEvent::Kind::Online);
  EXPECT_EQ(events[1].atUtc, *h.outages[0].end);
  EXPECT_STREQ(toString(events[1].kind), "online");
}

TEST(CameraHealth, ACameraAbsentAtStartIsOfflineUntilItAnswers) {
  bool plugged = false;
  MonitoredCamera camera("usb 0", nullptr, [&]() -> std::unique_ptr<FrameSource> {
    if (!plugged) throw DeviceError("camera 0 does not exist");
    return std::make_unique<ScriptedSource>();
  }, quick());
  const auto until = Clock::now() + milliseconds(250);
  while (Clock::now() < until) EXPECT_FALSE(camera.grab(milliseconds(50)));
  EXPECT_FALSE(camera.health().online);
  ASSERT_EQ(camera.health().outages.size(), 1u);
  plugged = true;
  std::optional<Frame> f;
  for (int i = 0; i < 20 && !f; ++i) f = camera.grab(milliseconds(50));
  ASSERT_TRUE(f);
  EXPECT_TRUE(camera.health().online);
  EXPECT_THROW(MonitoredCamera("x", nullptr, {}), InputError);
  EXPECT_THROW(MonitoredCamera("", std::make_unique<ScriptedSource>(), {}), InputError);
}

// The capture sequence's grabExposedAfter goes through to the source (which may skip stale
// frames without delivering them), counted like any frame.
TEST(CameraHealth, GrabExposedAfterReachesTheSource) {
  MonitoredCamera camera("platform 3", std::make_unique<ScriptedSource>(), {}, quick());
  int discarded = 0;
  const auto notBefore = Clock::now() + milliseconds(35);
  const auto f = camera.grabExposedAfter(notBefore, milliseconds(500), &discarded);
  ASSERT_TRUE(f);
  EXPECT_GE(f->exposure, notBefore);
  EXPECT_GE(discarded, 2);
  EXPECT_EQ(camera.health().frames, 1u);
}

}  // namespace
}  // namespace vigil::hw
