// ImageJ's 16 automatic thresholds: hand-computed cases, ImageJ's bilevel rule, OpenCV's
// Otsu and Triangle on synthetic and simulated-station histograms, and bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/segment/auto_threshold.h"

namespace vigil::segment {
namespace {

Histogram256 gapHistogram() {
  // Two separated peaks 5,10,5 at 40..42 and 200..202.
  Histogram256 h{};
  h[40] = 5, h[41] = 10, h[42] = 5;
  h[200] = 5, h[201] = 10, h[202] = 5;
  return h;
}

TEST(AutoThreshold, NamesRoundTripAndUnknownNamesAreInputErrors) {
  ASSERT_EQ(allThresholdMethods().size(), 16u);
  for (ThresholdMethod m : allThresholdMethods()) EXPECT_EQ(thresholdMethodFromString(toString(m)), m);
  EXPECT_EQ(thresholdMethodFromString("Otsu"), ThresholdMethod::Otsu);
  try {
    thresholdMethodFromString("no-such-method");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("renyientropy"), std::string::npos);
  }
}

// Worked by hand from each method's definition (see the comments for the reasoning).
TEST(AutoThreshold, HandComputedGapHistogram) {
  const Histogram256 h = gapHistogram();
  const std::map<std::string, int> expected = {
      // Criteria constant across the empty gap 43..199; strict comparisons keep the first
      // maximiser, i.e. the last level of the low peak.
      {"otsu", 42}, {"maxentropy", 42}, {"yen", 42}, {"huang", 42}, {"shanbhag", 42},
      // Three identical Kapur/Renyi thresholds combine to 42*(P1 + P2) = 42.
      {"renyientropy", 42},
      // Cumulative share reaches exactly 50 % at 42.
      {"percentile", 42},
      // Mean level (41*20 + 201*20)/40 = 121.
      {"mean", 121},
      // Already bimodal (modes 41, 201): floor((41+201)/2) = 121; minimum: first i with
      // h[i-1] > h[i] <= h[i+1] is 43 (the low end of the flat valley).
      {"intermodes", 121}, {"minimum", 43},
      // Intermeans (41 + 201)/2 = 121 once the moving index passes the low peak; isodata's
      // integer means give 121 as well; minerror starts at mean = 121 and, with equal class
      // variances, the quadratic degenerates (0/0): it keeps 121.
      {"default", 121}, {"isodata", 121}, {"minerror", 121},
      // Li: t0 = 121, means 41 and 201: (41-201)/(ln 41 - ln 201) = 100.65 -> 101, stable.
      {"li", 101},
      // Triangle: longer tail on the right -> mirrored; line from the empty level 203 to
      // the peak 41; farthest point 43 (mirrored 212), one level back -> 44.
      {"triangle", 44},
  };
  for (const auto& [name, t] : expected)
    EXPECT_EQ(autoThreshold(h, thresholdMethodFromString(name)), t) << name;
}

TEST(AutoThreshold, HandComputedThreeClusters) {
  Histogram256 h{};
  h[40] = 5, h[41] = 10, h[42] = 5, h[120] = 10, h[200] = 5, h[201] = 10, h[202] = 5;
  // Moments: p0 is close to 1/2 (nearly symmetric), between the cumulative shares 0.4 at 42
  // and 0.6 at 120: the first level whose share exceeds p0 is 120.
  EXPECT_EQ(autoThreshold(h, ThresholdMethod::Moments), 120);
  // Percentile: |0.4 - 0.5| at 42 equals |0.6 - 0.5| at 120 in exact arithmetic; the
  // first strict improvement wins: 42 or 120 depending on rounding, never anything else.
  const int p = autoThreshold(h, ThresholdMethod::Percentile);
  EXPECT_TRUE(p == 42 || p == 120) << p;
  // Mean (41*20 + 120*10 + 201*20)/50 = 120.8 -> 120.
  EXPECT_EQ(autoThreshold(h, ThresholdMethod::Mean), 120);
}

TEST(AutoThreshold, DefaultClipsADominantMode) {
  // A huge background peak at 30 (> 2x the second count) is clipped to 1.5x the second
  // count before the intermeans, so it does not drag the threshold towards itself.
  Histogram256 h{};
  for (int i = 20; i <= 40; ++i) h[static_cast<std::size_t>(i)] = 100;
  h[30] = 100000;
  for (int i = 150; i <= 170; ++i) h[static_cast<std::size_t>(i)] = 100;
  // With the clip both halves weigh the same: (30 + 160) / 2 = 95.
  EXPECT_EQ(autoThreshold(h, ThresholdMethod::Default), 95);
}

TEST(AutoThreshold, ImageJBilevelRule) {
  Histogram256 two{};
  two[30] = 1000, two[200] = 3;
  Histogram256 one{};
  one[77] = 50;
  Histogram256 black{};
  black[0] = 50;
  for (ThresholdMethod m : allThresholdMethods()) {
    EXPECT_EQ(autoThreshold(two, m), 199) << toString(m);
    EXPECT_EQ(autoThreshold(one, m), 76) << toString(m);
    EXPECT_EQ(autoThreshold(black, m), 0) << toString(m);
  }
  EXPECT_THROW(autoThreshold(Histogram256{}, ThresholdMethod::Otsu), InputError);
  Histogram256 negative{};
  negative[3] = -1;
  EXPECT_THROW(autoThreshold(negative, ThresholdMethod::Otsu), InputError);
}

TEST(AutoThreshold, EveryMethodStaysInRangeOnAwkwardHistograms) {
  std::mt19937 rng(4);
  std::vector<Histogram256> cases;
  Histogram256 ends{};
  ends[0] = 10, ends[1] = 1, ends[255] = 10;
  cases.push_back(ends);
  Histogram256 flat{};
  flat.fill(7);
  cases.push_back(flat);
  Histogram256 three{};
  three[0] = 1, three[128] = 1, three[255] = 1;
  cases.push_back(three);
  for (int k = 0; k < 40; ++k) {
    Histogram256 h{};
    const int n = 3 + static_cast<int>(rng() % 60);
    for (int i = 0; i < n; ++i) h[rng() % 256] += 1 + rng() % 5000;
    cases.push_back(h);
  }
  for (const Histogram256& h : cases)
    for (ThresholdMethod m : allThresholdMethods()) {
      const int t = autoThreshold(h, m);
      EXPECT_GE(t, 0) << toString(m);
      EXPECT_LE(t, 255) << toString(m);
      EXPECT_EQ(t, autoThreshold(h, m));
    }
}

// Histograms of synthetic two-class images and of the simulated station (grey and per
// channel): the images OpenCV's cv::threshold sees too.
std::vector<std::pair<std::string, cv::Mat>> testImages() {
  std::vector<std::pair<std::string, cv::Mat>> images;
  std::mt19937 rng(9);
  const struct { double a, sa, b, sb, share; } classes[] = {
      {60, 10, 180, 15, 0.5}, {40, 5, 120, 25, 0.8}, {100, 20, 140, 20, 0.3},
      {20, 8, 230, 6, 0.95},  {128, 30, 200, 10, 0.6}, {10, 3, 60, 30, 0.7}};
  int k = 0;
  for (const auto& c : classes) {
    cv::Mat img(240, 320, CV_8U);
    std::normal_distribution<double> na(c.a, c.sa), nb(c.b, c.sb);
    std::uniform_real_distribution<double> u(0, 1);
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        img.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(u(rng) < c.share ? na(rng) : nb(rng));
    images.emplace_back("synthetic" + std::to_string(k++), img);
  }
  sim::SceneOptions o;
  o.kind = sim::SceneKind::Station;
  o.width = 640;
  o.height = 480;
  const sim::RenderedSet set = sim::renderSet(o);
  cv::Mat grey;
  cv::cvtColor(set.lit[0], grey, cv::COLOR_BGR2GRAY);
  images.emplace_back("station-grey", grey);
  for (int ch = 0; ch < 3; ++ch) {
    cv::Mat plane;
    cv::extractChannel(set.ambient, plane, ch);
    images.emplace_back(std::string("station-ambient-") + "bgr"[ch], plane);
  }
  return images;
}

TEST(AutoThreshold, OtsuAndTriangleAgainstOpenCV) {
  int otsuExact = 0, triExact = 0, triWithin1 = 0, n = 0;
  for (const auto& [name, img] : testImages()) {
    const Histogram256 h = channelHistogram(img);
    cv::Mat dst;
    const int cvOtsu = static_cast<int>(cv::threshold(img, dst, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU));
    const int cvTri = static_cast<int>(cv::threshold(img, dst, 0, 255, cv::THRESH_BINARY | cv::THRESH_TRIANGLE));
    const int otsu = autoThreshold(h, ThresholdMethod::Otsu);
    const int tri = autoThreshold(h, ThresholdMethod::Triangle);
    std::printf("  %-20s otsu %3d (OpenCV %3d)  triangle %3d (OpenCV %3d)\n", name.c_str(), otsu,
                cvOtsu, tri, cvTri);
    ++n;
    otsuExact += otsu == cvOtsu;
    triExact += tri == cvTri;
    triWithin1 += std::abs(tri - cvTri) <= 1;
    EXPECT_EQ(otsu, cvOtsu) << name;
    EXPECT_LE(std::abs(tri - cvTri), 1) << name;
  }
  std::printf("  OpenCV: otsu exact %d/%d, triangle exact %d/%d, within 1 level %d/%d\n", otsuExact,
              n, triExact, n, triWithin1, n);
}

TEST(AutoThreshold, ChannelHistogramsAndBadImages) {
  cv::Mat bgr(4, 4, CV_8UC3, cv::Scalar(10, 20, 30));
  EXPECT_EQ(channelHistogram(bgr, 0)[10], 16);
  EXPECT_EQ(channelHistogram(bgr, 1)[20], 16);
  EXPECT_EQ(channelHistogram(bgr, 2)[30], 16);
  EXPECT_THROW(channelHistogram(cv::Mat()), InputError);
  EXPECT_THROW(channelHistogram(cv::Mat(4, 4, CV_16U, cv::Scalar(1000))), InputError);
  EXPECT_THROW(channelHistogram(cv::Mat(4, 4, CV_8U, cv::Scalar(1)), 2), InputError);
}

}  // namespace
}  // namespace vigil::segment
