#include "vigil/hw/sim/lab_cases.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vigil/core/error.h"
#include "vigil/hw/sim/material.h"

namespace vigil::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A colour near a grey level: each channel within ±12 %, in [0.02, 0.95].
cv::Vec3d tinted(double grey, std::mt19937& rng) {
  cv::Vec3d c;
  for (int k = 0; k < 3; ++k) c[k] = std::clamp(grey * uniform(rng, 0.88, 1.12), 0.02, 0.95);
  return c;
}

// Height (px above the background's tangent plane at the centre) and its slope across the
// axis, at cross position s; false outside the object's section.
bool profile(const LabCase& c, double s, double& h, double& slope) {
  const double w = c.halfWidth, a = std::abs(s);
  if (a > w) return false;
  const double sign = s >= 0.0 ? 1.0 : -1.0;
  switch (c.shape) {
    case LabShape::HalfCylinder:
    case LabShape::Umbrella: {
      // The half-cylinder's axis lies on the surface; the folded umbrella's cylinder rests on
      // it (its axis one radius up). Slopes are capped near the outline (normal ~89°).
      const double q = std::min(a, 0.9998 * w);
      const double root = std::sqrt(w * w - q * q);
      h = root + (c.shape == LabShape::Umbrella ? w : 0.0);
      slope = -sign * q / root;
      return true;
    }
    case LabShape::Prism: {
      const double t = std::tan(c.facetDeg * kDeg);
      h = t * (w - a);
      slope = -sign * t;
      return true;
    }
    case LabShape::Cuboid: h = c.cuboidHeight, slope = 0.0; return true;
    case LabShape::Knife: h = 1.5, slope = 0.0; return true;
  }
  return false;
}

}  // namespace

const char* toString(LabShape shape) {
  switch (shape) {
    case LabShape::HalfCylinder: return "half-cylinder";
    case LabShape::Prism: return "prism";
    case LabShape::Cuboid: return "cuboid";
    case LabShape::Knife: return "knife";
    case LabShape::Umbrella: return "umbrella";
  }
  return "cuboid";
}
const char* toString(LabRecipe recipe) { return recipe == LabRecipe::Issue ? "issue" : "varied"; }
const char* toString(LabHalf half) { return half == LabHalf::Tune ? "tune" : "held"; }

LabRecipe labRecipeFromString(const std::string& name) {
  if (name == "issue") return LabRecipe::Issue;
  if (name == "varied") return LabRecipe::Varied;
  throw InputError("unknown lab recipe \"" + name + "\": use issue or varied");
}

LabHalf labHalfFromString(const std::string& name) {
  if (name == "tune") return LabHalf::Tune;
  if (name == "held") return LabHalf::Held;
  throw InputError("unknown bench half \"" + name + "\": use tune or held");
}

std::vector<LabCase> makeLabCases(std::uint32_t seed, int count, LabRecipe recipe, LabHalf half) {
  const LabShape kinds[5] = {LabShape::HalfCylinder, LabShape::Prism, LabShape::Cuboid,
                             LabShape::Knife, LabShape::Umbrella};
  const bool varied = recipe == LabRecipe::Varied;
  std::vector<LabCase> out;
  for (int i = 0; i < 5 * count; ++i) {
    std::seed_seq seq{seed, static_cast<std::uint32_t>(i), varied ? 0x76617279u : 0x69737375u,
                      half == LabHalf::Tune ? 0x74756e65u : 0x68656c64u};
    std::mt19937 rng(seq);
    LabCase c;
    c.index = i;
    c.shape = kinds[i % 5];
    c.torso = uniform(rng, 0.0, 1.0) < 0.5;
    const bool threat = c.shape == LabShape::Knife || c.shape == LabShape::Umbrella;
    c.axisDeg = threat ? uniform(rng, -90.0, 90.0) : uniform(rng, -30.0, 30.0);
    const double lightLo = varied ? 20.0 : 30.0;
    c.lightLeftDeg = uniform(rng, lightLo, 60.0);
    c.lightRightDeg = uniform(rng, lightLo, 60.0);
    switch (c.shape) {
      case LabShape::Knife:
        c.halfWidth = uniform(rng, 10.0, 22.0);
        c.length = 2.0 * c.halfWidth * uniform(rng, 4.0, 6.0);
        break;
      case LabShape::Umbrella:
        c.halfWidth = uniform(rng, varied ? 10.0 : 12.0, 28.0);
        c.length = 2.0 * c.halfWidth * uniform(rng, 3.5, 6.0);
        break;
      default:
        c.halfWidth = uniform(rng, varied ? 10.0 : 15.0, 35.0);
        c.length = 2.0 * c.halfWidth * uniform(rng, 3.0, 5.0);
        break;
    }
    c.length = std::min(c.length, 340.0);
    c.facetDeg = varied ? uniform(rng, 35.0, 55.0) : 45.0;
    c.cuboidHeight = c.halfWidth * uniform(rng, 0.3, 0.8);
    c.centre = {320.0 + uniform(rng, -60.0, 60.0), 240.0 + uniform(rng, -30.0, 30.0)};
    // Varied: dark items too (a black umbrella, a blackened blade), where little is measured.
    c.objectAlbedo = uniform(rng, varied ? 0.12 : 0.3, 0.9);
    c.backgroundAlbedo = uniform(rng, 0.2, 0.8);
    if (varied) {
      // A third of the cases nearly the object's albedo, a third far from it.
      const double pick = uniform(rng, 0.0, 1.0);
      if (pick < 1.0 / 3.0) {
        c.backgroundAlbedo = std::clamp(c.objectAlbedo + uniform(rng, -0.06, 0.06), 0.15, 0.9);
      } else if (pick < 2.0 / 3.0) {
        c.backgroundAlbedo = c.objectAlbedo > 0.55 ? uniform(rng, 0.15, 0.25) : uniform(rng, 0.75, 0.9);
      }
    }
    c.textureAmplitude = uniform(rng, 0.15, 0.4);
    c.torsoRadius = uniform(rng, 260.0, 420.0);
    c.torsoCentreX = c.centre.x + uniform(rng, -0.25, 0.25) * c.torsoRadius;
    if (varied) c.marginLo = 0.05, c.marginHi = 0.35;
    c.seed = static_cast<std::uint32_t>(rng());
    out.push_back(c);
  }
  return out;
}

LabRender renderLabCase(const LabCase& c) {
  const int W = c.width, H = c.height;
  std::mt19937 rng(c.seed);
  const cv::Vec3d objectColour = tinted(c.objectAlbedo, rng);
  const cv::Vec3d backColour = tinted(c.backgroundAlbedo, rng);
  const cv::Vec3d wallColour = tinted(uniform(rng, 0.3, 0.7), rng);
  const std::uint32_t texSeed = static_cast<std::uint32_t>(rng());

  // World = image plane, px: x right, y up, z towards the camera (orthographic).
  const double cx = (W - 1) / 2.0, cy = (H - 1) / 2.0;
  const double th = c.axisDeg * kDeg;
  const cv::Point2d across(std::cos(th), std::sin(th)), along(-std::sin(th), std::cos(th));
  const cv::Point2d centre(c.centre.x - cx, cy - c.centre.y);
  const double torsoX = c.torsoCentreX - cx, R = c.torsoRadius;
  // Background height and slope along x (the torso's axis is vertical).
  auto background = [&](double x, double& h, double& gx) {
    if (!c.torso) return h = 0.0, gx = 0.0, true;
    const double d = x - torsoX;
    if (std::abs(d) >= 0.995 * R) return h = -1.5 * R, gx = 0.0, false;  // the wall behind
    const double root = std::sqrt(R * R - d * d);
    h = root - R, gx = -d / root;
    return true;
  };
  // The object rests rigidly on the background's tangent plane at its centre.
  double h0 = 0.0, g0 = 0.0;
  background(centre.x, h0, g0);

  cv::Mat height(H, W, CV_64F), normals(H, W, CV_32FC3), albedo(H, W, CV_64FC3);
  cv::Mat mask = cv::Mat::zeros(H, W, CV_8U);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const double x = u - cx, y = cy - v;
      double hb = 0.0, gx = 0.0;
      const bool onTorso = background(x, hb, gx);
      double gy = 0.0;
      const cv::Point2d d(x - centre.x, y - centre.y);
      const double s = d.dot(across), a = d.dot(along);
      double hObj = 0.0, slope = 0.0;
      const bool object = std::abs(a) <= c.length / 2.0 && profile(c, s, hObj, slope);
      double value = 0.0;
      if (object) {
        hb = h0 + g0 * d.x + hObj;
        gx = g0 + slope * across.x, gy = slope * across.y;
        mask.at<std::uint8_t>(v, u) = 255;
        albedo.at<cv::Vec3d>(v, u) = objectColour;
      } else {
        const Eigen::Vector3d p(x / 40.0, y / 40.0, onTorso ? 0.0 : 7.0);
        value = valueNoise(p, texSeed);
        albedo.at<cv::Vec3d>(v, u) =
            (onTorso ? backColour : wallColour) * (1.0 + c.textureAmplitude * (2.0 * value - 1.0));
      }
      height.at<double>(v, u) = hb;
      const double n = std::sqrt(gx * gx + gy * gy + 1.0);
      normals.at<cv::Vec3f>(v, u) = cv::Vec3f(static_cast<float>(-gx / n), static_cast<float>(-gy / n),
                                              static_cast<float>(1.0 / n));
    }
  }

  LabRender r;
  r.normals = normals;
  r.objectMask = mask;
  r.box = cv::boundingRect(mask);
  const double angles[2] = {-c.lightLeftDeg * kDeg, c.lightRightDeg * kDeg};
  cv::RNG noise(c.seed ^ 0x9e3779b9u);
  auto compose = [&](const cv::Mat& shading) {
    cv::Mat out(H, W, CV_8UC3);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const cv::Vec3d& al = albedo.at<cv::Vec3d>(v, u);
        const double e = c.ambient + (shading.empty() ? 0.0 : shading.at<double>(v, u));
        cv::Vec3b px;
        for (int k = 0; k < 3; ++k)
          px[k] = cv::saturate_cast<std::uint8_t>(std::round(255.0 * al[k] * e + noise.gaussian(c.noiseSigma)));
        out.at<cv::Vec3b>(v, u) = px;
      }
    return out;
  };
  r.ambient = compose(cv::Mat());
  for (double ang : angles) {
    const Eigen::Vector3d L(std::sin(ang), 0.0, std::cos(ang));
    r.lights.push_back(LightSource::distant(L, c.intensity));
    // Cast shadows: scanning away from the light, the highest ray towards it so far.
    const double drop = L.z() / std::abs(L.x());
    const int step = L.x() > 0.0 ? -1 : 1;
    cv::Mat shading(H, W, CV_64F);
    for (int v = 0; v < H; ++v) {
      double ray = -1e300;
      for (int u = step < 0 ? W - 1 : 0; u >= 0 && u < W; u += step) {
        const double h = height.at<double>(v, u);
        const bool shadowed = h < ray - 1e-6;
        ray = std::max(ray, h) - drop;
        const cv::Vec3f n = normals.at<cv::Vec3f>(v, u);
        const double lambert = std::max(0.0, L.x() * n[0] + L.z() * n[2]);
        shading.at<double>(v, u) = shadowed ? 0.0 : c.intensity * lambert;
      }
    }
    r.lit.push_back(compose(shading));
  }
  // The operator's rectangle: each side out by U(lo, hi) of the box's size, in the image.
  std::uniform_real_distribution<double> m(c.marginLo, c.marginHi);
  const cv::Rect& b = r.box;
  const int left = static_cast<int>(std::round(b.width * m(rng)));
  const int right = static_cast<int>(std::round(b.width * m(rng)));
  const int top = static_cast<int>(std::round(b.height * m(rng)));
  const int bottom = static_cast<int>(std::round(b.height * m(rng)));
  r.roi = cv::Rect(b.x - left, b.y - top, b.width + left + right, b.height + top + bottom) &
          cv::Rect(0, 0, W, H);
  return r;
}

}  // namespace vigil::sim
