// Photometric stereo on analytic images with exact normals: the 2×2 and least-squares solves,
// the validity mask (shadow, saturation, dark, facing away), near lights, input conversion
// and every bad-input message.

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <cmath>

#include "vigil/core/error.h"
#include "vigil/photometric/luminance.h"
#include "vigil/photometric/photometric_files.h"
#include "vigil/photometric/photometric_stereo.h"

namespace vigil {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d dirXz(double degFromZ) {  // in the x–z plane, positive towards +x
  return {std::sin(degFromZ * kDeg), 0.0, std::cos(degFromZ * kDeg)};
}

// A hemisphere of radius r (pixels) centred in a w×h image, on a flat background facing the
// camera. Returns the unit normal field (CV_32FC3 x, y, z).
cv::Mat sphereNormals(int w, int h, double r) {
  cv::Mat n(h, w, CV_32FC3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double u = (x - (w - 1) / 2.0) / r, v = -(y - (h - 1) / 2.0) / r;
      const double q = u * u + v * v;
      n.at<cv::Vec3f>(y, x) = q < 1.0 ? cv::Vec3f(u, v, std::sqrt(1.0 - q)) : cv::Vec3f(0, 0, 1);
    }
  }
  return n;
}

// I = ambient + albedo · E · max(0, L·N), float, full-scale units.
cv::Mat shade(const cv::Mat& normals, const Eigen::Vector3d& l, double albedo, double e,
              double ambient) {
  cv::Mat out(normals.size(), CV_32F);
  const Eigen::Vector3d u = l.normalized();
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const cv::Vec3f n = normals.at<cv::Vec3f>(y, x);
      out.at<float>(y, x) = static_cast<float>(
          ambient + albedo * e * std::max(0.0, u.x() * n[0] + u.y() * n[1] + u.z() * n[2]));
    }
  return out;
}

double angleXz(const NormalMap& m, int x, int y, const cv::Vec3f& truth) {
  const double tx = truth[0], tz = truth[2], tn = std::hypot(tx, tz);
  const double c = (m.nx.at<float>(y, x) * tx + m.nz.at<float>(y, x) * tz) / tn;
  return std::acos(std::clamp(c, -1.0, 1.0)) / kDeg;
}

double angle3d(const NormalMap& m, int x, int y, const cv::Vec3f& t) {
  const double c = m.nx.at<float>(y, x) * t[0] + m.ny.at<float>(y, x) * t[1] +
                   m.nz.at<float>(y, x) * t[2];
  return std::acos(std::clamp(c, -1.0, 1.0)) / kDeg;
}

bool allFinite(const NormalMap& m) {
  for (const cv::Mat* p : {&m.nx, &m.ny, &m.nz, &m.albedo}) {
    if (p->empty()) continue;
    if (!cv::checkRange(*p)) return false;
  }
  return true;
}

TEST(Photometric, TwoLightsRecoverXzNormalAndAlbedoExactly) {
  const cv::Mat n = sphereNormals(161, 121, 55.0);
  const Eigen::Vector3d l1 = dirXz(-30.0), l2 = dirXz(25.0);
  const double albedo = 0.6, amb = 0.1;
  const cv::Mat ambient(n.size(), CV_32F, cv::Scalar(amb * albedo));
  const std::vector<cv::Mat> frames = {shade(n, l1, albedo, 0.8, amb * albedo),
                                       shade(n, l2, albedo, 0.5, amb * albedo)};
  PhotometricStereo ps({LightSource::distant(l1, 0.8), LightSource::distant(l2, 0.5)});
  const NormalMap m = ps.solve(frames, ambient);
  ASSERT_FALSE(m.full3d());
  int valid = 0;
  double worst = 0.0;
  for (int y = 0; y < n.rows; ++y) {
    for (int x = 0; x < n.cols; ++x) {
      const cv::Vec3f t = n.at<cv::Vec3f>(y, x);
      const double i1 = albedo * 0.8 * std::max(0.0, l1.x() * t[0] + l1.z() * t[2]);
      const double i2 = albedo * 0.5 * std::max(0.0, l2.x() * t[0] + l2.z() * t[2]);
      const bool expectValid = i1 > 0.021 && i2 > 0.021;
      const bool expectInvalid = i1 < 0.019 || i2 < 0.019;
      if (m.mask.at<std::uint8_t>(y, x)) {
        EXPECT_FALSE(expectInvalid) << x << "," << y;
        ++valid;
        worst = std::max(worst, angleXz(m, x, y, t));
        // ρ|(N_x, N_z)| is what two lights see: the albedo times the x–z length.
        EXPECT_NEAR(m.albedo.at<float>(y, x), albedo * std::hypot(t[0], t[2]), 1e-4);
        EXPECT_NEAR(std::hypot(m.nx.at<float>(y, x), m.nz.at<float>(y, x)), 1.0, 1e-5);
      } else {
        EXPECT_FALSE(expectValid) << x << "," << y;
        EXPECT_EQ(m.nx.at<float>(y, x), 0.0f);
        EXPECT_EQ(m.nz.at<float>(y, x), 0.0f);
        EXPECT_EQ(m.albedo.at<float>(y, x), 0.0f);
      }
    }
  }
  EXPECT_LT(worst, 0.05);  // float32 normals: acos near 1 resolves about 0.03°
  EXPECT_GT(valid, n.rows * n.cols * 3 / 4);
  EXPECT_TRUE(allFinite(m));
  EXPECT_NEAR(m.validFraction(), valid / static_cast<double>(n.total()), 1e-12);
}

TEST(Photometric, ShadowSaturationAndDarkPixelsAreMaskedNotNaN) {
  const int w = 40, h = 30;
  cv::Mat n(h, w, CV_32FC3, cv::Scalar(0, 0, 1));
  std::vector<cv::Mat> frames = {shade(n, dirXz(-20), 0.5, 1.0, 0.0), shade(n, dirXz(20), 0.5, 1.0, 0.0)};
  frames[0](cv::Rect(0, 0, 10, 10)).setTo(0.0f);     // cast shadow under light 1
  frames[1](cv::Rect(10, 0, 10, 10)).setTo(1.0f);    // saturated under light 2
  frames[0](cv::Rect(20, 0, 10, 10)).setTo(0.005f);  // dark under light 1
  frames[0](cv::Rect(30, 0, 10, 10)).setTo(std::nanf(""));  // a broken frame: NaN input
  PhotometricStereo ps({LightSource::distant(dirXz(-20)), LightSource::distant(dirXz(20))});
  const NormalMap m = ps.solve(frames);
  EXPECT_EQ(cv::countNonZero(m.mask(cv::Rect(0, 0, 40, 10))), 0);
  EXPECT_EQ(cv::countNonZero(m.mask(cv::Rect(0, 10, 40, 20))), 40 * 20);
  EXPECT_TRUE(allFinite(m));
  EXPECT_NEAR(m.nz.at<float>(20, 5), 1.0f, 1e-5);
}

TEST(Photometric, ThreeOrMoreLightsGiveFull3dNormalsAndSkipShadowedLights) {
  const cv::Mat n = sphereNormals(121, 121, 50.0);
  std::vector<LightSource> lights;
  std::vector<cv::Mat> frames;
  const Eigen::Vector3d dirs[] = {{-0.5, 0.1, 0.86}, {0.5, 0.0, 0.86}, {0.0, 0.5, 0.86},
                                  {0.1, -0.5, 0.86}, {-0.35, -0.35, 0.87}};
  for (const Eigen::Vector3d& d : dirs) {
    lights.push_back(LightSource::distant(d, 0.7));
    frames.push_back(shade(n, d, 0.8, 0.7, 0.0));
  }
  PhotometricStereo ps(lights);
  const NormalMap m = ps.solve(frames);
  ASSERT_TRUE(m.full3d());
  double worst = 0.0;
  int valid = 0;
  for (int y = 0; y < n.rows; ++y)
    for (int x = 0; x < n.cols; ++x)
      if (m.mask.at<std::uint8_t>(y, x)) {
        worst = std::max(worst, angle3d(m, x, y, n.at<cv::Vec3f>(y, x)));
        EXPECT_NEAR(m.albedo.at<float>(y, x), 0.8, 1e-4);
        ++valid;
      }
  // Pixels where a light is in attached shadow are solved from the others (max(0, ·) would
  // bias a plain least-squares solve): still exact.
  EXPECT_LT(worst, 0.05);  // float32 normals: acos near 1 resolves about 0.03°
  EXPECT_GT(valid, static_cast<int>(n.total() * 0.85));
  // A steep rim pixel lit by only two of the lights is masked, not guessed.
  EXPECT_TRUE(allFinite(m));
}

TEST(Photometric, SpecularRejectionDropsHighlights) {
  const cv::Mat n = sphereNormals(81, 81, 35.0);
  std::vector<LightSource> lights;
  std::vector<cv::Mat> frames;
  const Eigen::Vector3d dirs[] = {{-0.4, 0.1, 0.9}, {0.4, 0.0, 0.9}, {0.0, 0.4, 0.9},
                                  {0.1, -0.4, 0.9}, {0.0, 0.0, 1.0}};
  for (const Eigen::Vector3d& d : dirs) {
    lights.push_back(LightSource::distant(d, 0.5));
    cv::Mat f = shade(n, d, 0.6, 0.5, 0.0);
    frames.push_back(f);
  }
  frames[4](cv::Rect(35, 35, 10, 10)) += 0.4f;  // a highlight under the frontal light
  PhotometricOptions o;
  PhotometricStereo plain(lights, o);
  o.specularRejection = 0.1;
  PhotometricStereo robust(lights, o);
  const NormalMap a = plain.solve(frames), b = robust.solve(frames);
  const cv::Vec3f t = n.at<cv::Vec3f>(40, 40);
  EXPECT_GT(angle3d(a, 40, 40, t), 2.0);
  EXPECT_LT(angle3d(b, 40, 40, t), 0.01);
}

TEST(Photometric, NearLightsPerPixelDirectionAndFalloff) {
  // A plane facing the camera at 2 m, lit by two near lights 0.7 m left and right of the
  // camera: per pixel the direction and the inverse-square fall-off change. The solver must
  // still find N = (0, 0, 1) everywhere; treating them as distant lights would not.
  const int w = 200, h = 150;
  const double focal = 200.0, dist = 2.0;
  const Eigen::Vector3d pos[2] = {{-0.7, 0.0, 0.0}, {0.7, 0.0, 0.0}};
  std::vector<cv::Mat> frames(2, cv::Mat(h, w, CV_32F));
  std::vector<LightSource> lights;
  for (int k = 0; k < 2; ++k) {
    lights.push_back(LightSource::near(pos[k], Eigen::Vector3d(0, 0, -dist), 0.6));
    const double r0 = (pos[k] - Eigen::Vector3d(0, 0, -dist)).norm();
    frames[k] = cv::Mat(h, w, CV_32F);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const Eigen::Vector3d p((x - (w - 1) / 2.0) / focal * dist, -(y - (h - 1) / 2.0) / focal * dist, -dist);
        const Eigen::Vector3d d = pos[k] - p;
        frames[k].at<float>(y, x) = static_cast<float>(0.5 * 0.6 * (r0 / d.norm()) * (r0 / d.norm()) * d.normalized().z());
      }
  }
  PhotometricOptions o;
  o.nearDistance = dist;
  o.focalPx = focal;
  const NormalMap m = PhotometricStereo(lights, o).solve(frames);
  double worst = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      ASSERT_TRUE(m.mask.at<std::uint8_t>(y, x));
      worst = std::max(worst, std::acos(std::min(1.0f, m.nz.at<float>(y, x))) / kDeg);
    }
  EXPECT_LT(worst, 0.05);  // float32 normals: acos near 1 resolves about 0.03°
  // The same lights taken as distant: wrong by degrees at the image edges.
  std::vector<LightSource> distant = {LightSource::distant(lights[0].direction, 0.6),
                                      LightSource::distant(lights[1].direction, 0.6)};
  const NormalMap d = PhotometricStereo(distant).solve(frames);
  EXPECT_GT(std::acos(d.nz.at<float>(h / 2, 5)) / kDeg, 2.0);
}

TEST(Photometric, SixteenBitAndColourInputsMatchGrey) {
  const cv::Mat n = sphereNormals(64, 48, 20.0);
  const Eigen::Vector3d l1 = dirXz(-25), l2 = dirXz(25);
  std::vector<cv::Mat> grey8, grey16, colour8;
  for (const Eigen::Vector3d& l : {l1, l2}) {
    const cv::Mat f = shade(n, l, 0.7, 0.9, 0.05);
    cv::Mat g8, g16, c8;
    f.convertTo(g8, CV_8U, 255.0);
    g8.convertTo(g16, CV_16U, 257.0);  // the same values at 16 bits
    cv::cvtColor(g8, c8, cv::COLOR_GRAY2BGR);
    grey8.push_back(g8), grey16.push_back(g16), colour8.push_back(c8);
  }
  PhotometricStereo ps({LightSource::distant(l1), LightSource::distant(l2)});
  const NormalMap a = ps.solveImages(grey8), b = ps.solveImages(grey16), c = ps.solveImages(colour8);
  EXPECT_EQ(cv::norm(a.mask, b.mask, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.mask, c.mask, cv::NORM_INF), 0.0);
  EXPECT_LT(cv::norm(a.nx, b.nx, cv::NORM_INF), 1e-5);
  EXPECT_LT(cv::norm(a.nx, c.nx, cv::NORM_INF), 1e-4);
  EXPECT_GT(a.validFraction(), 0.8);
  // A saturated red channel marks the pixel saturated even though its grey value is moderate.
  cv::Mat red = colour8[0].clone();
  red.at<cv::Vec3b>(24, 32) = cv::Vec3b(100, 100, 255);
  EXPECT_EQ(toLuminance(red).at<float>(24, 32), 1.0f);
}

// The 8-bit luminance (tables per channel value) is the per-pixel formula to the bit: grey,
// BGR and BGRA, every byte value, below and at the saturation level.
TEST(Photometric, ByteLuminanceIsThePixelFormula) {
  cv::RNG rng(17);
  for (int channels : {1, 3, 4}) {
    cv::Mat image(37, 41, CV_8UC(channels));
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    for (int k = 0; k < 256; ++k) image.ptr<std::uint8_t>(0)[k % (41 * channels)] = static_cast<std::uint8_t>(k);
    for (double sat : {0.98, 0.5}) {
      const cv::Mat grey = toLuminance(image, sat);
      ASSERT_EQ(grey.type(), CV_32F);
      const float scale = static_cast<float>(1.0 / 255.0), level = static_cast<float>(sat);
      for (int y = 0; y < image.rows; ++y) {
        for (int x = 0; x < image.cols; ++x) {
          const std::uint8_t* q = image.ptr<std::uint8_t>(y) + channels * x;
          float expected = 0.0f;
          if (channels == 1) {
            const float v = q[0] * scale;
            expected = v >= level ? 1.0f : v;
          } else {
            const float b = q[0] * scale, g = q[1] * scale, r = q[2] * scale;
            const float v = ((0.0f + b * 0.114f) + g * 0.587f) + r * 0.299f;
            expected = std::max(std::max(b, g), r) >= level ? 1.0f : v;
          }
          ASSERT_EQ(grey.at<float>(y, x), expected) << channels << " channels at " << x << "," << y;
        }
      }
    }
  }
}

template <typename F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Photometric, BadInputNamesTheProblem) {
  const auto l = [](double deg) { return LightSource::distant(dirXz(deg)); };
  EXPECT_NE(inputErrorOf([&] { PhotometricStereo({l(10)}); }).find("at least 2 lights"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { PhotometricStereo({l(10), l(10.5)}); }).find("colinear"),
            std::string::npos);
  LightSource zero;
  zero.direction = Eigen::Vector3d::Zero();
  EXPECT_NE(inputErrorOf([&] { PhotometricStereo({l(10), zero}); }).find("light 2 has a zero"),
            std::string::npos);
  LightSource up = LightSource::distant({0.0, 1.0, 0.0});
  EXPECT_NE(inputErrorOf([&] { PhotometricStereo({l(10), up}); }).find("x-z plane"), std::string::npos);
  // Three lights in one plane cannot give 3D normals.
  EXPECT_NE(inputErrorOf([&] { PhotometricStereo({l(-30), l(0), l(30)}); }).find("coplanar"),
            std::string::npos);

  PhotometricStereo ps({l(-20), l(20)});
  const cv::Mat a(960, 1280, CV_32F, cv::Scalar(0.5)), b(480, 640, CV_32F, cv::Scalar(0.5));
  EXPECT_EQ(inputErrorOf([&] { ps.solve({a, b}); }),
            "light 2 image is 640×480 but light 1 image is 1280×960");
  EXPECT_EQ(inputErrorOf([&] { ps.solve({a, a}, b); }),
            "ambient image is 640×480 but light 1 image is 1280×960");
  EXPECT_NE(inputErrorOf([&] { ps.solve({a}); }).find("1 images for 2 lights"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { ps.solveImages({cv::Mat(4, 4, CV_64F), cv::Mat(4, 4, CV_64F)}); })
                .find("8-bit, 16-bit or float"),
            std::string::npos);
  PhotometricOptions o;
  o.saturationLevel = 1.5;
  EXPECT_NE(inputErrorOf([&] { o.check(); }).find("1.5"), std::string::npos);

  EXPECT_NE(inputErrorOf([] { parseLightSpec("1,2"); }).find("\"1,2\""), std::string::npos);
  EXPECT_NE(inputErrorOf([] { parseLightSpec("0,0,0"); }).find("zero vector"), std::string::npos);
  EXPECT_NE(inputErrorOf([] { parseLightSpec("a,b,c"); }).find("three numbers"), std::string::npos);
  EXPECT_TRUE(parseLightSpec("pos:0.76,0,0").isNear());
  EXPECT_NEAR(parseLightSpec("3,0,4").direction.x(), 0.6, 1e-12);
}

// A smoothing region whose own values span a narrow range inside much brighter surroundings:
// OpenCV 4.6's float bilateral filter, given the region as an ROI, sized its weight table from
// the region's range and read far past it for the surrounding pixels (garbage weights; valgrind
// showed reads in freed memory). Inside the region the result must match smoothing everything.
TEST(PhotometricStereo, SmoothingRegionInBrightSurroundingsMatchesTheWholeImage) {
  const PhotometricStereo ps({LightSource::distant({-1.0, 0.0, 1.0}), LightSource::distant({1.0, 0.0, 1.0})});
  std::vector<cv::Mat> images;
  for (int k = 0; k < 2; ++k) {
    cv::Mat im(120, 160, CV_8U, cv::Scalar(230));
    const cv::Rect inner(40, 30, 80, 60);
    for (int y = inner.y; y < inner.br().y; ++y)
      for (int x = inner.x; x < inner.br().x; ++x) im.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(76 + (x + y + k) % 3);
    images.push_back(im);
  }
  const cv::Mat ambient(120, 160, CV_8U, cv::Scalar(0));
  const cv::Rect region(40, 30, 80, 60);
  const NormalMap all = ps.solveImages(images, ambient);
  const NormalMap some = ps.solveImages(images, ambient, region);
  EXPECT_LT(cv::norm(all.nx(region), some.nx(region), cv::NORM_INF), 1e-4);
  EXPECT_LT(cv::norm(all.albedo(region), some.albedo(region), cv::NORM_INF), 1e-4);
}

}  // namespace
}  // namespace vigil
