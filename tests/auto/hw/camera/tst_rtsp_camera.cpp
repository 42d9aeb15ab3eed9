// The OpenCV source against a real RTSP server (GStreamer's, serving 1280x720 frames of the
// simulated station at 15 fps), inside the camera health wrapper: frames flow; the server is
// killed and started again on the same port, and the camera reports the outage (offline from
// its last frame, within 1 s of the kill) and comes back on its own within 5 s of the
// server's return, with offline and online events carrying those times.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <atomic>
#include <thread>

#include "rtsp_fixture.h"
#include "temp_dir.h"
#include "vigil/hw/camera/camera_health.h"
#include "vigil/hw/camera_sources.h"
#include "vigil/hw/sim/render_set.h"

namespace vigil::hw {
namespace {

using std::chrono::milliseconds;

double secondsBetween(WallClock::time_point a, WallClock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

template <typename F>
bool waitFor(F&& condition, milliseconds limit) {
  const auto until = Clock::now() + limit;
  while (Clock::now() < until) {
    if (condition()) return true;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return condition();
}

TEST(RtspCamera, OutageReportedAndTheCameraComesBackOnItsOwn) {
  test::TempDir dir;
  {  // one picture of the station, looped by the server
    sim::SceneOptions o;
    o.kind = sim::SceneKind::Station;
    o.width = 1280;
    o.height = 720;
    ASSERT_TRUE(cv::imwrite(dir.file("frame.png"), sim::renderSet(o).ambient));
  }
  test::RtspFixture server(dir.path(), 15);
  server.start();
  OpenCvSourceOptions o;
  o.spec = server.url();
  o.openTimeout = milliseconds(3000);
  o.maxReconnects = 0;  // the health wrapper reopens it
  MonitoredCamera camera("platform camera", openOpenCvSource(o), [o] { return openOpenCvSource(o); });
  std::mutex eventsMutex;
  std::vector<CameraEvent> events;
  camera.setEventListener([&](const CameraEvent& e) {
    std::lock_guard<std::mutex> lock(eventsMutex);
    events.push_back(e);
  });
  std::atomic<bool> stop{false};
  std::atomic<int> size{0};
  std::thread reader([&] {
    while (!stop) {
      const auto f = camera.grab(milliseconds(200));
      if (f) size = f->image.cols * 10000 + f->image.rows;
    }
  });
  struct Join {
    std::atomic<bool>& stop;
    std::thread& t;
    ~Join() { stop = true, t.join(); }
  } join{stop, reader};

  ASSERT_TRUE(waitFor([&] { return camera.health().frames >= 15; }, milliseconds(10000)));
  EXPECT_EQ(size.load(), 1280 * 10000 + 720);
  server.kill();
  const auto killed = WallClock::now();
  ASSERT_TRUE(waitFor([&] { return !camera.health().online; }, milliseconds(3000))) << "noticed";
  std::this_thread::sleep_for(milliseconds(1500));
  server.start();
  const auto back = WallClock::now();
  ASSERT_TRUE(waitFor([&] { return camera.health().online; }, milliseconds(5000)))
      << "back within 5 s of the server's return";
  const CameraHealth h = camera.health();
  ASSERT_EQ(h.outages.size(), 1u);
  ASSERT_TRUE(h.outages[0].end);
  const double startError = secondsBetween(killed, h.outages[0].start);
  const double backAfter = secondsBetween(back, *h.outages[0].end);
  std::cout << "outage start " << startError << " s from the kill; back " << backAfter
            << " s after the server returned; " << h.reconnects << " reconnect(s)\n";
  EXPECT_LT(std::abs(startError), 1.0);
  EXPECT_GT(backAfter, 0.0);
  EXPECT_LE(backAfter, 5.0);
  EXPECT_GE(h.reconnects, 1);
  std::lock_guard<std::mutex> lock(eventsMutex);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, CameraEvent::Kind::Offline);
  EXPECT_EQ(events[0].atUtc, h.outages[0].start);
  EXPECT_EQ(events[1].kind, CameraEvent::Kind::Online);
  EXPECT_EQ(events[1].atUtc, *h.outages[0].end);
}

}  // namespace
}  // namespace vigil::hw
