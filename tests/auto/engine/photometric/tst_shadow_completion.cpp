// Attached-shadow completion, the solve policy of every command: two distant or two near
// lights complete the pixels one light leaves in attached shadow with that light's terminator
// normal, flag them in NormalMap::completed (never in mask), and leave cast shadows (dark
// under both) and saturated pixels alone.

#include <gtest/gtest.h>
#include <cmath>

#include "vigil/photometric/photometric_stereo.h"

namespace vigil {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d dirXz(double degFromZ) { return {std::sin(degFromZ * kDeg), 0.0, std::cos(degFromZ * kDeg)}; }

// A horizontal cylinder profile across x (normals in the x–z plane), radius 60 px, in a
// 160×40 image; I = albedo · E · max(0, L·N).
cv::Mat profileNormals() {
  cv::Mat n(40, 160, CV_32FC3);
  for (int y = 0; y < n.rows; ++y)
    for (int x = 0; x < n.cols; ++x) {
      const double u = std::clamp((x - 79.5) / 60.0, -0.999, 0.999);
      n.at<cv::Vec3f>(y, x) = cv::Vec3f(static_cast<float>(u), 0.0f, static_cast<float>(std::sqrt(1 - u * u)));
    }
  return n;
}

cv::Mat shade(const cv::Mat& n, const Eigen::Vector3d& l, double albedo, double e) {
  cv::Mat out(n.size(), CV_32F);
  for (int y = 0; y < n.rows; ++y)
    for (int x = 0; x < n.cols; ++x) {
      const cv::Vec3f v = n.at<cv::Vec3f>(y, x);
      out.at<float>(y, x) = static_cast<float>(albedo * e * std::max(0.0, l.x() * v[0] + l.z() * v[2]));
    }
  return out;
}

TEST(ShadowCompletion, PolicyCompletesAndTheBareSolverDoesNot) {
  EXPECT_TRUE(PhotometricOptions::policy().completeShadows);
  EXPECT_FALSE(PhotometricOptions().completeShadows);
  const cv::Mat n = profileNormals();
  const Eigen::Vector3d l1 = dirXz(-50.0), l2 = dirXz(50.0);
  const std::vector<cv::Mat> f = {shade(n, l1, 0.6, 0.75), shade(n, l2, 0.6, 0.75)};
  const std::vector<LightSource> lights = {LightSource::distant(l1, 0.75), LightSource::distant(l2, 0.75)};
  const NormalMap bare = PhotometricStereo(lights).solve(f);
  EXPECT_TRUE(bare.completed.empty());
  const NormalMap m = PhotometricStereo(lights, PhotometricOptions::policy()).solve(f);
  ASSERT_FALSE(m.completed.empty());
  EXPECT_EQ(cv::countNonZero(m.mask != bare.mask), 0);  // measured pixels unchanged
  EXPECT_EQ(cv::countNonZero(m.mask & m.completed), 0);
  // Normals tilted beyond 40° lie in one light's attached shadow: all completed, with the
  // terminator (±40°), which bounds the truth from the camera's side. Those a little short of
  // it are only dim (below the dark threshold): completed with the plain solve, exact here.
  int completed = 0;
  for (int x = 0; x < n.cols; ++x) {
    const double tilt = std::asin(n.at<cv::Vec3f>(20, x)[0]) / kDeg;
    if (std::abs(tilt) > 40.5) EXPECT_TRUE(m.completed.at<std::uint8_t>(20, x)) << x;
    if (!m.completed.at<std::uint8_t>(20, x)) continue;
    ++completed;
    EXPECT_GT(std::abs(tilt), 37.0) << x;
    const double got = std::atan2(m.nx.at<float>(20, x), m.nz.at<float>(20, x)) / kDeg;
    EXPECT_NEAR(got, std::abs(tilt) >= 40.0 ? std::copysign(40.0, tilt) : tilt, 1e-2) << x;
    EXPECT_GT(m.albedo.at<float>(20, x), 0.0f);
  }
  EXPECT_GT(completed, 40);
  EXPECT_NEAR(m.completedFraction(), cv::countNonZero(m.completed) / static_cast<double>(m.completed.total()), 1e-12);
}

TEST(ShadowCompletion, NearLightsCompleteLikeDistantOnes) {
  // Near lights far away (1 km) are distant lights: the same pixels completed, the same normals.
  const cv::Mat n = profileNormals();
  const Eigen::Vector3d l1 = dirXz(-45.0), l2 = dirXz(48.0);
  const std::vector<cv::Mat> f = {shade(n, l1, 0.5, 0.7), shade(n, l2, 0.5, 0.7)};
  const Eigen::Vector3d aim(0.0, 0.0, -2.0);
  PhotometricOptions o = PhotometricOptions::policy();
  o.nearDistance = 2.0;
  o.focalPx = 1e7;  // the whole image within micro-radians of the axis
  const NormalMap near = PhotometricStereo({LightSource::near(aim + 1000.0 * l1, aim, 0.7),
                                            LightSource::near(aim + 1000.0 * l2, aim, 0.7)}, o)
                             .solve(f);
  const NormalMap far = PhotometricStereo({LightSource::distant(l1, 0.7), LightSource::distant(l2, 0.7)},
                                          PhotometricOptions::policy())
                            .solve(f);
  ASSERT_FALSE(near.completed.empty());
  EXPECT_GT(cv::countNonZero(far.completed), 20);
  EXPECT_EQ(cv::countNonZero(near.completed != far.completed), 0);
  EXPECT_EQ(cv::countNonZero(near.mask != far.mask), 0);
  for (int x = 0; x < n.cols; ++x) {
    EXPECT_NEAR(near.nx.at<float>(20, x), far.nx.at<float>(20, x), 1e-4) << x;
    EXPECT_NEAR(near.nz.at<float>(20, x), far.nz.at<float>(20, x), 1e-4) << x;
  }
}

TEST(ShadowCompletion, DarkUnderBothOrSaturatedStaysEmpty) {
  const cv::Mat zero = cv::Mat::zeros(10, 10, CV_32F), sat = cv::Mat(10, 10, CV_32F, cv::Scalar(1.0));
  const cv::Mat lit = cv::Mat(10, 10, CV_32F, cv::Scalar(0.4));
  const std::vector<LightSource> lights = {LightSource::distant(dirXz(-40), 0.75), LightSource::distant(dirXz(40), 0.75)};
  const PhotometricStereo ps(lights, PhotometricOptions::policy());
  EXPECT_EQ(cv::countNonZero(ps.solve({zero, zero}).completed), 0);  // cast shadow
  EXPECT_EQ(cv::countNonZero(ps.solve({lit, sat}).completed), 0);    // saturated
  EXPECT_EQ(cv::countNonZero(ps.solve({lit, zero}).completed), 100);
}

}  // namespace
}  // namespace vigil
