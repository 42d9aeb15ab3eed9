// Histogram peaks and valleys (thesis §4-2-1-2) and the threshold/erode-dilate region
// pipeline (§4-2-1-1) on histograms and images whose answer is known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"
#include "vigil/segment/histogram_peaks.h"

namespace vigil::segment {
namespace {

std::vector<double> gaussians(std::initializer_list<std::pair<double, double>> modes, double sigma) {
  std::vector<double> h(256, 0.0);
  for (int i = 0; i < 256; ++i)
    for (const auto& [mean, height] : modes) h[static_cast<std::size_t>(i)] += height * std::exp(-0.5 * std::pow((i - mean) / sigma, 2));
  return h;
}

TEST(HistogramPeaks, TwoModesGiveTwoPeaksAndTheValleyBetween) {
  const ChannelPeaks p = peaksAndValleys(gaussians({{60, 1000}, {180, 600}}, 12));
  EXPECT_EQ(p.peaks, (std::vector<int>{60, 180}));
  ASSERT_EQ(p.thresholds.size(), 1u);
  // The minimum of the sum lies where the larger mode's tail meets the smaller one's.
  const std::vector<double> h = gaussians({{60, 1000}, {180, 600}}, 12);
  const int lowest = static_cast<int>(std::min_element(h.begin() + 60, h.begin() + 180) - h.begin());
  EXPECT_NEAR(p.thresholds[0], lowest, 1);
  EXPECT_GT(p.thresholds[0], 110);
  EXPECT_LT(p.thresholds[0], 140);
}

TEST(HistogramPeaks, NeighbourRuleRejectsShoulders) {
  std::vector<double> h = gaussians({{100, 1000}}, 15);
  // A bump of 3 levels on the flank is a local maximum but not 5 levels wide on each side.
  h[130] += 60, h[131] += 80, h[132] += 60;
  const ChannelPeaks p = peaksAndValleys(h, 5);
  EXPECT_EQ(p.peaks, (std::vector<int>{100}));
  EXPECT_TRUE(p.thresholds.empty());
  const ChannelPeaks loose = peaksAndValleys(h, 1);
  EXPECT_EQ(loose.peaks.size(), 2u);
}

TEST(HistogramPeaks, FlatTopsAndEmptyGapsCountOnceAtTheirMiddle) {
  std::vector<double> h(256, 0.0);
  for (int i = 20; i <= 40; ++i) h[static_cast<std::size_t>(i)] = 50 - std::abs(i - 30) * (i < 28 || i > 32 ? 4 : 0);
  for (int i = 200; i <= 220; ++i) h[static_cast<std::size_t>(i)] = 40 - std::abs(i - 210) * 3;
  const ChannelPeaks p = peaksAndValleys(h, 5);
  EXPECT_EQ(p.peaks, (std::vector<int>{30, 210}));
  ASSERT_EQ(p.thresholds.size(), 1u);
  EXPECT_EQ(p.thresholds[0], (41 + 199) / 2);  // middle of the empty gap
}

TEST(HistogramPeaks, NoisyThreeLevelImage) {
  cv::Mat img(240, 320, CV_8U, cv::Scalar(50));
  img(cv::Rect(100, 0, 100, 240)).setTo(120);
  img(cv::Rect(200, 0, 120, 240)).setTo(200);
  cv::Mat noise(img.size(), CV_16S);
  cv::randn(noise, 0, 8);
  cv::Mat s16;
  img.convertTo(s16, CV_16S);
  s16 += noise;
  s16.convertTo(img, CV_8U);
  const ChannelPeaks p = channelPeaks(img, -1);
  ASSERT_EQ(p.peaks.size(), 3u) << p.peaks.size();
  EXPECT_NEAR(p.peaks[0], 50, 2);
  EXPECT_NEAR(p.peaks[1], 120, 2);
  EXPECT_NEAR(p.peaks[2], 200, 2);
  ASSERT_EQ(p.thresholds.size(), 2u);
  EXPECT_NEAR(p.thresholds[0], 85, 6);
  EXPECT_NEAR(p.thresholds[1], 160, 6);
}

cv::Mat discsScene() {
  cv::Mat img(200, 300, CV_8UC3, cv::Scalar(30, 30, 30));
  cv::rectangle(img, cv::Rect(10, 10, 80, 180), cv::Scalar(120, 120, 120), cv::FILLED);
  cv::circle(img, {160, 100}, 35, cv::Scalar(210, 210, 210), cv::FILLED);
  cv::circle(img, {250, 100}, 35, cv::Scalar(210, 210, 210), cv::FILLED);
  cv::Mat noise(img.size(), CV_16SC3);
  cv::randn(noise, 0, 6);
  cv::Mat s16;
  img.convertTo(s16, CV_16SC3);
  s16 += noise;
  s16.convertTo(img, CV_8UC3);
  return img;
}

TEST(ThresholdRegions, ValleysSplitEveryLevelIntoItsRegions) {
  RegionOptions o;
  o.source = ThresholdSource::Valleys;
  const RegionResult r = segmentByThresholds(discsScene(), o);
  ASSERT_EQ(r.thresholds.size(), 1u);
  EXPECT_EQ(r.thresholds[0].size(), 2u);
  EXPECT_EQ(r.regionCount, 3);  // the grey bar and two bright discs; the background is 0
  EXPECT_EQ(r.regions.at<int>(100, 40), r.regions.at<int>(20, 20));
  EXPECT_NE(r.regions.at<int>(100, 160), r.regions.at<int>(100, 250));
  EXPECT_EQ(r.regions.at<int>(5, 150), 0);
  EXPECT_NE(r.coloured.at<cv::Vec3b>(100, 160), r.coloured.at<cv::Vec3b>(100, 250));
}

TEST(ThresholdRegions, ThesisFixedThresholdAndOtsuPerChannel) {
  RegionOptions o;  // grey, t = 75: bar and discs are all above
  const RegionResult grey = segmentByThresholds(discsScene(), o);
  EXPECT_EQ(grey.thresholds[0], (std::vector<int>{75}));
  EXPECT_EQ(grey.regionCount, 3);
  o.channels = ChannelMode::PerChannel;
  o.source = ThresholdSource::Method;
  o.method = ThresholdMethod::Otsu;
  const RegionResult otsu = segmentByThresholds(discsScene(), o);
  ASSERT_EQ(otsu.thresholds.size(), 3u);
  EXPECT_EQ(otsu.channelNames, (std::vector<std::string>{"b", "g", "r"}));
  o.source = ThresholdSource::Fixed;
  o.fixed = {160, 160, 160};
  EXPECT_EQ(segmentByThresholds(discsScene(), o).regionCount, 2);  // only the discs
}

TEST(ThresholdRegions, ErodeDilateRemovesSpecks) {
  cv::Mat img(100, 100, CV_8U, cv::Scalar(10));
  for (int k = 0; k < 40; ++k) img.at<std::uint8_t>(7 + 2 * k % 90, (13 * k) % 97) = 250;
  cv::rectangle(img, cv::Rect(40, 40, 30, 30), cv::Scalar(250), cv::FILLED);
  RegionOptions o;
  o.preFilter = 1;
  o.iterations = 0;
  EXPECT_GT(segmentByThresholds(img, o).regionCount, 30);
  o.iterations = 1;
  EXPECT_EQ(segmentByThresholds(img, o).regionCount, 1);
}

TEST(ThresholdRegions, BadInput) {
  RegionOptions o;
  EXPECT_THROW(segmentByThresholds(cv::Mat(), o), InputError);
  EXPECT_THROW(segmentByThresholds(cv::Mat(10, 10, CV_16U, cv::Scalar(0)), o), InputError);
  o.fixed = {300};
  EXPECT_THROW(segmentByThresholds(cv::Mat(10, 10, CV_8U, cv::Scalar(0)), o), InputError);
  o.fixed = {};
  o.channels = ChannelMode::PerChannel;
  EXPECT_THROW(segmentByThresholds(cv::Mat(10, 10, CV_8U, cv::Scalar(0)), o), InputError);
  o.channels = ChannelMode::Grey;
  o.iterations = -1;
  EXPECT_THROW(segmentByThresholds(cv::Mat(10, 10, CV_8U, cv::Scalar(0)), o), InputError);
  // A single-colour or 1x1 image: one peak, no threshold, a sensible result.
  RegionOptions v;
  v.source = ThresholdSource::Valleys;
  const RegionResult one = segmentByThresholds(cv::Mat(1, 1, CV_8UC3, cv::Scalar(90, 90, 90)), v);
  EXPECT_TRUE(one.thresholds[0].empty());
  EXPECT_EQ(one.regionCount, 0);
}

}  // namespace
}  // namespace vigil::segment
