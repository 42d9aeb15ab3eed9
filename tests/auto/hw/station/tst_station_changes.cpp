// A station configuration's changes in words, for the audit trail: one per changed field,
// old -> new, none when nothing changed.
#include <gtest/gtest.h>

#include "vigil/hw/station/simulated_station.h"
#include "vigil/hw/station/station_changes.h"

namespace vigil::hw {
namespace {

StationConfig twoCameras() {
  SimulatedStationRequest r;
  r.cameras = 2;
  r.calibrate = false;
  return simulatedStation(r);
}

TEST(StationChanges, NothingChangedSaysNothing) {
  const StationConfig s = twoCameras();
  EXPECT_TRUE(stationChanges(s, s).empty());
}

TEST(StationChanges, EachChangedFieldInWords) {
  const StationConfig before = twoCameras();
  StationConfig after = before;
  CameraConfig& cam = after.cameras[1];
  ASSERT_GE(cam.placements.size(), 2u);
  cam.placements[1].position = before.cameras[1].placements[1].position + Eigen::Vector3d(0.1, 0, 0);
  cam.settleMs = 180;
  cam.source.kind = SourceKind::Url;
  cam.source.location = "rtsp://10.0.0.7/stream1";
  cam.lights.kind = LightsKind::Dcttech;
  cam.lights.serial = "AB12C";
  cam.lights.relays = {3, 1};
  const std::vector<StationChange> changes = stationChanges(before, after);
  auto find = [&](const std::string& what) -> const StationChange* {
    for (const StationChange& c : changes)
      if (c.what == "cam " + cam.name + ": " + what) return &c;
    return nullptr;
  };
  const StationChange* position = find("light 2 position");
  ASSERT_NE(position, nullptr);
  EXPECT_EQ(position->before, vectorText(before.cameras[1].placements[1].position));
  EXPECT_EQ(position->after, vectorText(cam.placements[1].position));
  ASSERT_NE(find("settle time"), nullptr);
  EXPECT_EQ(find("settle time")->before, std::to_string(before.cameras[1].settleMs) + " ms");
  EXPECT_EQ(find("settle time")->after, "180 ms");
  ASSERT_NE(find("source"), nullptr);
  EXPECT_EQ(find("source")->after, "url rtsp://10.0.0.7/stream1");
  ASSERT_NE(find("lights"), nullptr);
  EXPECT_EQ(find("lights")->after, "dcttech serial AB12C");
  ASSERT_NE(find("light 1 relay"), nullptr);
  EXPECT_EQ(find("light 1 relay")->before, "none");
  EXPECT_EQ(find("light 1 relay")->after, "relay 3");
  EXPECT_EQ(find("light 1 position"), nullptr);  // unchanged
  EXPECT_EQ(changes.size(), 6u);
  for (const StationChange& c : changes) EXPECT_EQ(c.what.rfind("cam " + cam.name, 0), 0u) << c.what;
}

TEST(StationChanges, NumbersAndCalibrationAreWordedPlainly) {
  EXPECT_EQ(vectorText(Eigen::Vector3d(0.8, 0.1, -0.0)), "(0.8, 0.1, 0)");
  EXPECT_EQ(calibrationText(std::nullopt), "none");
  CameraCalibration c;
  c.focalPx = 612.25;
  c.cx = 319.5, c.cy = 239.5;
  c.width = 640, c.height = 480;
  c.heightM = 3.1;
  c.acceptedBy = "tech";
  EXPECT_EQ(calibrationText(c), "f 612.25 px, principal point (319.5, 239.5), 640x480, height 3.1 m, 0 VPs, by tech");
  const StationConfig before = twoCameras();
  StationConfig after = before;
  after.cameras.pop_back();
  const auto changes = stationChanges(before, after);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].after, "removed");
}

}  // namespace
}  // namespace vigil::hw
