// Zone alarms on the simulated station (issue: "every entry of a walking person into the
// band raised, no alarm while nobody is inside, over a 2-minute simulated run"). Frames are
// rendered for t = k / 15 s, k = 0..1800, at 320x240; the ground truth is the walkers'
// foot points (sim::bandVisits, PersonTruth::onBand). Two zones: the band painted as a
// polygon (its outline projected) and the band's FCM colour cluster restricted to a
// polygon 0.4 m wider than the band.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "vigil/hw/sim/sim_station.h"
#include "vigil/segment/fuzzy_cmeans.h"
#include "vigil/zones/occupancy.h"

namespace vigil::zones {
namespace {

constexpr double kFps = 15.0;
constexpr double kSeconds = 120.0;

std::vector<cv::Point2d> imagePolygon(const sim::SimScene& world, double margin, cv::Size size) {
  std::vector<cv::Point2d> quad;
  for (const Eigen::Vector2d& p : sim::bandInImage(world, margin)) quad.emplace_back(p.x(), p.y());
  return clipToImage(quad, size);
}

// The cluster of an FCM of the first frame that covers most of the band's pixels.
Zone bandCluster(const cv::Mat& frame, const sim::SimScene& world) {
  segment::FcmOptions o;
  o.clusters = 6;
  const segment::FcmResult r = segment::fuzzyCMeans(frame, o);
  Zone band;
  band.name = "yellow band";
  band.polygon = imagePolygon(world, 0.0, frame.size());
  const cv::Mat inBand = zoneMask(band, frame.size());
  std::vector<int> votes(r.centres.size(), 0);
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 0; x < frame.cols; ++x)
      if (inBand.at<std::uint8_t>(y, x)) ++votes[r.labels.at<std::uint8_t>(y, x)];
  Zone z;
  z.name = "band colour";
  z.kind = ZoneKind::ColourCluster;
  z.centres = r.centres;
  z.cluster = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  z.polygon = imagePolygon(world, 0.4, frame.size());
  return z;
}

bool someoneOnBand(const sim::SceneOptions& scene, long frame) {
  std::vector<sim::PersonTruth> people;
  sim::buildWalkers(scene, static_cast<double>(frame) / kFps, &people);
  for (const sim::PersonTruth& p : people)
    if (p.onBand) return true;
  return false;
}

TEST(StationZones, EveryBandEntryRaisesOneAlarmAndNoneWhileTheBandIsEmpty) {
  hw::SimStationOptions so;
  so.scene.seed = 1;
  so.scene.width = 320;
  so.scene.height = 240;
  so.fps = kFps;
  const hw::SimStation station(so);
  auto frameAt = [&](long k) {
    const auto t = station.start() + std::chrono::duration_cast<hw::Clock::duration>(
                                         std::chrono::duration<double>(k / kFps));
    return station.render(t, static_cast<std::uint64_t>(k) + 16);
  };
  const cv::Mat first = frameAt(0);
  CameraZones zones;
  zones.camera = "simulated station";
  zones.imageSize = first.size();
  Zone painted;
  painted.name = "yellow band";
  painted.polygon = imagePolygon(station.world(), 0.0, first.size());
  zones.zones = {painted, bandCluster(first, station.world())};
  OccupancyOptions options;
  OccupancyMonitor monitor(zones, options);

  const long frames = static_cast<long>(kSeconds * kFps);
  std::vector<ZoneEvent> events;
  for (long k = 0; k <= frames; ++k) {
    for (ZoneEvent& e : monitor.process(k == 0 ? first : frameAt(k), k / kFps)) events.push_back(std::move(e));
  }
  for (ZoneEvent& e : monitor.close(frames / kFps)) events.push_back(std::move(e));
  ASSERT_TRUE(monitor.ready());
  EXPECT_GT(cv::countNonZero(monitor.zoneMask(1)), 0.3 * cv::countNonZero(monitor.zoneMask(0)))
      << "the colour cluster should cover most of the band";

  const std::vector<sim::BandVisit> visits = sim::bandVisits(so.scene, kSeconds, kFps);
  ASSERT_GE(visits.size(), 8u);
  for (const sim::BandVisit& v : visits)
    std::cout << "visit: walker " << v.objectId << " frames " << v.firstFrame << ".." << v.lastFrame << "\n";
  for (const ZoneEvent& e : events)
    std::cout << toString(e.kind) << " " << e.zone << " track " << e.track << " frame " << e.frame
              << " foot (" << e.foot.x << ", " << e.foot.y << ")\n";

  for (int zone = 0; zone < 2; ++zone) {
    std::vector<const ZoneEvent*> enters, leaves;
    for (const ZoneEvent& e : events)
      if (e.zoneIndex == zone) (e.kind == ZoneEvent::Kind::Enter ? enters : leaves).push_back(&e);
    // No alarm while nobody is inside.
    for (const ZoneEvent* e : enters) {
      EXPECT_TRUE(someoneOnBand(so.scene, e->frame)) << zones.zones[zone].name << ": alarm at frame " << e->frame
                                                      << " while nobody is on the band";
      EXPECT_EQ(e->camera, "simulated station");
      EXPECT_FALSE(e->snapshot.empty());
    }
    // Every entry raised once, within a second.
    EXPECT_EQ(enters.size(), visits.size()) << zones.zones[zone].name;
    for (const sim::BandVisit& v : visits) {
      int raised = 0;
      for (const ZoneEvent* e : enters) raised += e->frame >= v.firstFrame && e->frame <= v.firstFrame + 15;
      EXPECT_EQ(raised, 1) << zones.zones[zone].name << ": visit from frame " << v.firstFrame;
    }
    // Each alarm ends once, within 1.5 s of the person stepping off.
    EXPECT_EQ(leaves.size(), enters.size()) << zones.zones[zone].name;
    for (const ZoneEvent* e : leaves) {
      bool near = false;
      for (const sim::BandVisit& v : visits) {
        const long end = v.lastFrame < 0 ? frames : v.lastFrame;
        near |= e->frame >= end && e->frame <= end + 23;
      }
      EXPECT_TRUE(near) << zones.zones[zone].name << ": leave at frame " << e->frame;
    }
  }
}

}  // namespace
}  // namespace vigil::zones
