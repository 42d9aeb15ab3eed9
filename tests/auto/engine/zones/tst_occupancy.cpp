// Zone occupancy on synthetic streams: a noisy still background and rectangular "people"
// walking past, into and out of a painted zone, with one-frame drop-outs.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"
#include "vigil/zones/occupancy.h"

namespace vigil::zones {
namespace {

constexpr int kW = 320, kH = 240;

CameraZones boxZone() {
  CameraZones z;
  z.camera = "test camera";
  z.imageSize = {kW, kH};
  Zone zone;
  zone.name = "edge";
  zone.polygon = {{100, 150}, {200, 150}, {200, 220}, {100, 220}};
  z.zones = {zone};
  return z;
}

struct Walker {
  double x0, speed, footY;
  int from, to;   // frames during which the person is in the picture
  int dropEvery;  // not drawn on every dropEvery-th frame (0 = never)
};

cv::Mat frame(int k, const std::vector<Walker>& walkers) {
  cv::Mat f(kH, kW, CV_8UC3, cv::Scalar(100, 105, 110));
  cv::RNG rng(static_cast<std::uint64_t>(k) + 1);
  cv::Mat noise(kH, kW, CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2.5);
  cv::Mat f16;
  f.convertTo(f16, CV_16SC3);
  f16 += noise;
  f16.convertTo(f, CV_8UC3);
  for (const Walker& w : walkers) {
    if (k < w.from || k > w.to || (w.dropEvery > 0 && k % w.dropEvery == 0)) continue;
    const double cx = w.x0 + w.speed * (k - w.from);
    cv::rectangle(f, cv::Rect(static_cast<int>(cx) - 6, static_cast<int>(w.footY) - 40, 12, 40),
                  cv::Scalar(40, 60, 170), cv::FILLED);
  }
  return f;
}

std::vector<ZoneEvent> run(const std::vector<Walker>& walkers, int frames, OccupancyMonitor& m) {
  std::vector<ZoneEvent> events;
  for (int k = 0; k < frames; ++k)
    for (ZoneEvent& e : m.process(frame(k, walkers), k / 15.0)) events.push_back(std::move(e));
  for (ZoneEvent& e : m.close(frames / 15.0)) events.push_back(std::move(e));
  return events;
}

TEST(Occupancy, OneWalkThroughIsOneEnterAndOneLeave) {
  OccupancyMonitor m(boxZone());
  // Foot at y = 200, centre from x = 20 at frame 40, 3 px per frame: inside x 100..200 from
  // frame 40 + 27 to 40 + 60.
  const auto events = run({{20, 3, 200, 40, 160, 0}}, 170, m);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, ZoneEvent::Kind::Enter);
  EXPECT_EQ(events[0].zone, "edge");
  EXPECT_EQ(events[0].camera, "test camera");
  EXPECT_GE(events[0].frame, 67);
  EXPECT_LE(events[0].frame, 70);
  EXPECT_NEAR(events[0].foot.y, 200, 2.0);
  EXPECT_EQ(events[0].snapshot.size(), cv::Size(kW, kH));
  EXPECT_EQ(events[1].kind, ZoneEvent::Kind::Leave);
  EXPECT_EQ(events[1].track, events[0].track);
  EXPECT_GE(events[1].frame, 101);
  EXPECT_LE(events[1].frame, 101 + 10);
}

TEST(Occupancy, PassingOutsideTheZoneRaisesNothing) {
  OccupancyMonitor m(boxZone());
  // Feet at y = 235 (below the zone) and y = 140 (above it): the bodies cross the zone's
  // pixels but the feet never do.
  const auto events = run({{20, 3, 235, 40, 160, 0}, {300, -3, 140, 40, 160, 0}}, 170, m);
  EXPECT_TRUE(events.empty()) << events.size() << " events, first at frame " << events[0].frame;
}

TEST(Occupancy, DropOutsInsideDoNotRaiseASecondAlarm) {
  OccupancyMonitor m(boxZone());
  // Walks in slowly, stays, is missed on every 4th frame, walks out.
  const auto events = run({{60, 1, 200, 40, 260, 4}}, 270, m);
  int enters = 0, leaves = 0;
  for (const ZoneEvent& e : events) (e.kind == ZoneEvent::Kind::Enter ? enters : leaves) += 1;
  EXPECT_EQ(enters, 1);
  EXPECT_EQ(leaves, 1);
}

TEST(Occupancy, TwoPeopleEnteringAreTwoAlarms) {
  OccupancyMonitor m(boxZone());
  const auto events = run({{20, 3, 200, 40, 160, 0}, {300, -3, 180, 90, 200, 0}}, 220, m);
  int enters = 0;
  for (const ZoneEvent& e : events) enters += e.kind == ZoneEvent::Kind::Enter;
  EXPECT_EQ(enters, 2);
}

TEST(Occupancy, NoAlarmDuringTheWarmUp) {
  OccupancyOptions o;
  o.warmupFrames = 60;
  OccupancyMonitor m(boxZone(), o);
  const auto events = run({{140, 0.2, 200, 0, 50, 0}}, 50, m);  // inside from the start
  EXPECT_TRUE(events.empty());
  EXPECT_FALSE(m.ready());
}

TEST(Occupancy, BadFramesAndOptions) {
  OccupancyMonitor m(boxZone());
  EXPECT_THROW(m.process(cv::Mat(), 0.0), InputError);
  m.process(frame(0, {}), 0.0);
  EXPECT_THROW(m.process(cv::Mat(10, 10, CV_8UC3, cv::Scalar(0)), 0.1), InputError);
  EXPECT_THROW(m.process(cv::Mat(kH, kW, CV_16UC3, cv::Scalar(0)), 0.1), InputError);
  OccupancyOptions o;
  o.enterFrames = 0;
  EXPECT_THROW((OccupancyMonitor{boxZone(), o}), InputError);
  CameraZones bad = boxZone();
  bad.zones[0].polygon = {{100, 100}, {200, 200}, {200, 100}, {100, 200}};
  EXPECT_THROW(OccupancyMonitor{bad}, InputError);
  // Zones drawn at another size with the same aspect ratio are scaled; another ratio is refused.
  OccupancyMonitor wide(boxZone());
  EXPECT_THROW(wide.process(cv::Mat(240, 400, CV_8UC3, cv::Scalar(0)), 0.0), InputError);
}

}  // namespace
}  // namespace vigil::zones
