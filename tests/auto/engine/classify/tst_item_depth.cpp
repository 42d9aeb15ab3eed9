// The item's distance from a depth camera registered to the colour camera, and the analysis
// going on without depth (saying why) when the depth frame cannot be used.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vigil/classify/item_depth.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/kinect_model.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/record/analysis_record.h"

namespace vigil {
namespace {

// A depth camera 64×48 (fx = fy = 60) looking at a wall `z` metres away.
DepthImage wall(double z) {
  DepthImage d;
  d.depthMm = cv::Mat(48, 64, CV_16U, cv::Scalar(static_cast<int>(std::lround(z * 1000))));
  d.fx = d.fy = 60;
  d.cx = 31.5;
  d.cy = 23.5;
  return d;
}

TEST(ItemDepth, RegistersAWallIntoTheColourCamera) {
  const DepthImage d = wall(2.0);
  const ColourPinhole colour{120.0, {63.5, 47.5}};
  const cv::Mat r = registerDepth(d, colour, cv::Rect(0, 0, 128, 96));
  int count = 0;
  EXPECT_NEAR(medianDepth(r, cv::Mat(), 10, &count), 2.0, 1e-6);
  // One reading per depth pixel, on every other colour pixel of the middle.
  EXPECT_EQ(count, 64 * 48);
  EXPECT_GT(r.at<float>(48, 64) + r.at<float>(48, 63) + r.at<float>(47, 64) + r.at<float>(47, 63), 0.0f);
}

TEST(ItemDepth, ThePoseMovesTheReadings) {
  // The depth camera 0.5 m nearer the wall and 0.2 m to the right of the colour camera.
  DepthImage d = wall(1.5);
  d.colourFromDepth = Eigen::Translation3d(0.2, 0.0, -0.5);
  const ColourPinhole colour{120.0, {63.5, 47.5}};
  const cv::Mat r = registerDepth(d, colour, cv::Rect(0, 0, 128, 96));
  EXPECT_NEAR(medianDepth(r, cv::Mat(), 10), 2.0, 1e-4);
  // The depth camera's centre pixel sees the wall 0.2 m right of the colour axis: at 2 m that
  // is 12 colour pixels right of the principal point.
  EXPECT_GT(cv::countNonZero(r(cv::Rect(74, 46, 3, 3))), 0);
  // A region seeing nothing of the depth camera's view has no reading.
  EXPECT_EQ(cv::countNonZero(r(cv::Rect(0, 0, 20, 96))), 0);
}

TEST(ItemDepth, BadFramesAreRefusedWithTheirCode) {
  auto codeOf = [](const DepthImage& d) {
    try {
      checkDepthImage(d);
    } catch (const DepthRefused& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
      return e.code();
    }
    return DepthFallback::None;
  };
  EXPECT_EQ(codeOf(wall(2.0)), DepthFallback::None);
  DepthImage bytes = wall(2.0);
  bytes.depthMm.convertTo(bytes.depthMm, CV_8U);
  EXPECT_EQ(codeOf(bytes), DepthFallback::BadFrame);
  EXPECT_EQ(codeOf(DepthImage{}), DepthFallback::BadFrame);
  DepthImage tiny = wall(2.0);
  tiny.depthMm = tiny.depthMm(cv::Rect(0, 0, 8, 8)).clone();
  EXPECT_EQ(codeOf(tiny), DepthFallback::BadFrame);
  DepthImage focal = wall(2.0);
  focal.fx = 1.0;
  EXPECT_EQ(codeOf(focal), DepthFallback::BadIntrinsics);
  DepthImage centre = wall(2.0);
  centre.cy = -5;
  EXPECT_EQ(codeOf(centre), DepthFallback::BadIntrinsics);
  DepthImage pose = wall(2.0);
  pose.colourFromDepth.translation().x() = std::nan("");
  EXPECT_EQ(codeOf(pose), DepthFallback::BadIntrinsics);
  const cv::Mat none = cv::Mat::zeros(10, 10, CV_32F);
  EXPECT_THROW(medianDepth(none, cv::Mat(), 10), DepthRefused);
  EXPECT_EQ(depthFallbackFromString("no-valid-depth"), DepthFallback::NoValidDepth);
  EXPECT_THROW(depthFallbackFromString("unplugged"), InputError);
}

// The simulated station's held item, its rectangle, and a Kinect-class reading of the scene
// from beside the colour camera (its range stretched: the station camera looks far down the
// platform).
struct StationCase {
  sim::RenderedSet set;
  cv::Rect roi;
  double trueDistance = 0;
  DepthImage depth;
  RegionAnalysisOptions options;  // calibrated (the truth's pinhole), lights' aim distance 10 m
};

StationCase stationCase(std::uint32_t seed) {
  StationCase c;
  sim::SceneOptions o;
  o.seed = seed;
  o.width = 1280;
  o.height = 960;
  c.set = sim::renderSet(o);
  const sim::ItemTruth& item = c.set.sim.items.front();
  c.roi = operatorRectangle(sim::visibleBox(c.set.buffers.objectId, item.objectId), c.set.ambient.size());
  c.trueDistance = -item.centre.z();
  sim::KinectModel model;
  model.rangeStart = 40.0;
  model.rangeEnd = 45.0;
  model.edgeJump = 0.02;
  const PinholeCamera depthCamera = sim::depthCameraOf(c.set.sim.camera, model);
  c.depth.depthMm = sim::kinectReading(sim::trueDepth(c.set.sim.scene, &c.set.sim.walkers, depthCamera), model, seed);
  const Intrinsics k = model.intrinsics();
  c.depth.fx = k.fx, c.depth.fy = k.fy, c.depth.cx = k.cx, c.depth.cy = k.cy;
  c.depth.colourFromDepth = Eigen::Translation3d(model.baseline);
  c.options.photometric = PhotometricOptions::policy();
  c.options.photometric.focalPx = c.set.sim.camera.intrinsics().fx;
  c.options.photometric.principalPoint = cv::Point2d(c.set.sim.camera.intrinsics().cx, c.set.sim.camera.intrinsics().cy);
  c.options.photometric.nearDistance = 10.0;
  c.options.geometry = GeometrySource::LightsAim;
  c.options.metresPerPixel = 10.0 / c.options.photometric.focalPx;
  return c;
}

TEST(ItemDepth, TheAnalysisTakesTheItemsDistanceFromDepth) {
  for (std::uint32_t seed : {3u, 1004u}) {
    StationCase c = stationCase(seed);
    RegionAnalysisOptions o = c.options;
    o.depth = &c.depth;
    const LightCapture capture{c.set.lit, c.set.ambient, c.set.sim.rig.lights};
    const RegionAnalysis a = analyseRegion(capture, c.roi, o);
    SCOPED_TRACE(seed);
    ASSERT_TRUE(a.depth.used) << a.depth.problem;
    EXPECT_EQ(a.geometry, GeometrySource::Depth);
    EXPECT_EQ(a.depth.fallback, DepthFallback::None);
    EXPECT_NEAR(a.depth.distanceM, c.trueDistance, 0.05 * c.trueDistance);
    EXPECT_NEAR(a.metresPerPixel, a.depth.distanceM / o.photometric.focalPx, 1e-12);
    EXPECT_GE(a.depth.readings, 10);
    EXPECT_EQ(a.depth.registered.size(), a.patch.size());
    const nlohmann::json j = nlohmann::json::parse(analysisJson(a));
    EXPECT_EQ(j.at("geometry"), "depth");
    EXPECT_NEAR(j.at("depth").at("distance_m").get<double>(), a.depth.distanceM, 1e-9);
    EXPECT_FALSE(j.contains("depth_fallback"));
    EXPECT_EQ(parseAnalysisJson(analysisJson(a)).depthDistanceM, a.depth.distanceM);
  }
}

TEST(ItemDepth, BadDepthLeavesTheColourAnalysisAndSaysWhy) {
  StationCase c = stationCase(3);
  const LightCapture capture{c.set.lit, c.set.ambient, c.set.sim.rig.lights};
  const RegionAnalysis plain = analyseRegion(capture, c.roi, c.options);
  auto without = [&](const DepthImage& d, DepthFallback expected, RegionAnalysisOptions o) {
    o.depth = &d;
    const RegionAnalysis a = analyseRegion(capture, c.roi, o);
    EXPECT_FALSE(a.depth.used);
    EXPECT_EQ(a.depth.fallback, expected);
    EXPECT_FALSE(a.depth.problem.empty());
    EXPECT_EQ(a.geometry, o.geometry);
    EXPECT_EQ(a.metresPerPixel, o.metresPerPixel);
    // The colour analysis as without a depth camera.
    EXPECT_EQ(a.verdict.label, plain.verdict.label);
    EXPECT_DOUBLE_EQ(a.verdict.confidence, plain.verdict.confidence);
    const nlohmann::json j = nlohmann::json::parse(analysisJson(a));
    EXPECT_EQ(j.at("depth_fallback").at("code"), toString(expected));
    EXPECT_FALSE(j.contains("depth"));
  };
  DepthImage bytes = c.depth;
  bytes.depthMm.convertTo(bytes.depthMm, CV_8U, 1.0 / 256);
  without(bytes, DepthFallback::BadFrame, c.options);
  DepthImage absurd = c.depth;
  absurd.fx = 0.5;
  without(absurd, DepthFallback::BadIntrinsics, c.options);
  DepthImage empty = c.depth;
  empty.depthMm = cv::Mat::zeros(c.depth.depthMm.size(), CV_16U);
  without(empty, DepthFallback::NoValidDepth, c.options);
  // Readings only off the region: none lands on it.
  DepthImage away = c.depth;
  away.colourFromDepth = Eigen::Translation3d(40.0, 0.0, 0.0);
  without(away, DepthFallback::NoValidDepth, c.options);
  RegionAnalysisOptions uncalibrated = c.options;
  uncalibrated.photometric.focalPx = 0;
  uncalibrated.geometry = GeometrySource::Uncalibrated;
  uncalibrated.metresPerPixel = 0;
  {
    RegionAnalysisOptions o = uncalibrated;
    o.depth = &c.depth;
    const RegionAnalysis a = analyseRegion(capture, c.roi, o);
    EXPECT_FALSE(a.depth.used);
    EXPECT_EQ(a.depth.fallback, DepthFallback::NotCalibrated);
    EXPECT_EQ(a.geometry, GeometrySource::Uncalibrated);
  }
  // A sensor that gave no frame: said, nothing else changes.
  RegionAnalysisOptions lost = c.options;
  lost.depthMissing = DepthFallback::NoFrame;
  lost.depthMissingDetail = "the depth sensor went away";
  const RegionAnalysis a = analyseRegion(capture, c.roi, lost);
  EXPECT_EQ(a.depth.fallback, DepthFallback::NoFrame);
  EXPECT_EQ(a.geometry, GeometrySource::LightsAim);
  EXPECT_EQ(parseAnalysisJson(analysisJson(a)).depthFallback, DepthFallback::NoFrame);
}

}  // namespace
}  // namespace vigil
