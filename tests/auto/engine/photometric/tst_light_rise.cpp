// The brightness rise of each light over ambient in a region: exact on constructed frames,
// only the region counts, bad frames refused.
#include <gtest/gtest.h>

#include "vigil/core/error.h"
#include "vigil/photometric/light_rise.h"

namespace vigil {
namespace {

TEST(LightRise, MeanGreyRiseInsideTheRegionOnly) {
  const cv::Mat ambient(60, 80, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::Mat one = ambient.clone(), two = ambient.clone();
  one(cv::Rect(10, 10, 20, 20)).setTo(cv::Scalar(70, 70, 70));  // +30 in the region
  two(cv::Rect(50, 30, 20, 20)).setTo(cv::Scalar(200, 200, 200));  // outside it
  const auto rises = lightRises(ambient, {one, two}, cv::Rect(10, 10, 20, 20));
  ASSERT_EQ(rises.size(), 2u);
  EXPECT_NEAR(rises[0].ambientLevel, 40.0, 1e-9);
  EXPECT_NEAR(rises[0].rise, 30.0, 1e-9);
  EXPECT_NEAR(rises[1].rise, 0.0, 1e-9);
  // Half the region outside the picture: the inside half counts.
  EXPECT_NEAR(lightRises(ambient, {one}, cv::Rect(-10, 10, 40, 20))[0].rise, 30.0 * 400 / 600, 1e-9);
}

TEST(LightRise, BadFramesAreRefused) {
  const cv::Mat ambient(60, 80, CV_8UC3, cv::Scalar(40, 40, 40));
  EXPECT_THROW(lightRises(cv::Mat(), {}, cv::Rect(0, 0, 10, 10)), InputError);
  EXPECT_THROW(lightRises(ambient, {cv::Mat(30, 80, CV_8UC3)}, cv::Rect(0, 0, 10, 10)), InputError);
  EXPECT_THROW(lightRises(ambient, {ambient}, cv::Rect(100, 100, 10, 10)), InputError);
}

}  // namespace
}  // namespace vigil
