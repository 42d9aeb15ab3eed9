// k1 from line straightness on the simulated station: a render distorted with a known k1
// (the forward model, cv::remap), the estimate against the truth; the inverse model; and
// images without lines.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>

#include "vigil/calib/radial_from_lines.h"
#include "vigil/core/error.h"
#include "vigil/enhance/multi_frame.h"
#include "vigil/hw/sim/render_set.h"

namespace vigil {
namespace {

const cv::Mat& stationFrame(int seed) {
  static std::map<int, cv::Mat> frames;
  if (!frames.count(seed)) {
    sim::SceneOptions o;
    o.seed = std::uint32_t(seed);
    o.timeSeconds = 2.5 * seed;
    frames[seed] = sim::renderSet(o).lit.front().clone();
  }
  return frames[seed];
}

// What a 1280×960 camera with this k1 sees, without the black corners a remap of a
// 1280×960 render would leave (their curved border is itself a perfect plumb line): the
// station rendered at 1600×1200 (same field of view per pixel), distorted with k1 scaled
// to that half diagonal, and its centre cropped.
cv::Mat distortedStation(int seed, double k1) {
  static std::map<int, cv::Mat> big;
  if (!big.count(seed)) {
    sim::SceneOptions o;
    o.seed = std::uint32_t(seed);
    o.timeSeconds = 2.5 * seed;
    o.width = 1600, o.height = 1200;
    big[seed] = sim::renderSet(o).lit.front().clone();
  }
  const double ratio = std::hypot(1279.0, 959.0) / std::hypot(1599.0, 1199.0);
  const cv::Mat d = distortRadial(big[seed], k1 / (ratio * ratio));
  return d(cv::Rect(160, 120, 1280, 960)).clone();
}

TEST(RadialFromLines, InverseOfTheModel) {
  const double cx = 639.5, cy = 479.5, norm = std::hypot(cx, cy);
  for (double k1 : {-0.12, -0.05, 0.0, 0.07, 0.3})
    for (auto [x, y] : {std::pair<double, double>{0, 0}, {1279, 959}, {100, 700}, {639.5, 479.5}}) {
      double ux = x, uy = y;
      ASSERT_TRUE(undistortPoint(k1, cx, cy, norm, ux, uy)) << k1;
      const double r2 = (std::pow(ux - cx, 2) + std::pow(uy - cy, 2)) / (norm * norm);
      EXPECT_NEAR(cx + (ux - cx) * (1 + k1 * r2), x, 1e-6);
      EXPECT_NEAR(cy + (uy - cy) * (1 + k1 * r2), y, 1e-6);
    }
  double x = 0, y = 0;  // the corner folds over for strong barrel distortion
  EXPECT_FALSE(undistortPoint(-0.3, cx, cy, norm, x, y));
}

// Station renders (seeds 1 and 4) through lenses from barrel to pincushion. Tolerance
// 0.006 (measured when written: largest error 0.0051, mean 0.0019 over these ten); at the
// image's side midpoints that is 2.5 px of the model's displacement.
TEST(RadialFromLines, RecoversTheK1OfADistortedStationRender) {
  for (int seed : {1, 4}) {
    for (double k1 : {-0.10, -0.04, 0.0, 0.05, 0.12}) {
      const cv::Mat distorted = distortedStation(seed, k1);
      const RadialEstimate e = estimateRadialK1(distorted);
      std::printf("seed %d k1 %+.3f: estimate %+.4f (%d chains, %d points, rms %.2f -> %.2f px)\n", seed, k1,
                  e.k1, e.chains, e.points, e.rmsBefore, e.rmsAfter);
      EXPECT_NEAR(e.k1, k1, 0.006) << "seed " << seed;
      EXPECT_GE(e.chains, 8);
    }
  }
}

// Removing the estimate with the enhancement's undistortRadial gives back the render.
TEST(RadialFromLines, UndistortingWithTheEstimateRestoresTheRender) {
  const cv::Mat& frame = stationFrame(1);
  const cv::Mat distorted = distortRadial(frame, 0.08);
  const RadialEstimate e = estimateRadialK1(distorted);
  const cv::Mat restored = undistortRadial(distorted, e.k1);
  const cv::Rect inner(160, 120, 960, 720);  // the corners left the distorted frame
  EXPECT_GT(psnr(frame(inner), restored(inner)), psnr(frame(inner), distorted(inner)) + 6.0);
}

// A dark frame (the station under its 20 % ambient light alone) has few, faint edges: the
// estimate is refused or near the true 0, never a confident wrong k1 (seed 2 gave 0.117
// before the observability check).
TEST(RadialFromLines, DarkFramesGiveNoWrongEstimate) {
  for (int seed : {1, 2, 3, 4}) {
    sim::SceneOptions o;
    o.seed = std::uint32_t(seed);
    const cv::Mat dark = sim::renderSet(o).ambient;
    try {
      const RadialEstimate e = estimateRadialK1(dark);
      EXPECT_LT(std::abs(e.k1), 0.01) << "seed " << seed << ": " << e.chains << " chains";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("k1"), std::string::npos) << e.what();
    }
  }
}

TEST(RadialFromLines, ImagesWithoutLongLinesAreInputErrors) {
  EXPECT_THROW(estimateRadialK1(cv::Mat()), InputError);
  EXPECT_THROW(estimateRadialK1(cv::Mat::zeros(32, 32, CV_8U)), InputError);
  EXPECT_THROW(estimateRadialK1(cv::Mat::zeros(480, 640, CV_8U)), InputError);
  cv::Mat noise(480, 640, CV_8U);
  cv::randu(noise, 0, 255);
  EXPECT_THROW(estimateRadialK1(noise), InputError);
  // A huge still is measured on a reduced copy: the same k1, in a bounded time.
  cv::Mat huge;
  cv::resize(distortedStation(1, 0.05), huge, cv::Size(6400, 4800), 0, 0, cv::INTER_CUBIC);
  EXPECT_NEAR(estimateRadialK1(huge).k1, 0.05, 0.006);
  cv::Mat sixteen;
  stationFrame(1).convertTo(sixteen, CV_16UC3, 257.0);
  EXPECT_NO_THROW(estimateRadialK1(sixteen));
}

}  // namespace
}  // namespace vigil
