// Zones files: round trip, and every invalid polygon or field rejected with a clear error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/zones/zone.h"

namespace vigil::zones {
namespace {

CameraZones sample() {
  CameraZones z;
  z.camera = "platform 2";
  z.imageSize = {640, 480};
  Zone band;
  band.name = "yellow band";
  band.polygon = {{100, 479}, {300, 200}, {320, 200}, {200, 480}};
  Zone colour;
  colour.name = "band colour";
  colour.kind = ZoneKind::ColourCluster;
  colour.centres = {{20, 180, 200}, {90, 90, 90}, {30, 30, 40}};
  colour.cluster = 0;
  colour.polygon = {{0, 0}, {640, 0}, {640, 480}, {0, 480}};
  z.zones = {band, colour};
  return z;
}

std::string errorOf(const CameraZones& z) {
  try {
    z.check();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ZoneFile, RoundTripKeepsEveryField) {
  const CameraZones z = sample();
  const CameraZones back = parseZones(zonesToJson(z));
  EXPECT_EQ(back.camera, "platform 2");
  EXPECT_EQ(back.imageSize, cv::Size(640, 480));
  ASSERT_EQ(back.zones.size(), 2u);
  EXPECT_EQ(back.zones[0].polygon, z.zones[0].polygon);
  EXPECT_EQ(back.zones[1].kind, ZoneKind::ColourCluster);
  EXPECT_EQ(back.zones[1].cluster, 0);
  EXPECT_EQ(back.zones[1].centres, z.zones[1].centres);

  vigil::test::TempDir dir;
  const std::string path = dir.file("zones.json");
  saveZones(z, path);
  EXPECT_EQ(loadZones(path).zones[0].name, "yellow band");
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  // Owner-only, whatever the umask, also when saved again over a file of another mode.
  namespace fs = std::filesystem;
  const fs::perms ownerOnly = fs::perms::owner_read | fs::perms::owner_write;
  EXPECT_EQ(fs::status(path).permissions(), ownerOnly);
  fs::permissions(path, fs::perms::all);
  saveZones(z, path);
  EXPECT_EQ(fs::status(path).permissions(), ownerOnly);
}

TEST(ZoneFile, SelfIntersectingPolygonIsRejected) {
  CameraZones z = sample();
  z.zones[0].polygon = {{100, 100}, {200, 200}, {200, 100}, {100, 200}};  // a bow tie
  EXPECT_NE(errorOf(z).find("crosses itself"), std::string::npos) << errorOf(z);
  EXPECT_NE(errorOf(z).find("yellow band"), std::string::npos);
  EXPECT_EQ(firstSelfIntersection(z.zones[0].polygon), std::make_pair(0, 2));
  // A spike folding back along its own edge touches itself too.
  z.zones[0].polygon = {{100, 100}, {200, 100}, {150, 100}, {150, 200}};
  EXPECT_NE(errorOf(z).find("crosses itself"), std::string::npos) << errorOf(z);
}

TEST(ZoneFile, OutOfImageAndDegeneratePolygonsAreRejected) {
  CameraZones z = sample();
  z.zones[0].polygon[1] = {641, 200};
  EXPECT_NE(errorOf(z).find("outside the 640×480 image"), std::string::npos) << errorOf(z);
  z.zones[0].polygon[1] = {300, -1};
  EXPECT_NE(errorOf(z).find("vertex 2"), std::string::npos) << errorOf(z);
  z.zones[0].polygon = {{1, 1}, {2, 2}};
  EXPECT_NE(errorOf(z).find("at least 3 vertices"), std::string::npos);
  z.zones[0].polygon = {{1, 1}, {2, 2}, {3, 3}};
  EXPECT_FALSE(errorOf(z).empty());  // collinear: no area
  z.zones[0].polygon = {{1, 1}, {1, 1}, {3, 3}, {1, 5}};
  EXPECT_NE(errorOf(z).find("same point"), std::string::npos);
  z.zones[0].polygon = {{1, 1}, {std::nan(""), 2}, {3, 3}};
  EXPECT_NE(errorOf(z).find("not a number"), std::string::npos);
}

TEST(ZoneFile, NamesClustersAndSizesAreChecked) {
  CameraZones z = sample();
  z.zones[1].name = "yellow band";
  EXPECT_NE(errorOf(z).find("two zones are named"), std::string::npos);
  z = sample();
  z.zones[1].cluster = 3;
  EXPECT_NE(errorOf(z).find("not one of the 3 centres"), std::string::npos) << errorOf(z);
  z = sample();
  z.zones[1].centres[1][2] = 300;
  EXPECT_FALSE(errorOf(z).empty());
  z = sample();
  z.zones[0].name.clear();
  EXPECT_FALSE(errorOf(z).empty());
  z = sample();
  z.imageSize = {0, 480};
  EXPECT_FALSE(errorOf(z).empty());
}

TEST(ZoneFile, MalformedFilesGiveOneClearError) {
  EXPECT_THROW(parseZones("{not json"), InputError);
  EXPECT_THROW(parseZones("[]"), InputError);
  EXPECT_THROW(parseZones(R"({"format": "vigil-zones", "version": 2, "image_size": [1, 1], "zones": []})"), InputError);
  EXPECT_THROW(parseZones(R"({"format": "vigil-zones", "version": 1, "image_size": [640], "zones": []})"), InputError);
  EXPECT_THROW(parseZones(R"({"format": "vigil-zones", "version": 1, "image_size": [64, 48],
                              "zones": [{"name": "a", "kind": "circle"}]})"), InputError);
  EXPECT_THROW(parseZones(R"({"format": "vigil-zones", "version": 1, "image_size": [64, 48],
                              "zones": [{"name": "a", "polygon": [[1, "x"], [2, 2], [3, 1]]}]})"), InputError);
  // A number beyond a double (found by fuzzing: it escaped as nlohmann's out_of_range).
  EXPECT_THROW(parseZones(R"({"format": "vigil-zones", "version": 1, "image_size": [64, 1)" + std::string(400, '4') +
                          "]}"),
               InputError);
  try {
    loadZones("no-such-zones.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
  }
  EXPECT_NO_THROW(parseZones(R"({"format": "vigil-zones", "version": 1, "image_size": [64, 48], "zones": []})"));
}

TEST(ZoneGeometry, InsideClipScaleAndMask) {
  const std::vector<cv::Point2d> square = {{10, 10}, {20, 10}, {20, 20}, {10, 20}};
  EXPECT_TRUE(insidePolygon(square, {15, 15}));
  EXPECT_TRUE(insidePolygon(square, {10, 15}));  // on the boundary
  EXPECT_FALSE(insidePolygon(square, {21, 15}));
  EXPECT_DOUBLE_EQ(polygonArea(square), 100.0);
  const auto clipped = clipToImage({{-10, -10}, {30, -10}, {30, 30}, {-10, 30}}, {25, 15});
  EXPECT_DOUBLE_EQ(std::abs(polygonArea(clipped)), 25.0 * 15.0);

  CameraZones z = sample();
  const CameraZones half = z.scaledTo({320, 240});
  EXPECT_EQ(half.zones[0].polygon[1], cv::Point2d(150, 100));
  EXPECT_THROW(z.scaledTo({640, 360}), InputError);

  Zone box;
  box.name = "box";
  box.polygon = square;
  const cv::Mat m = zoneMask(box, {32, 32});
  EXPECT_EQ(cv::countNonZero(m), 100);  // pixel centres 10.5 .. 19.5
  EXPECT_EQ(m.at<std::uint8_t>(10, 10), 255);
  EXPECT_EQ(m.at<std::uint8_t>(20, 20), 0);

  // A colour cluster takes the pixels nearest its centre, inside its polygon only.
  cv::Mat background(32, 32, CV_8UC3, cv::Scalar(90, 90, 90));
  background(cv::Rect(0, 8, 32, 8)).setTo(cv::Scalar(20, 180, 200));
  Zone colour = sample().zones[1];
  colour.polygon = {{0, 0}, {16, 0}, {16, 32}, {0, 32}};
  const cv::Mat c = zoneMask(colour, {32, 32}, background);
  EXPECT_EQ(cv::countNonZero(c), 16 * 8);
  EXPECT_THROW(zoneMask(colour, {32, 32}), InputError);
}

}  // namespace
}  // namespace vigil::zones
