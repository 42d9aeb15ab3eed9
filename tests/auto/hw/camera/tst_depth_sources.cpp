// Depth sources: a folder of 16-bit PNGs and PCD files played back in name order with the
// given intrinsics and pose; every bad input named (no intrinsics, absurd intrinsics, an
// 8-bit frame, a frame of the wrong size, a frame with no reading, an unknown kind); the
// folder going away mid-stream is an unplugged device; the simulated station's depth camera
// delivers 640 × 480 millimetres registered 2.5 cm beside the colour camera.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/hw/depth_source.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/sim/sim_station.h"

namespace {

using namespace vigil::hw;
using vigil::InputError;
using std::chrono::milliseconds;

DepthIntrinsicsPx kinect() { return {525, 525, 319.5, 239.5, 640, 480}; }

DepthSourceSpec folder(const std::string& path) {
  DepthSourceSpec s;
  s.kind = "folder";
  s.path = path;
  s.fps = 100;
  s.intrinsics = kinect();
  return s;
}

std::optional<DepthFrame> grabSoon(DepthSource& source) {
  for (int i = 0; i < 50; ++i)
    if (auto f = source.grab(milliseconds(100))) return f;
  return std::nullopt;
}

TEST(DepthSources, AFolderOfPngsAndPcdsPlaysBackInNameOrder) {
  vigil::test::TempDir dir;
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), cv::Mat(480, 640, CV_16U, cv::Scalar(2000))));
  std::ofstream(dir.file("b.pcd")) << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
                                      "HEIGHT 1\nPOINTS 2\nDATA ascii\n0 0 -1\n1 0 -1\n";
  DepthSourceSpec spec = folder(dir.path());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(-0.025, 0, 0);
  spec.colourFromDepth = pose;
  const auto source = openDepthSource(spec);
  const auto first = grabSoon(*source);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->depthMm.type(), CV_16UC1);
  EXPECT_EQ(first->validCount(), 640 * 480);
  const std::vector<Eigen::Vector3f> points = first->points();
  ASSERT_EQ(points.size(), 640u * 480u);
  EXPECT_NEAR(points[0].z(), -2.0f, 1e-6f);
  EXPECT_NEAR(points[0].x(), -319.5f * 2.0f / 525.0f, 1e-5f);
  EXPECT_NEAR(first->colourFromDepth.translation().x(), -0.025, 1e-12);
  const auto second = grabSoon(*source);
  ASSERT_TRUE(second.has_value());
  EXPECT_TRUE(second->depthMm.empty());
  EXPECT_EQ(second->cloud.size(), 2u);
  EXPECT_GT(second->sequence, first->sequence);
  EXPECT_THROW(grabSoon(*source), DeviceError) << "the folder has ended";
}

TEST(DepthSources, BadFoldersAndIntrinsicsAreNamed) {
  vigil::test::TempDir dir;
  EXPECT_THROW(openDepthSource(folder(dir.path())), InputError) << "no frame";
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), cv::Mat(480, 640, CV_16U, cv::Scalar(2000))));
  DepthSourceSpec spec = folder(dir.path());
  spec.intrinsics.reset();
  EXPECT_THROW(openDepthSource(spec), InputError) << "PNGs need intrinsics";
  spec.intrinsics = DepthIntrinsicsPx{5, 5, 319.5, 239.5, 640, 480};
  EXPECT_THROW(openDepthSource(spec), InputError) << "a 5 px focal length is absurd";
  spec.intrinsics = DepthIntrinsicsPx{525, 525, 900, 239.5, 640, 480};
  EXPECT_THROW(openDepthSource(spec), InputError) << "principal point outside the image";
  spec = folder(dir.path());
  spec.kind = "openni";
  EXPECT_THROW(openDepthSource(spec), InputError);
  spec = folder(dir.path() + "/missing");
  EXPECT_THROW(openDepthSource(spec), InputError);
  spec = folder(dir.path());
  spec.fps = 0;
  EXPECT_THROW(openDepthSource(spec), InputError);
  DepthSourceSpec sim;
  sim.kind = "sim";
  EXPECT_THROW(openDepthSource(sim), InputError) << "the simulated camera needs its station";
}

TEST(DepthSources, FramesThatAreNotDepthAreNamed) {
  struct Bad {
    const char* name;
    cv::Mat image;
  };
  const Bad cases[] = {{"eight_bit.png", cv::Mat(480, 640, CV_8U, cv::Scalar(20))},
                       {"small.png", cv::Mat(240, 320, CV_16U, cv::Scalar(2000))},
                       {"empty.png", cv::Mat(480, 640, CV_16U, cv::Scalar(0))}};
  for (const Bad& bad : cases) {
    vigil::test::TempDir dir;
    ASSERT_TRUE(cv::imwrite(dir.file(bad.name), bad.image));
    const auto source = openDepthSource(folder(dir.path()));
    EXPECT_THROW(grabSoon(*source), InputError) << bad.name;
  }
}

TEST(DepthSources, AFolderGoingAwayMidStreamIsAnUnpluggedSensor) {
  vigil::test::TempDir dir;
  const std::string sub = dir.file("sensor");
  std::filesystem::create_directory(sub);
  for (const char* name : {"1.png", "2.png"})
    ASSERT_TRUE(cv::imwrite(sub + "/" + name, cv::Mat(480, 640, CV_16U, cv::Scalar(1500))));
  const auto source = openDepthSource(folder(sub));
  ASSERT_TRUE(grabSoon(*source).has_value());
  std::filesystem::remove_all(sub);
  EXPECT_THROW(grabSoon(*source), DeviceUnplugged);
}

TEST(DepthSources, TheSimulatedStationsDepthCamera) {
  SimStationOptions o;
  o.scene.seed = 3;
  o.depthMount = true;
  DepthSourceSpec spec;
  spec.kind = "sim";
  spec.station = std::make_shared<SimStation>(o);
  const auto source = openDepthSource(spec);
  EXPECT_NE(source->name().find("depth"), std::string::npos);
  const auto f = grabSoon(*source);
  ASSERT_TRUE(f.has_value());
  EXPECT_NO_THROW(checkDepthFrame(*f, "sim"));
  EXPECT_EQ(f->depthMm.size(), cv::Size(640, 480));
  EXPECT_GT(f->validCount(), 100000) << "the platform and the back wall are within 4 m";
  EXPECT_NEAR(f->colourFromDepth.translation().x(), -0.025, 1e-12);
  EXPECT_NEAR(f->intrinsics.fx, 525.0, 1e-9);
  const auto g = grabSoon(*source);
  ASSERT_TRUE(g.has_value());
  EXPECT_GT(g->exposure, f->exposure);
}

}  // namespace
