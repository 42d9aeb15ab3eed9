// Fuzzy C-means on the colour histogram against plain per-pixel FCM, centre accuracy, the
// automatic cluster count on synthetic scenes, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>

#include "synthetic_regions.h"
#include "vigil/core/error.h"
#include "vigil/segment/cluster_count.h"
#include "vigil/segment/fuzzy_cmeans.h"

namespace vigil::segment {
namespace {

using test::makeRegions;
using test::plainPerPixelFcm;

double maxChannelDifference(const cv::Vec3d& a, const cv::Vec3d& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// Largest over true colours of the distance (max over channels) to the nearest centre.
double worstTrueColour(const std::vector<cv::Vec3d>& truth, const std::vector<cv::Vec3d>& centres) {
  double worst = 0.0;
  for (const cv::Vec3d& t : truth) {
    double best = 1e300;
    for (const cv::Vec3d& c : centres) best = std::min(best, maxChannelDifference(t, c));
    worst = std::max(worst, best);
  }
  return worst;
}

void expectFinite(const FcmResult& r) {
  for (const cv::Vec3d& v : r.centres)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(v[k]));
  EXPECT_TRUE(std::isfinite(r.objective));
}

struct MatchCase {
  int width, height, regions, clusters;
  double sigma, m;
};

class MatchesPerPixel : public ::testing::TestWithParam<MatchCase> {};

TEST_P(MatchesPerPixel, CentresWithinOneGreyLevelOfPlainFcm) {
  const MatchCase p = GetParam();
  const auto scene = makeRegions(p.width, p.height, p.regions, p.sigma, 11u + static_cast<unsigned>(p.clusters));
  FcmOptions o;
  o.clusters = p.clusters;
  o.m = p.m;
  o.seed = 5;
  const FcmResult fast = fuzzyCMeans(scene.image, o);
  ASSERT_TRUE(fast.converged);
  const auto plain = plainPerPixelFcm(scene.image, fast.initialCentres, o.m, o.eps, o.maxIterations);
  ASSERT_EQ(plain.centres.size(), fast.centres.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < plain.centres.size(); ++i)
    worst = std::max(worst, maxChannelDifference(plain.centres[i], fast.centres[i]));
  std::printf("  %dx%d c=%d m=%.1f: %d bins, histogram vs per-pixel centres differ by at most "
              "%.4f levels; J %.6g vs %.6g; iterations %d vs %d\n",
              p.width, p.height, p.clusters, p.m, fast.histogramPoints, worst, fast.objective,
              plain.objective, fast.iterations, plain.iterations);
  EXPECT_LT(worst, 1.0);
  EXPECT_NEAR(fast.objective / plain.objective, 1.0, 0.01);
  expectFinite(fast);
}

INSTANTIATE_TEST_SUITE_P(Segment, MatchesPerPixel,
                         ::testing::Values(MatchCase{320, 240, 4, 4, 6.0, 2.0},
                                           MatchCase{320, 240, 5, 3, 10.0, 2.0},
                                           MatchCase{320, 240, 3, 6, 12.0, 2.0},
                                           MatchCase{320, 240, 4, 4, 6.0, 1.5},
                                           MatchCase{320, 240, 4, 5, 8.0, 3.0},
                                           MatchCase{640, 480, 6, 6, 8.0, 2.0}));

TEST(Fcm, FewColoursAreClusteredExactly) {
  // 12 distinct colours, two of them inside one 6-bit bin: exact histogram, same as per pixel.
  cv::Mat image(60, 80, CV_8UC3);
  const cv::Vec3b palette[] = {{10, 10, 10},   {11, 11, 11},  {200, 30, 30}, {205, 35, 28},
                               {30, 200, 30},  {25, 190, 40}, {30, 30, 200}, {40, 20, 210},
                               {220, 220, 30}, {210, 230, 20}, {128, 128, 128}, {120, 130, 140}};
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) image.at<cv::Vec3b>(y, x) = palette[(x / 7 + y * 3) % 12];
  EXPECT_EQ(distinctColours(image), 12);
  FcmOptions o;
  o.clusters = 5;
  const FcmResult r = fuzzyCMeans(image, o);
  EXPECT_TRUE(r.exactColours);
  EXPECT_EQ(r.histogramPoints, 12);
  const auto plain = plainPerPixelFcm(image, r.initialCentres, o.m, o.eps, o.maxIterations);
  for (std::size_t i = 0; i < plain.centres.size(); ++i)
    EXPECT_LT(maxChannelDifference(plain.centres[i], r.centres[i]), 1e-4);  // float distances
  EXPECT_NEAR(r.objective, plain.objective, 1e-5 * plain.objective);
  EXPECT_EQ(r.iterations, plain.iterations);
}

TEST(Fcm, FiveRegionsAtFullSizeEveryColourWithinFourLevels) {
  const auto scene = makeRegions(1280, 960, 5, 8.0, 2024);
  FcmOptions o;
  o.clusters = 5;
  o.memberships = true;
  const FcmResult r = fuzzyCMeans(scene.image, o);
  const double worst = worstTrueColour(scene.colours, r.centres);
  std::printf("  1280x960, 5 regions, sigma 8: worst true colour %.3f levels from its centre, "
              "%d iterations, %d bins\n", worst, r.iterations, r.histogramPoints);
  EXPECT_LE(worst, 4.0);
  // Hard labels agree with the truth (up to the cluster order) on nearly every pixel.
  std::vector<int> map(5);
  for (int t = 0; t < 5; ++t) {
    double best = 1e300;
    for (int i = 0; i < 5; ++i) {
      const double d = cv::norm(scene.colours[static_cast<std::size_t>(t)] - r.centres[static_cast<std::size_t>(i)]);
      if (d < best) best = d, map[static_cast<std::size_t>(t)] = i;
    }
  }
  int agree = 0;
  for (int y = 0; y < scene.truth.rows; ++y)
    for (int x = 0; x < scene.truth.cols; ++x)
      agree += r.labels.at<std::uint8_t>(y, x) == map[scene.truth.at<std::uint8_t>(y, x)];
  EXPECT_GT(agree, 0.995 * static_cast<double>(scene.truth.total()));
  // Memberships: one CV_32F image per cluster, summing to 1, labels = argmax.
  ASSERT_EQ(r.memberships.size(), 5u);
  for (int y = 0; y < 960; y += 37)
    for (int x = 0; x < 1280; x += 41) {
      double sum = 0.0, best = -1.0;
      int arg = -1;
      for (int i = 0; i < 5; ++i) {
        const float u = r.memberships[static_cast<std::size_t>(i)].at<float>(y, x);
        ASSERT_TRUE(std::isfinite(u));
        sum += u;
        if (u > best) best = u, arg = i;
      }
      EXPECT_NEAR(sum, 1.0, 1e-5);
      EXPECT_EQ(arg, r.labels.at<std::uint8_t>(y, x));
    }
  // Largest cluster first.
  for (std::size_t i = 1; i < r.share.size(); ++i) EXPECT_GE(r.share[i - 1], r.share[i]);
}

TEST(ColourHistogram, BinsHoldTheCountMeanAndScatterOfTheirPixels) {
  // Low noise on large regions: many bins hold thousands of pixels (the packed bin sums
  // overflow into spill records several times), others a handful.
  const auto scene = makeRegions(640, 480, 4, 2.5, 5);
  for (int bits = 4; bits <= 7; ++bits) {
    const ColourHistogram h = buildColourHistogram(scene.image, bits);
    ASSERT_FALSE(h.exact);
    const int shift = 8 - bits;
    struct Sums { double n = 0, b = 0, g = 0, r = 0, sq = 0; };
    std::map<std::uint32_t, Sums> bins;
    for (int y = 0; y < scene.image.rows; ++y)
      for (int x = 0; x < scene.image.cols; ++x) {
        const cv::Vec3b p = scene.image.at<cv::Vec3b>(y, x);
        const std::uint32_t key = (std::uint32_t{p[0]} >> shift << (2 * bits)) |
                                  (std::uint32_t{p[1]} >> shift << bits) | (std::uint32_t{p[2]} >> shift);
        Sums& s = bins[key];
        s.n += 1, s.b += p[0], s.g += p[1], s.r += p[2];
        s.sq += double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2];
      }
    ASSERT_EQ(h.size(), static_cast<int>(bins.size())) << bits;
    double largest = 0.0;
    int k = 0;
    for (const auto& [key, s] : bins) {  // key order, as the histogram
      const auto i = static_cast<std::size_t>(k++);
      ASSERT_EQ(h.keys[i], key) << bits;
      ASSERT_EQ(h.weights[i], s.n) << bits;
      const cv::Vec3d mean(s.b / s.n, s.g / s.n, s.r / s.n);
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(h.colours[i][ch], mean[ch], 1e-4) << bits;
      ASSERT_NEAR(h.scatter[i], s.sq - s.n * mean.dot(mean), 1e-6 * s.sq) << bits;
      largest = std::max(largest, s.n);
    }
    EXPECT_GT(largest, 3000.0) << bits;
    EXPECT_EQ(h.totalWeight, static_cast<double>(scene.image.total()));
  }
}

// Nearest centre of a colour, lowest index among equals (the definition of the hard label).
int nearestCentre(const cv::Vec3b& p, const std::vector<cv::Vec3d>& centres) {
  int best = 0;
  double bestD = 1e300;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const cv::Vec3d d = cv::Vec3d(p[0], p[1], p[2]) - centres[i];
    if (d.dot(d) < bestD) bestD = d.dot(d), best = static_cast<int>(i);
  }
  return best;
}

TEST(Fcm, EveryPixelIsLabelledWithItsNearestCentre) {
  // Odd widths (the vector pixel passes end rows in plain code), a view into a larger image
  // (rows not contiguous), every bin size, many clusters (many bins straddle cells).
  const auto scene = makeRegions(333, 197, 7, 14.0, 99);
  const cv::Mat view = scene.image(cv::Rect(3, 5, 301, 181));
  for (int bits = 4; bits <= 7; ++bits)
    for (int clusters : {2, 7, 12}) {
      FcmOptions o;
      o.clusters = clusters;
      o.histogramBits = bits;
      const FcmResult r = fuzzyCMeans(view, o);
      ASSERT_EQ(r.labels.size(), view.size());
      int wrong = 0;
      for (int y = 0; y < view.rows; ++y)
        for (int x = 0; x < view.cols; ++x)
          wrong += r.labels.at<std::uint8_t>(y, x) != nearestCentre(view.at<cv::Vec3b>(y, x), r.centres);
      EXPECT_EQ(wrong, 0) << bits << " bits, " << clusters << " clusters";
    }
}

TEST(Fcm, SeededAndDeterministic) {
  const auto scene = makeRegions(200, 150, 4, 7.0, 3);
  FcmOptions o;
  o.clusters = 4;
  o.seed = 77;
  const FcmResult a = fuzzyCMeans(scene.image, o), b = fuzzyCMeans(scene.image, o);
  ASSERT_EQ(a.centres.size(), b.centres.size());
  for (std::size_t i = 0; i < a.centres.size(); ++i) EXPECT_EQ(a.centres[i], b.centres[i]);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(cv::countNonZero(a.labels != b.labels), 0);
  o.seed = 78;
  const FcmResult c = fuzzyCMeans(scene.image, o);
  EXPECT_LE(worstTrueColour(scene.colours, c.centres), 4.0);
}

TEST(Fcm, ObjectiveDoesNotIncrease) {
  const auto scene = makeRegions(160, 120, 5, 9.0, 8);
  FcmOptions o;
  o.clusters = 5;
  double previous = 1e300;
  for (int iterations = 1; iterations <= 12; ++iterations) {
    o.maxIterations = iterations;
    const FcmResult r = fuzzyCMeans(scene.image, o);
    EXPECT_LE(r.objective, previous * (1 + 1e-9)) << iterations;
    previous = r.objective;
  }
}

TEST(FcmAuto, PicksTheTrueNumberOfRegionsOnNinetyPercentOfScenes) {
  int correct = 0, total = 0;
  std::string misses;
  for (int regions = 3; regions <= 8; ++regions)
    for (int k = 0; k < 10; ++k) {
      const std::uint32_t seed = 1000u + static_cast<std::uint32_t>(regions * 100 + k);
      const double sigma = 3.0 + (k % 5) * 2.0;  // 3..11 levels
      const auto scene = makeRegions(320, 240, regions, sigma, seed);
      AutoClusterOptions o;
      o.fcm.seed = seed;
      const AutoClusterResult r = fuzzyCMeansAuto(scene.image, o);
      ASSERT_EQ(r.candidates.size(), 9u);
      for (const ClusterCandidate& c : r.candidates) {
        EXPECT_TRUE(std::isfinite(c.xieBeni));
        EXPECT_GT(c.partitionCoefficient, 0.0);
      }
      ++total;
      if (r.clusters == regions) ++correct;
      else misses += " " + std::to_string(regions) + "->" + std::to_string(r.clusters) + "(s" +
                     std::to_string(static_cast<int>(sigma)) + ")";
    }
  std::printf("  auto count: %d of %d synthetic scenes (3-8 regions, sigma 3-11) correct;%s\n",
              correct, total, misses.empty() ? " no misses" : (" misses:" + misses).c_str());
  EXPECT_GE(correct, 0.9 * total);
}

TEST(FcmAuto, SingleColourImageGivesOneCluster) {
  const cv::Mat image(40, 50, CV_8UC3, cv::Scalar(12, 200, 90));
  const AutoClusterResult r = fuzzyCMeansAuto(image, AutoClusterOptions{});
  EXPECT_EQ(r.clusters, 1);
  ASSERT_EQ(r.fcm.centres.size(), 1u);
  EXPECT_NEAR(cv::norm(r.fcm.centres[0] - cv::Vec3d(12, 200, 90)), 0.0, 1e-9);
  EXPECT_EQ(cv::countNonZero(r.fcm.labels), 0);
}

TEST(FcmAuto, RangeIsClampedToTheDistinctColours) {
  cv::Mat image(30, 30, CV_8UC3, cv::Scalar(0, 0, 0));
  image(cv::Rect(0, 0, 15, 30)).setTo(cv::Scalar(255, 255, 255));
  image(cv::Rect(15, 0, 15, 10)).setTo(cv::Scalar(0, 0, 255));
  const AutoClusterResult r = fuzzyCMeansAuto(image, AutoClusterOptions{});
  EXPECT_EQ(r.candidates.size(), 2u);  // c = 2, 3
  EXPECT_EQ(r.clusters, 3);
  EXPECT_LT(worstTrueColour({{0, 0, 0}, {255, 255, 255}, {0, 0, 255}}, r.fcm.centres), 1e-6);
}

TEST(FcmBadInput, ClearErrors) {
  FcmOptions o;
  EXPECT_THROW(fuzzyCMeans(cv::Mat(), o), InputError);
  EXPECT_THROW(fuzzyCMeans(cv::Mat(10, 10, CV_16UC3, cv::Scalar(1000, 2000, 3000)), o), InputError);
  EXPECT_THROW(fuzzyCMeans(cv::Mat(10, 10, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5)), o), InputError);
  const cv::Mat image(10, 10, CV_8UC3, cv::Scalar(1, 2, 3));
  o.clusters = 0;
  EXPECT_THROW(fuzzyCMeans(image, o), InputError);
  o.clusters = 256;
  EXPECT_THROW(fuzzyCMeans(image, o), InputError);
  o.clusters = 2;  // more than the one distinct colour
  try {
    fuzzyCMeans(image, o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 distinct colour"), std::string::npos) << e.what();
  }
  o.clusters = 1;
  o.m = 1.0;
  EXPECT_THROW(fuzzyCMeans(image, o), InputError);
  o.m = std::nan("");
  EXPECT_THROW(fuzzyCMeans(image, o), InputError);
  o.m = 2.0;
  o.eps = 0.0;
  EXPECT_THROW(fuzzyCMeans(image, o), InputError);
  o.eps = std::nan("");
  EXPECT_THROW(fuzzyCMeans(image, o), InputError);
}

TEST(FcmBadInput, DegenerateButValidImages) {
  FcmOptions o;
  o.clusters = 1;
  // 1x1: one cluster at the pixel's colour.
  const cv::Mat one(1, 1, CV_8UC3, cv::Scalar(9, 99, 199));
  FcmResult r = fuzzyCMeans(one, o);
  ASSERT_EQ(r.centres.size(), 1u);
  EXPECT_NEAR(cv::norm(r.centres[0] - cv::Vec3d(9, 99, 199)), 0.0, 1e-9);
  EXPECT_EQ(r.objective, 0.0);
  // One cluster of a two-colour image: the mean colour.
  cv::Mat two(2, 2, CV_8UC3, cv::Scalar(0, 0, 0));
  two.at<cv::Vec3b>(0, 0) = cv::Vec3b(100, 100, 100);
  r = fuzzyCMeans(two, o);
  EXPECT_NEAR(cv::norm(r.centres[0] - cv::Vec3d(25, 25, 25)), 0.0, 1e-9);
  // Exactly as many clusters as colours: the colours themselves, no NaN.
  o.clusters = 2;
  r = fuzzyCMeans(two, o);
  expectFinite(r);
  EXPECT_LT(worstTrueColour({{0, 0, 0}, {100, 100, 100}}, r.centres), 1e-9);
  EXPECT_NEAR(r.share[0], 0.75, 1e-12);
  // Black and white only (a centre at black: the relative stopping rule must not divide by 0).
  cv::Mat bw(8, 8, CV_8UC3, cv::Scalar(0, 0, 0));
  bw(cv::Rect(0, 0, 4, 8)).setTo(cv::Scalar(255, 255, 255));
  r = fuzzyCMeans(bw, o);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(worstTrueColour({{0, 0, 0}, {255, 255, 255}}, r.centres), 1e-9);
  // Grey and BGRA inputs.
  cv::Mat grey(20, 20, CV_8UC1, cv::Scalar(40));
  grey(cv::Rect(0, 0, 10, 20)).setTo(200);
  r = fuzzyCMeans(grey, o);
  EXPECT_LT(worstTrueColour({{40, 40, 40}, {200, 200, 200}}, r.centres), 1e-9);
  cv::Mat bgra(20, 20, CV_8UC4, cv::Scalar(1, 2, 3, 0));
  bgra(cv::Rect(0, 0, 10, 20)).setTo(cv::Scalar(50, 60, 70, 255));
  r = fuzzyCMeans(bgra, o);
  EXPECT_LT(worstTrueColour({{1, 2, 3}, {50, 60, 70}}, r.centres), 1e-9);
}

}  // namespace
}  // namespace vigil::segment

namespace {

// scoreClustering is public: any centres reach the FCM pass through it. Bad ones are named;
// many centres at m != 2 (the point-by-point path) are scored, not a stack overrun.
TEST(ScoreClustering, BadCentresAndFuzzifierAreNamed) {
  cv::Mat image(64, 64, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
  const vigil::segment::ColourHistogram h = vigil::segment::buildColourHistogram(image, 6);
  std::vector<cv::Vec3d> many(255);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = cv::Vec3d(i, 255.0 - i, (3.0 * i) - 256.0 * std::floor(3.0 * i / 256.0));
  const vigil::segment::ClusterCandidate score = vigil::segment::scoreClustering(h, many, 3.0);
  EXPECT_EQ(score.clusters, 255);
  EXPECT_TRUE(std::isfinite(score.objective));
  EXPECT_GT(score.partitionCoefficient, 0.0);
  many.push_back(cv::Vec3d(1, 2, 3));
  EXPECT_THROW(vigil::segment::scoreClustering(h, many, 3.0), vigil::InputError);
  EXPECT_THROW(vigil::segment::scoreClustering(h, {}, 2.0), vigil::InputError);
  EXPECT_THROW(vigil::segment::scoreClustering(h, {cv::Vec3d(1, 2, 3)}, 1.0), vigil::InputError);
  EXPECT_THROW(vigil::segment::scoreClustering(h, {cv::Vec3d(1, std::nan(""), 3)}, 2.0), vigil::InputError);
  EXPECT_THROW(vigil::segment::scoreClustering(vigil::segment::ColourHistogram(), {cv::Vec3d(1, 2, 3)}, 2.0),
               vigil::InputError);
}

}  // namespace
