// Multi-frame enhancement against ground truth: frames made from a sharp station render by
// known sub-pixel shifts, 2× area down-sampling, noise and 8-bit quantisation.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vigil/core/error.h"
#include "vigil/enhance/multi_frame.h"
#include "vigil/hw/sim/render_set.h"

namespace vigil {
namespace {

cv::Mat sharpStation() {
  sim::SceneOptions o;
  o.kind = sim::SceneKind::Station;
  o.noiseSigma = 0.0;
  o.ambient = 0.5;
  o.width = 640;
  o.height = 480;
  return sim::renderSet(o).lit[0];
}

struct Sequence {
  std::vector<cv::Mat> frames;
  std::vector<cv::Point2d> shifts;  // low-resolution pixels
};

Sequence makeSequence(const cv::Mat& truth, int n, double noise, std::uint32_t seed, double reach = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-reach, reach);
  Sequence s;
  cv::RNG noiseRng(seed);
  for (int k = 0; k < n; ++k) {
    const cv::Point2d shift = k == 0 ? cv::Point2d(0, 0) : cv::Point2d(u(rng), u(rng));
    const cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, 2 * shift.x, 0, 1, 2 * shift.y);
    cv::Mat moved, small, f;
    cv::warpAffine(truth, moved, t, truth.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
    cv::resize(moved, small, truth.size() / 2, 0, 0, cv::INTER_AREA);
    small.convertTo(f, CV_32F);
    cv::Mat n3(f.size(), f.type());
    noiseRng.fill(n3, cv::RNG::NORMAL, 0, noise);
    f += n3;
    f.convertTo(small, CV_8U);
    s.frames.push_back(small);
    s.shifts.push_back(shift);
  }
  return s;
}

double croppedPsnr(const cv::Mat& a, const cv::Mat& b) {
  const cv::Rect inner(16, 16, a.cols - 32, a.rows - 32);
  return psnr(a(inner), b(inner));
}

// cv::phaseCorrelate's peak interpolation: measured within 0.05 px on these sequences.
TEST(MultiFrame, RegistersSubPixelShifts) {
  const cv::Mat truth = sharpStation();
  const Sequence seq = makeSequence(truth, 6, 2.0, 7);
  const EnhanceResult r = enhanceFrames(seq.frames, EnhanceOptions{});
  ASSERT_EQ(r.shifts.size(), 6u);
  for (size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(r.shifts[k].x, seq.shifts[k].x, 0.06) << k;
    EXPECT_NEAR(r.shifts[k].y, seq.shifts[k].y, 0.06) << k;
  }
}

TEST(MultiFrame, BeatsBicubicUpscalingOfOneFrame) {
  const cv::Mat truth = sharpStation();
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const Sequence seq = makeSequence(truth, 6, 2.0, seed);
    const EnhanceResult r = enhanceFrames(seq.frames, EnhanceOptions{});
    ASSERT_EQ(r.image.size(), truth.size());
    cv::Mat bicubic;
    cv::resize(seq.frames[0], bicubic, truth.size(), 0, 0, cv::INTER_CUBIC);
    const double gain = croppedPsnr(truth, r.image) - croppedPsnr(truth, bicubic);
    std::cout << "seed " << seed << ": enhanced " << croppedPsnr(truth, r.image) << " dB, bicubic "
              << croppedPsnr(truth, bicubic) << " dB, gain " << gain << " dB\n";
    EXPECT_GE(gain, 1.5);
  }
}

// The setting: 6 frames, random shifts of up to ±2 low-resolution pixels, 2× area
// down-sampling, noise σ = 2; the gain over bicubic up-scaling of frame 1 holds ≥ 1.5 dB
// (accuracy only; the time is measured in tests/bench/bench_enhance.cpp).
TEST(MultiFrame, GainOverBicubicWithTwoPixelShifts) {
  const cv::Mat truth = sharpStation();
  for (std::uint32_t seed : {11u, 12u, 13u, 14u}) {
    const Sequence seq = makeSequence(truth, 6, 2.0, seed, 2.0);
    const EnhanceResult r = enhanceFrames(seq.frames, EnhanceOptions{});
    cv::Mat bicubic;
    cv::resize(seq.frames[0], bicubic, truth.size(), 0, 0, cv::INTER_CUBIC);
    const double gain = croppedPsnr(truth, r.image) - croppedPsnr(truth, bicubic);
    std::cout << "±2 px, seed " << seed << ": gain " << gain << " dB\n";
    EXPECT_GE(gain, 1.5) << seed;
  }
}

TEST(MultiFrame, RadialDistortionRoundTrip) {
  const cv::Mat truth = sharpStation();
  // Distort with the inverse model approximately (k1 small) and check undistortion helps.
  const cv::Mat distorted = undistortRadial(truth, -0.05);
  const cv::Mat restored = undistortRadial(distorted, 0.05);
  EXPECT_GT(croppedPsnr(truth, restored), croppedPsnr(truth, distorted) + 3.0);
}

TEST(MultiFrame, BadInputIsRejected) {
  const cv::Mat a(48, 64, CV_8UC3, cv::Scalar::all(10)), b(40, 64, CV_8UC3, cv::Scalar::all(10));
  EXPECT_THROW(enhanceFrames({a}, EnhanceOptions{}), InputError);
  EXPECT_THROW(enhanceFrames({a, b}, EnhanceOptions{}), InputError);
  EXPECT_THROW(enhanceFrames({a, cv::Mat(48, 64, CV_8UC1, cv::Scalar(1))}, EnhanceOptions{}), InputError);
  EXPECT_THROW(enhanceFrames({a, cv::Mat(48, 64, CV_16UC3)}, EnhanceOptions{}), InputError);
  EXPECT_THROW(enhanceFrames({cv::Mat(8, 8, CV_8UC1), cv::Mat(8, 8, CV_8UC1)}, EnhanceOptions{}), InputError);
  EnhanceOptions bad;
  bad.scale = 9;
  EXPECT_THROW(enhanceFrames({a, a}, bad), InputError);
  // Constant frames: no texture to register, still a finite result.
  const EnhanceResult r = enhanceFrames({a, a, a}, EnhanceOptions{});
  EXPECT_EQ(r.image.size(), cv::Size(128, 96));
  for (const auto& s : r.shifts) EXPECT_TRUE(std::isfinite(s.x) && std::isfinite(s.y));
}

}  // namespace
}  // namespace vigil
