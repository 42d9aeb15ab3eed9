// 3D planes: sequential RANSAC finds the planes of synthetic rooms (floor, wall, noise),
// largest first, with their normals within a degree, inliers counted, the sensor side
// positive and the result the same for the same seed; depth PNGs are back-projected into
// Vigil's camera frame; PCD/PLY in, coloured PLY out; bad clouds and options are named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "vigil/core/error.h"
#include "vigil/planes/cloud_io.h"
#include "vigil/planes/plane_extraction.h"

namespace {

using vigil::InputError;
using namespace vigil::planes;

// A floor (y = -1.2, 6000 points), a wall (z = -3, 3000 points), 10 mm noise, 500 outliers.
std::vector<Eigen::Vector3f> room(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < 6000; ++i) p.emplace_back(u(rng), -1.2f + noise(rng), -1.0f - std::abs(u(rng)));
  for (int i = 0; i < 3000; ++i) p.emplace_back(u(rng), u(rng) * 0.5f, -3.0f + noise(rng));
  for (int i = 0; i < 500; ++i) p.emplace_back(u(rng), u(rng), -1.0f - std::abs(u(rng)));
  return p;
}

double degreesBetween(const Plane& p, const Eigen::Vector3d& n) {
  return std::acos(std::min(1.0, std::abs(Eigen::Vector3d(p.a, p.b, p.c).dot(n.normalized())))) * 180.0 / M_PI;
}

TEST(Planes, FloorThenWallOfANoisyRoom) {
  const std::vector<Eigen::Vector3f> points = room(3);
  PlaneOptions options;
  options.maxPlanes = 4;
  options.minInliers = 400;
  const PlaneResult r = extractPlanes(points, options);
  ASSERT_EQ(r.planes.size(), 2u) << "floor and wall; the outliers make no plane of 400";
  EXPECT_LT(degreesBetween(r.planes[0], {0, 1, 0}), 1.0);
  EXPECT_NEAR(r.planes[0].d, 1.2, 0.01) << "the sensor (origin) 1.2 m above the floor, on its positive side";
  EXPECT_GT(r.planes[0].b, 0.0);
  EXPECT_GE(r.planes[0].inliers, 6000);
  EXPECT_LT(r.planes[0].inliers, 6100);
  EXPECT_LT(degreesBetween(r.planes[1], {0, 0, 1}), 1.0);
  EXPECT_NEAR(r.planes[1].d, 3.0, 0.01);
  EXPECT_GE(r.planes[1].inliers, 2990);
  // Labels: every floor point on plane 0, every wall point on plane 1.
  ASSERT_EQ(r.labels.size(), points.size());
  int floor = 0, wall = 0;
  for (int i = 0; i < 6000; ++i) floor += r.labels[i] == 0;
  for (int i = 6000; i < 9000; ++i) wall += r.labels[i] == 1;
  EXPECT_EQ(floor, 6000);
  EXPECT_GE(wall, 2995);
  // Same seed, same planes.
  const PlaneResult again = extractPlanes(points, options);
  EXPECT_EQ(again.labels, r.labels);
  EXPECT_EQ(again.planes[0].a, r.planes[0].a);
}

// Two table tops at one height, 1 m apart: one plane, two regions (the thesis's boundary
// improvement); the floor of the room is one region.
TEST(Planes, CoplanarButDisjointPartsAreSeparateRegions) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 0.6f);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < 2000; ++i) p.emplace_back(-1.6f + u(rng), -0.5f, -2.0f - u(rng));  // left top
  for (int i = 0; i < 1000; ++i) p.emplace_back(0.0f + u(rng), -0.5f, -2.0f - u(rng));   // right top, 1 m on
  PlaneOptions o;
  o.maxPlanes = 2;
  const PlaneResult r = extractPlanes(p, o);
  ASSERT_EQ(r.planes.size(), 1u);
  ASSERT_EQ(r.planes[0].regions.size(), 2u);
  EXPECT_EQ(r.planes[0].regions[0].inliers, 2000) << "largest first";
  EXPECT_EQ(r.planes[0].regions[1].inliers, 1000);
  EXPECT_NEAR(r.planes[0].regions[0].centre.x(), -1.3, 0.02);
  EXPECT_NEAR(r.planes[0].regions[1].centre.x(), 0.3, 0.02);
  EXPECT_NEAR(r.planes[0].regions[1].min.x(), 0.0, 0.01);
  EXPECT_NEAR(r.planes[0].regions[1].max.x(), 0.6, 0.01);
  EXPECT_EQ(r.planes[0].fragmentPoints, 0);
  // A gap wider than the tables' distance joins them.
  o.regionGap = 1.5;
  EXPECT_EQ(extractPlanes(p, o).planes.at(0).regions.size(), 1u);
  const PlaneResult roomPlanes = extractPlanes(room(3), PlaneOptions());
  EXPECT_EQ(roomPlanes.planes.at(0).regions.size(), 1u) << "the floor is one piece";
  o.regionGap = 0;
  EXPECT_THROW(extractPlanes(p, o), InputError);
}

TEST(Planes, ATighterThresholdTakesFewerNoisyPoints) {
  const std::vector<Eigen::Vector3f> points = room(4);
  PlaneOptions options;
  options.maxPlanes = 1;
  const int wide = extractPlanes(points, options).planes.at(0).inliers;
  options.threshold = 0.005;  // one sigma of the noise: about 68 % of the floor
  const int tight = extractPlanes(points, options).planes.at(0).inliers;
  EXPECT_LT(tight, wide);
  EXPECT_GT(tight, 3600);
  EXPECT_LT(tight, 4600);
}

TEST(Planes, BadOptionsAndTooFewPointsAreNamed) {
  const std::vector<Eigen::Vector3f> points = room(5);
  PlaneOptions o;
  o.threshold = 0;
  EXPECT_THROW(extractPlanes(points, o), InputError);
  o = PlaneOptions();
  o.threshold = std::nan("");
  EXPECT_THROW(extractPlanes(points, o), InputError);
  o = PlaneOptions();
  o.maxPlanes = 0;
  EXPECT_THROW(extractPlanes(points, o), InputError);
  o = PlaneOptions();
  o.minInliers = 2;
  EXPECT_THROW(extractPlanes(points, o), InputError);
  const float nan = std::nanf("");
  EXPECT_THROW(extractPlanes({{0, 0, 0}, {1, 0, 0}, {nan, 0, 0}}, PlaneOptions()), InputError);
  // Three points on a line: no plane, no crash.
  PlaneOptions few;
  few.minInliers = 3;
  EXPECT_TRUE(extractPlanes({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, few).planes.empty());
}

std::string temp(const std::string& name) { return ::testing::TempDir() + name; }

TEST(CloudIo, PcdAndPlyInLabelledPlyOut) {
  const std::string pcd = temp("vigil_room.pcd");
  {
    std::ofstream f(pcd);
    f << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n0 0 0\n1 0 0\nnan nan nan\n0 1 0.5\n";
  }
  const std::vector<Eigen::Vector3f> points = loadCloud(pcd);
  ASSERT_EQ(points.size(), 3u) << "the nan point is dropped";
  EXPECT_FLOAT_EQ(points[2].z(), 0.5f);
  const std::string out = temp("vigil_room_planes.ply");
  writeLabelledPly(out, points, {0, 0, -1});
  const std::vector<Eigen::Vector3f> back = loadCloud(out);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_FLOAT_EQ(back[1].x(), 1.0f);
  std::ifstream text(out);
  std::string all((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("0 1 0.5 128 128 128"), std::string::npos) << "no plane: grey";
  EXPECT_NE(all.find("1 0 0 230 25 75"), std::string::npos) << "plane 0: its colour";
  EXPECT_THROW(writeLabelledPly(temp("no_such_folder/x.ply"), points, {0, 0, -1}), vigil::OutputError);
  std::remove(pcd.c_str());
  std::remove(out.c_str());
}

TEST(CloudIo, DepthPngIsBackProjectedIntoTheCameraFrame) {
  cv::Mat depth(4, 6, CV_16UC1, cv::Scalar(0));
  depth.at<std::uint16_t>(1, 4) = 2000;  // 2 m away, 2 px right of the centre and 0.5 px above it
  const std::string png = temp("vigil_depth.png");
  ASSERT_TRUE(cv::imwrite(png, depth));
  const std::vector<Eigen::Vector3f> p = loadCloud(png, DepthIntrinsics{500, 500, 2.0, 1.5});
  ASSERT_EQ(p.size(), 1u) << "zero depth is no reading";
  EXPECT_NEAR(p[0].x(), 2.0 * 2.0 / 500, 1e-6);   // (u - cx) z / fx
  EXPECT_NEAR(p[0].y(), 0.5 * 2.0 / 500, 1e-6);   // up: -(v - cy) z / fy
  EXPECT_NEAR(p[0].z(), -2.0, 1e-6);               // in front of the camera: z = -depth
  EXPECT_THROW(loadCloud(png), InputError) << "a depth image needs intrinsics";
  EXPECT_THROW(loadCloud(png, DepthIntrinsics{0, 500, 2, 1.5}), InputError);
  // Found by fuzzing: a principal point of 3e300 gave infinite points; they are dropped, and
  // with none left the file is refused.
  EXPECT_THROW(loadCloud(png, DepthIntrinsics{12, 12, 5.5, 3.3e300}), InputError);
  cv::Mat eight(4, 6, CV_8UC1, cv::Scalar(7));
  ASSERT_TRUE(cv::imwrite(png, eight));
  EXPECT_THROW(loadCloud(png, DepthIntrinsics{500, 500, 2, 1.5}), InputError) << "8-bit is not depth";
  std::remove(png.c_str());
}

TEST(CloudIo, MalformedFilesAreNamedNotCrashed) {
  auto write = [](const std::string& name, const std::string& text) {
    const std::string path = temp(name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
  };
  const std::string header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\nHEIGHT 1\nPOINTS 100\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"text.pcd", "not a cloud\n"},  // PCL 1.13's own reader crashes on this one
      {"empty.pcd", ""},
      {"short.pcd", header + "DATA ascii\n1 2 3\n"},
      {"words.pcd", header + "DATA ascii\n" + std::string(100 * 6, 'a')},
      {"shortbin.pcd", header + "DATA binary\n" + std::string(40, '\0')},
      {"comp.pcd", header + "DATA binary_compressed\n" + std::string(20, '\x7f')},
      {"text.ply", "not a ply\n"},
      {"noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float u\nend_header\n1\n"},
      {"short.ply", "ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\nproperty float y\nproperty float z\n"
                    "end_header\n1 2 3\n"},
      {"cloud.xyz", "1 2 3\n"},
  };
  for (const auto& [name, text] : bad) {
    const std::string path = write("vigil_bad_" + name, text);
    EXPECT_THROW(loadCloud(path), InputError) << name;
    std::remove(path.c_str());
  }
  EXPECT_THROW(loadCloud(temp("vigil_no_such_cloud.pcd")), InputError);
}

}  // namespace
