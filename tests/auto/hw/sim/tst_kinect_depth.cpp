// The simulated Kinect-class depth camera: a wall at 2 m reads 2000 mm with σ ≈ 1.5 mm · z²
// (and the quantisation), nothing past the 3.5–4 m fade, holes along a depth edge, the same
// reading for the same seed; the depth camera sits at its baseline beside the colour camera;
// the station seen by the depth-equipped camera has its platform and back wall in range.
#include <gtest/gtest.h>

#include <cmath>

#include "vigil/core/error.h"
#include "vigil/hw/sim/depth_bench.h"
#include "vigil/hw/sim/kinect_model.h"

namespace {

using namespace vigil::sim;

cv::Mat flat(float z) { return cv::Mat(480, 640, CV_32F, cv::Scalar(z)); }

TEST(KinectDepth, NoiseGrowsWithDistanceAndTheRangeEnds) {
  const KinectModel model;
  for (const float z : {1.0f, 2.0f, 3.0f}) {
    const cv::Mat reading = kinectReading(flat(z), model, 5);
    ASSERT_EQ(reading.type(), CV_16UC1);
    cv::Mat inner = reading(cv::Rect(2, 2, 636, 476));
    EXPECT_EQ(cv::countNonZero(inner), static_cast<int>(inner.total())) << "a flat wall in range reads everywhere";
    cv::Mat mm;
    inner.convertTo(mm, CV_64F);
    cv::Scalar mean, sd;
    cv::meanStdDev(mm, mean, sd);
    EXPECT_NEAR(mean[0], 1000.0 * z, 1.0 + 0.5 * z * z) << z;
    // σ = 1.5 mm · z² plus the quantisation (a step of z² / 350 m, uniform: step / √12).
    const double expected = std::hypot(1.5 * z * z, 1000.0 * z * z / 350.0 / std::sqrt(12.0));
    EXPECT_NEAR(sd[0], expected, 0.25 * expected + 0.3) << z;
  }
  EXPECT_EQ(cv::countNonZero(kinectReading(flat(4.2f), model, 5)), 0) << "past the range";
  const int fading = cv::countNonZero(kinectReading(flat(3.75f), model, 5));
  EXPECT_GT(fading, 0.3 * 640 * 480);
  EXPECT_LT(fading, 0.7 * 640 * 480) << "half the pixels fade out between 3.5 and 4 m";
  EXPECT_EQ(cv::countNonZero(kinectReading(flat(0.3f), model, 5)), 0) << "nearer than the minimum range";
  const cv::Mat a = kinectReading(flat(2.0f), model, 9), b = kinectReading(flat(2.0f), model, 9);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(KinectDepth, HolesAlongADepthEdge) {
  cv::Mat z = flat(2.0f);
  z(cv::Rect(320, 0, 320, 480)) = 3.0;  // a step of 1 m down the middle
  const cv::Mat reading = kinectReading(z, KinectModel(), 3);
  for (int v = 10; v < 470; v += 50) {
    EXPECT_EQ(reading.at<std::uint16_t>(v, 319), 0) << "the edge's pixels read nothing";
    EXPECT_EQ(reading.at<std::uint16_t>(v, 320), 0);
    EXPECT_GT(reading.at<std::uint16_t>(v, 300), 0);
    EXPECT_GT(reading.at<std::uint16_t>(v, 340), 0);
  }
}

TEST(KinectDepth, TheDepthCameraSitsAtItsBaselineAndBadModelsAreNamed) {
  const vigil::PinholeCamera colour = vigil::PinholeCamera::lookAt(vigil::Intrinsics::centred(640, 480, 500), {0, 0, 2},
                                                                   {0, 10, 2}, Eigen::Vector3d::UnitZ());
  KinectModel model;
  const vigil::PinholeCamera depth = depthCameraOf(colour, model);
  EXPECT_NEAR((colour.toVigilPoint(depth.centre()) - model.baseline).norm(), 0.0, 1e-12);
  EXPECT_NEAR((depth.cvFromWorld() - colour.cvFromWorld()).norm(), 0.0, 1e-12);
  model.focal = 5;
  EXPECT_THROW(model.check(), vigil::InputError);
  model = KinectModel();
  model.rangeEnd = 3.0;  // before the fade starts
  EXPECT_THROW(kinectReading(flat(2.0f), model, 1), vigil::InputError);
}

TEST(KinectDepth, TheDepthMountedStationSeesItsPlatformAndBackWall) {
  const DepthCase c = makeDepthCase("station", 4);
  ASSERT_EQ(c.depthMm.size(), cv::Size(640, 480));
  EXPECT_GT(cv::countNonZero(c.depthMm), 100000);
  ASSERT_EQ(c.planes.size(), 2u);
  EXPECT_GT(c.planes[0].normal.y(), 0.5) << "the platform faces up in the camera's frame";
  EXPECT_GT(c.colourCameraHeight, 2.4);
  EXPECT_LT(c.colourCameraHeight, 3.0);
  EXPECT_THROW(makeDepthCase("moon", 1), vigil::InputError);
}

}  // namespace
