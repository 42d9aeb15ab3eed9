// The station configuration: round trip, strict loading (corrupt, newer, unknown keys, wrong
// types, each named and refused), camera problems that leave the other cameras running,
// all-or-nothing saving; the rig factory: relays mapped to lights, an absent board, the
// simulated station commissioned from its own pictures.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <sstream>

#include "../usb/fake_relay_transport.h"
#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/hw/depth_source.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/hw/station/rig.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/hw/station/station_config.h"

namespace vigil::hw {
namespace {

using test::FakeRelayTransport;
using vigil::test::TempDir;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

CameraConfig relayCamera(std::vector<int> relays) {
  CameraConfig c;
  c.name = "platform 4";
  c.source.kind = SourceKind::Url;
  c.source.location = "rtsp://127.0.0.1:1/none";
  c.lights.kind = LightsKind::Dcttech;
  c.lights.serial = "ABCDE";
  c.lights.relays = std::move(relays);
  for (std::size_t k = 0; k < c.lights.relays.size(); ++k) {
    LightPlacement p;
    p.position = Eigen::Vector3d(k == 0 ? -0.8 : 0.8, 0.1, 0);
    c.placements.push_back(p);
  }
  return c;
}

std::string expectRefused(const std::string& json) {
  try {
    parseStationConfig(json, "station.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << json;
  return "";
}

TEST(StationConfig, RoundTripsEveryField) {
  StationConfig s = simulatedStation({"station", 5, 2, 640, 480, 15.0, true});
  s.cameras.push_back(relayCamera({3, 1}));
  s.cameras.back().zonesFile = "zones/platform4.json";
  s.cameras.back().aimDistanceM = 6.5;
  const StationConfig back = parseStationConfig(stationConfigJson(s), "test");
  EXPECT_EQ(stationConfigJson(back), stationConfigJson(s));
  ASSERT_EQ(back.cameras.size(), 3u);
  EXPECT_EQ(back.cameras[0].name, "simulated station");
  EXPECT_EQ(back.cameras[1].name, "simulated station (platform 2)");
  EXPECT_EQ(back.cameras[1].source.sim.seed, 6u);
  ASSERT_TRUE(back.cameras[0].calibration);
  EXPECT_TRUE(back.cameras[0].calibration->heightM);
  EXPECT_EQ(back.cameras[2].lights.relays, (std::vector<int>{3, 1}));
  EXPECT_TRUE(back.problems().empty());
}

TEST(StationConfig, CorruptNewerAndUnknownKeysAreNamedAndRefused) {
  EXPECT_NE(expectRefused("{\"version\": 1, \"cameras\": [").find("not a station file"), std::string::npos);
  EXPECT_NE(expectRefused("[1, 2]").find("top level"), std::string::npos);
  EXPECT_NE(expectRefused("{\"version\": 7, \"cameras\": []}").find("newer Vigil"), std::string::npos);
  const std::string good = stationConfigJson(simulatedStation({"station", 1, 1, 640, 480, 15.0, false}));
  std::string unknown = good;
  unknown.replace(unknown.find("\"settle_ms\""), 11, "\"settle_mss\"");
  const std::string u = expectRefused(unknown);
  EXPECT_NE(u.find("cameras[0]"), std::string::npos) << u;
  EXPECT_NE(u.find("settle_mss"), std::string::npos) << u;
  std::string type = good;
  type.replace(type.find("\"settle_ms\": 100"), 16, "\"settle_ms\": \"a\"");
  EXPECT_NE(expectRefused(type).find("cameras[0].settle_ms: must be a whole number"), std::string::npos);
  EXPECT_NE(expectRefused("{\"version\": 1, \"cameras\": []}").find("at least one camera"), std::string::npos);
  std::string url = stationConfigJson(StationConfig{"x", {relayCamera({1, 2})}, ""});
  url.replace(url.find("rtsp://"), 7, "ftp://");
  EXPECT_NE(expectRefused(url).find("not an rtsp://"), std::string::npos);
}

TEST(StationConfig, CameraProblemsNameTheCameraAndLeaveTheOthers) {
  StationConfig s = simulatedStation({"station", 1, 1, 640, 480, 15.0, false});
  s.cameras.push_back(relayCamera({2, 2}));
  CameraConfig missing = relayCamera({1, 2});
  missing.name = "platform 5";
  missing.placements.pop_back();
  s.cameras.push_back(missing);
  EXPECT_TRUE(s.cameraProblems(0).empty());
  ASSERT_EQ(s.cameraProblems(1).size(), 1u);
  EXPECT_NE(s.cameraProblems(1)[0].find("relay 2 is given to two lights"), std::string::npos);
  ASSERT_EQ(s.cameraProblems(2).size(), 1u);
  EXPECT_NE(s.cameraProblems(2)[0].find("light 2 has no position"), std::string::npos);
  // Loading still works: the problems belong to the cameras, not the file.
  EXPECT_EQ(parseStationConfig(stationConfigJson(s), "t").problems().size(), 2u);
  EXPECT_THROW(openRig(s.cameras[1]), InputError);
}

TEST(StationConfig, SavingIsAllOrNothingAndOwnerOnly) {
  TempDir dir;
  const std::string path = dir.file("station.json");
  const StationConfig s = simulatedStation({"station", 1, 1, 640, 480, 15.0, false});
  saveStationConfig(s, path);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(loadStationConfig(path).cameras.size(), 1u);
  const std::string before = readFile(path);
  EXPECT_THROW(saveStationConfig(s, dir.file("no/such/folder/station.json")), OutputError);
  // A refused file is not touched when loading fails.
  writeFile(dir.file("bad.json"), "{\"version\": 99}");
  EXPECT_THROW(loadStationConfig(dir.file("bad.json")), InputError);
  EXPECT_EQ(readFile(dir.file("bad.json")), "{\"version\": 99}");
  EXPECT_EQ(readFile(path), before);
  EXPECT_THROW(loadStationConfig(dir.file("absent.json")), InputError);
}

TEST(Rig, RelaysAreMappedToLightsAndAnAbsentBoardIsNamed) {
  auto usb = std::make_shared<FakeRelayTransport>();
  auto board = usb->add("ABCDE", 4, "1-2");
  CameraConfig c = relayCamera({3, 1});
  c.source.kind = SourceKind::Folder;
  TempDir dir;
  c.source.location = dir.path();
  cv::imwrite(dir.file("a.png"), cv::Mat(48, 64, CV_8UC3, cv::Scalar(20, 20, 20)));
  RigDevices devices;
  devices.usb = [usb] { return usb; };
  {
    std::unique_ptr<Rig> rig = openRig(c, devices);
    ASSERT_NE(rig->lights(), nullptr);
    EXPECT_EQ(rig->lights()->lightCount(), 2);
    rig->lights()->set(1, true);
    EXPECT_EQ(board->state, 0b100);  // light 1 is relay 3
    rig->lights()->set(2, true);
    EXPECT_EQ(board->state, 0b101);
    EXPECT_EQ(rig->lights()->states(), (std::vector<bool>{true, true}));
    EXPECT_EQ(rig->lightSources().size(), 2u);
    EXPECT_TRUE(rig->lightSources()[0].isNear());
    EXPECT_EQ(rig->simulation(), nullptr);
  }
  EXPECT_EQ(board->state, 0);  // a rig let go leaves every light off
  c.lights.serial = "ZZZZZ";
  try {
    openRig(c, devices);
    FAIL() << "an absent board must be refused";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("platform 4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ZZZZZ"), std::string::npos) << e.what();
  }
  c.lights.serial = "ABCDE";
  c.lights.relays = {1, 5};
  EXPECT_THROW(openRig(c, devices), DeviceError);  // the board has 4 relays
}

TEST(SimulatedStation, IsCommissionedFromItsOwnPicturesNotItsTruth) {
  const StationConfig s = simulatedStation({"station", 3, 1, 640, 480, 15.0, true});
  const CameraConfig& c = s.cameras.front();
  ASSERT_TRUE(c.calibration);
  sim::SceneOptions o;
  o.seed = 3;
  o.width = 640;
  o.height = 480;
  const sim::SimScene truth = sim::buildScene(o);
  const CameraCalibration live = c.calibration->scaledTo(640, 480);
  // Close to the truth but not copied from it: found in the picture.
  EXPECT_NEAR(live.focalPx, truth.camera.intrinsics().fx, 0.03 * truth.camera.intrinsics().fx);
  EXPECT_NE(live.focalPx, truth.camera.intrinsics().fx);
  EXPECT_GE(c.calibration->acceptedVps.size(), 2u);
  EXPECT_NEAR(*c.calibration->heightM, truth.camera.centre().z() - *sim::floorLevel(o.kind), 0.006);
  EXPECT_GT(c.aimDistanceM, 1.0);
  ASSERT_EQ(c.placements.size(), 2u);
  std::unique_ptr<Rig> rig = openRig(c);
  ASSERT_NE(rig->simulation(), nullptr);
  EXPECT_EQ(rig->camera().name(), "simulated station");
  EXPECT_TRUE(rig->camera().grab(std::chrono::milliseconds(2000)).has_value());
  const StationConfig bare = simulatedStation({"station", 3, 1, 640, 480, 15.0, false});
  EXPECT_FALSE(bare.cameras.front().calibration);
}

}  // namespace
}  // namespace vigil::hw

namespace vigil::hw {
namespace {

// A camera's depth sensor in the station file: kept through a round trip, opened on a
// simulated station of its own (the camera hung for it), refused with its reason otherwise.
TEST(StationConfig, ADepthSensorIsKeptAndOpened) {
  StationConfig s = simulatedStation({"station", 2, 1, 640, 480, 15.0, false});
  CameraConfig& c = s.cameras.front();
  c.depth = DepthConfig{};
  EXPECT_EQ(s.cameraProblems(0).size(), 1u);  // a simulated sensor needs the camera hung for it
  EXPECT_THROW(openCameraDepth(c), InputError);
  c.source.sim.depthMount = true;
  EXPECT_TRUE(s.cameraProblems(0).empty());
  c.depth->translation = Eigen::Vector3d(0.025, 0, 0);
  const StationConfig back = parseStationConfig(stationConfigJson(s), "t");
  EXPECT_EQ(stationConfigJson(back), stationConfigJson(s));
  ASSERT_TRUE(back.cameras.front().depth);
  EXPECT_TRUE(back.cameras.front().source.sim.depthMount);
  std::unique_ptr<DepthSource> depth = openCameraDepth(back.cameras.front());
  std::optional<DepthFrame> frame;
  for (int k = 0; k < 20 && !frame; ++k) frame = depth->grab(std::chrono::milliseconds(250));
  ASSERT_TRUE(frame);
  EXPECT_GT(frame->validCount(), 1000);
  // A folder sensor without a folder is refused when the file is read.
  std::string bad = stationConfigJson(s);
  // Keys are written in name order: the camera's "depth" comes before its lights and source.
  bad.replace(bad.find("\"kind\": \"sim\""), 13, "\"kind\": \"folder\"");
  EXPECT_THROW(parseStationConfig(bad, "t"), InputError);
}

}  // namespace
}  // namespace vigil::hw
