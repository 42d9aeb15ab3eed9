// A camera's zones file as its station entry names it: resolved against the station file's
// folder (or absolute), and each way it cannot be used named with the camera and the file:
// missing, not a zones file, drawn on a picture of another shape. A camera naming none has
// no problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "temp_dir.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/hw/station/station_config.h"
#include "vigil/hw/station/station_zones.h"
#include "vigil/zones/zone.h"

namespace vigil::hw {
namespace {

using vigil::test::TempDir;

zones::CameraZones oneZone(cv::Size size) {
  zones::CameraZones z;
  z.camera = "simulated station";
  z.imageSize = size;
  zones::Zone zone;
  zone.name = "edge";
  zone.polygon = {{0, 0}, {static_cast<double>(size.width), 0}, {0, static_cast<double>(size.height)}};
  z.zones.push_back(zone);
  return z;
}

StationConfig stationIn(const TempDir& dir) {
  StationConfig s = simulatedStation({"station", 1, 2, 640, 480, 15.0, false});
  s.path = dir.file("station.json");
  return s;
}

TEST(StationZones, RelativePathsAreTheStationFoldersAndAbsoluteOnesStay) {
  TempDir dir;
  StationConfig s = stationIn(dir);
  EXPECT_EQ(resolvedZonesFile(s, s.cameras[0]), "");  // names none
  s.cameras[0].zonesFile = "zones/../zones/platform.json";
  EXPECT_EQ(resolvedZonesFile(s, s.cameras[0]), dir.path() + "/zones/platform.json");
  s.cameras[1].zonesFile = "/elsewhere/z.json";
  EXPECT_EQ(resolvedZonesFile(s, s.cameras[1]), "/elsewhere/z.json");
  s.path.clear();  // not read from a file: the working folder's
  EXPECT_EQ(resolvedZonesFile(s, s.cameras[0]), "zones/platform.json");
}

TEST(StationZones, AMissingCorruptOrMisshapenFileIsNamedWithItsCamera) {
  TempDir dir;
  StationConfig s = stationIn(dir);
  EXPECT_TRUE(zonesFileProblems(s).empty());
  s.cameras[1].zonesFile = "platform2.json";
  const std::string missing = zonesFileProblem(s, 1);
  EXPECT_NE(missing.find("camera \"" + s.cameras[1].name + "\""), std::string::npos) << missing;
  EXPECT_NE(missing.find("\"platform2.json\" does not exist"), std::string::npos) << missing;
  EXPECT_EQ(zonesFileProblem(s, 0), "");

  const std::string file = dir.file("platform2.json");
  std::ofstream(file) << "{\"format\": \"vigil-zones\", \"version\": 1, \"zones\": [";
  const std::string corrupt = zonesFileProblem(s, 1);
  EXPECT_NE(corrupt.find("is not a valid zones file"), std::string::npos) << corrupt;
  std::ofstream(file, std::ios::trunc) << "{\"cameras\": []}";  // a station file given by mistake
  EXPECT_NE(zonesFileProblem(s, 1).find("is not a valid zones file"), std::string::npos);

  zones::saveZones(oneZone({320, 240}), file);  // the camera's shape at half size: scaled, good
  EXPECT_EQ(zonesFileProblem(s, 1), "");
  EXPECT_TRUE(zonesFileProblems(s).empty());
  zones::saveZones(oneZone({320, 180}), file);  // 16:9 on a 4:3 camera
  const std::string shape = zonesFileProblem(s, 1);
  EXPECT_NE(shape.find("another shape than the camera's 640x480"), std::string::npos) << shape;
  ASSERT_EQ(zonesFileProblems(s).size(), 1u);

  s.cameras[1].zonesFile = dir.path();  // a folder
  EXPECT_NE(zonesFileProblem(s, 1).find("is a folder"), std::string::npos);
}

}  // namespace
}  // namespace vigil::hw
