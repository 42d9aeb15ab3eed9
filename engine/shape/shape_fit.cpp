#include "vigil/shape/shape_fit.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace vigil {

const char* toString(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::HalfCylinder: return "half-cylinder";
    case ShapeKind::Prism: return "prism";
    case ShapeKind::Cuboid: return "cuboid";
  }
  return "cuboid";
}

namespace {

// templateNormal with the axis's cosine and sine given (the per-pixel loops compute them once).
cv::Vec3d templateNormalCS(ShapeKind kind, double t, double cosTh, double sinTh, bool full3d) {
  t = std::clamp(t, -1.0, 1.0);
  double s = 0.0;
  switch (kind) {
    case ShapeKind::HalfCylinder: s = t; break;
    case ShapeKind::Prism: s = (t >= 0.0 ? 1.0 : -1.0) * std::sqrt(0.5); break;
    case ShapeKind::Cuboid: s = 0.0; break;
  }
  const double c = std::sqrt(std::max(0.0, 1.0 - s * s));
  // Cross direction in the Vigil frame (x right, y up): (cos θ, sin θ, 0).
  cv::Vec3d n(s * cosTh, s * sinTh, c);
  if (!full3d) {
    n[1] = 0.0;
    const double len = std::sqrt(n[0] * n[0] + n[2] * n[2]);  // both in [-1, 1]: no overflow
    n = len > 0.0 ? n / len : cv::Vec3d(0, 0, 1);
  }
  return n;
}

float median(std::vector<float>& v) {
  const size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  if (v.size() % 2) return v[h];
  return 0.5f * (v[h] + *std::max_element(v.begin(), v.begin() + h));
}

CrossProfile crossProfile(std::vector<std::vector<float>>& nx, std::vector<std::vector<float>>& nz,
                          double cosTh, double sinTh, bool full3d) {
  CrossProfile p;
  const int bins = static_cast<int>(nx.size());
  for (int b = 0; b < bins; ++b) {
    if (nx[b].empty()) continue;
    const double t = -1.0 + (2.0 * b + 1.0) / bins;
    p.offset.push_back(t);
    p.samples.push_back(static_cast<int>(nx[b].size()));
    p.measuredNx.push_back(median(nx[b]));
    p.measuredNz.push_back(median(nz[b]));
    for (ShapeKind k : {ShapeKind::HalfCylinder, ShapeKind::Prism, ShapeKind::Cuboid}) {
      const cv::Vec3d g = templateNormalCS(k, t, cosTh, sinTh, full3d);
      p.templateNx[k].push_back(g[0]);
      p.templateNz[k].push_back(g[2]);
    }
  }
  return p;
}

struct Sample {
  double t;      // across the axis, [-1, 1]
  cv::Vec3d n;   // measured or completed normal
  bool bound;    // completed in an attached shadow
};

// The tilt (degrees, towards +x) of a two-light item about its axis: every template is
// symmetric, φ(−t) = −φ(t), so the mean of the measured angles at t and −t is the tilt alone.
// From the bins measured on both sides (bounds would bias it), the median over those pairs;
// 0 with fewer than three pairs or pairs that disagree, capped at 20°.
double tiltAboutAxisDeg(const std::vector<Sample>& samples) {
  constexpr int bins = CrossProfile::kBins;
  std::vector<std::vector<float>> angle(bins);
  std::vector<int> bounds(bins, 0);
  for (const Sample& p : samples) {
    const int b = std::min(bins - 1, static_cast<int>((p.t + 1.0) / 2.0 * bins));
    if (p.bound) {
      ++bounds[b];
    } else {
      angle[b].push_back(static_cast<float>(std::atan2(p.n[0], p.n[2]) * 180.0 / M_PI));
    }
  }
  auto usable = [&](int b) {
    return angle[b].size() >= 3 && angle[b].size() >= 4 * static_cast<size_t>(bounds[b]);
  };
  std::vector<float> pairs;
  for (int b = 0; b < bins / 2; ++b)
    if (usable(b) && usable(bins - 1 - b)) pairs.push_back(0.5f * (median(angle[b]) + median(angle[bins - 1 - b])));
  if (pairs.size() < 3) return 0.0;
  const float tilt = median(pairs);
  // A tilted item gives one tilt at every pair; pairs that disagree mean the axis or the
  // profile is not what the bins assume (an item found at the wrong angle): no tilt then.
  std::vector<float> spread;
  for (float p : pairs) spread.push_back(std::abs(p - tilt));
  if (median(spread) > 3.0f) return 0.0;
  return std::clamp(static_cast<double>(tilt), -20.0, 20.0);
}

}  // namespace

cv::Vec3d templateNormal(ShapeKind kind, double t, double axisAngleDeg, bool full3d) {
  const double th = axisAngleDeg * M_PI / 180.0;
  return templateNormalCS(kind, t, std::cos(th), std::sin(th), full3d);
}

ShapeFit fitShapes(const NormalMap& normals, const ItemRegion& item) {
  ShapeFit fit;
  const bool d3 = normals.full3d();
  const double th = item.axisAngleDeg * M_PI / 180.0;
  const cv::Point2d across(std::cos(th), -std::sin(th));  // image coordinates (y down)
  const double half = std::max(1.0, item.width / 2.0);
  fit.observability = d3 ? 1.0 : std::abs(std::cos(th));
  const double cosTh = std::cos(th), sinTh = std::sin(th);
  const ShapeKind kinds[3] = {ShapeKind::HalfCylinder, ShapeKind::Prism, ShapeKind::Cuboid};
  double sum[3] = {0, 0, 0}, sumUntilted[3] = {0, 0, 0};
  double sqq = 0.0, sqt = 0.0, stt = 0.0;
  int itemPixels = 0, completedSamples = 0;
  const bool completed = !d3 && !normals.completed.empty();
  std::vector<std::pair<double, double>> slopes;  // (template, measured) for the residual
  std::vector<Sample> samples;
  samples.reserve(static_cast<size_t>(cv::countNonZero(item.mask)));
  constexpr int bins = CrossProfile::kBins;
  std::vector<std::vector<float>> binNx(bins), binNz(bins);
  const cv::Rect bounds = item.mask.empty() ? cv::Rect() : cv::boundingRect(item.mask);  // same pixels, same order
  for (int y = bounds.y; y < bounds.br().y; ++y) {
    for (int x = bounds.x; x < bounds.br().x; ++x) {
      if (!item.mask.at<std::uint8_t>(y, x)) continue;
      ++itemPixels;
      const bool isMeasured = normals.mask.at<std::uint8_t>(y, x) != 0;
      const bool bound = !isMeasured && completed && normals.completed.at<std::uint8_t>(y, x);
      if (!isMeasured && !bound) continue;
      const double s = (x - item.centre.x) * across.x + (y - item.centre.y) * across.y - item.crossOffset;
      const double t = s / half;
      if (std::abs(t) > 1.0) continue;
      const cv::Vec3d n(normals.nx.at<float>(y, x), d3 ? normals.ny.at<float>(y, x) : 0.0f,
                        normals.nz.at<float>(y, x));
      samples.push_back({t, n, bound});
      ++fit.samples;
      if (bound) ++completedSamples;
      const int bin = std::min(bins - 1, static_cast<int>((t + 1.0) / 2.0 * bins));
      binNx[bin].push_back(static_cast<float>(n[0]));
      binNz[bin].push_back(static_cast<float>(n[2]));
      // Slope across the axis: measured (n·c)/n_z against the cylinder's t/√(1−t²).
      if (isMeasured && std::abs(t) <= 0.9 && n[2] > 0.05) {
        const double cx = std::cos(th), cy = std::sin(th);
        const double measured = (d3 ? n[0] * cx + n[1] * cy : n[0] * (cx >= 0 ? 1.0 : -1.0)) / n[2];
        const double model = (d3 ? 1.0 : std::abs(cx)) * t / std::sqrt(1.0 - t * t);
        sqt += measured * model, stt += model * model, sqq += measured * measured;
        slopes.emplace_back(model, measured);
      }
    }
  }
  // Two lights: the item may lie tilted about its axis (held against a torso, on a slope).
  // The templates are turned by that tilt, measured where the shape cancels out.
  fit.tiltDeg = d3 ? 0.0 : tiltAboutAxisDeg(samples);
  const double ct = std::cos(fit.tiltDeg * M_PI / 180.0), st = std::sin(fit.tiltDeg * M_PI / 180.0);
  const bool tilted = fit.tiltDeg != 0.0;
  // Only the cylinder's template changes along t; the prism's has one normal a side and the
  // cuboid's one for all: those are made once, turned by the tilt once.
  auto turned = [&](const cv::Vec3d& g0) { return cv::Vec3d(g0[0] * ct + g0[2] * st, 0.0, g0[2] * ct - g0[0] * st); };
  const cv::Vec3d prismLeft = templateNormalCS(ShapeKind::Prism, -1.0, cosTh, sinTh, d3),
                  prismRight = templateNormalCS(ShapeKind::Prism, 1.0, cosTh, sinTh, d3),
                  cuboid = templateNormalCS(ShapeKind::Cuboid, 0.0, cosTh, sinTh, d3);
  const cv::Vec3d prismLeftTurned = turned(prismLeft), prismRightTurned = turned(prismRight),
                  cuboidTurned = turned(cuboid);
  for (const Sample& p : samples) {
    // A completed normal is the dark light's terminator (x–z plane): the dark light is the
    // perpendicular to it on the other side, pointing towards the camera.
    const cv::Vec3d& n = p.n;
    const cv::Vec3d dark = n[0] < 0.0 ? cv::Vec3d(n[2], 0.0, -n[0]) : cv::Vec3d(-n[2], 0.0, n[0]);
    const bool right = std::clamp(p.t, -1.0, 1.0) >= 0.0;
    const cv::Vec3d cylinder = templateNormalCS(ShapeKind::HalfCylinder, p.t, cosTh, sinTh, d3);
    const cv::Vec3d* untiltedTemplates[3] = {&cylinder, right ? &prismRight : &prismLeft, &cuboid};
    for (int k = 0; k < 3; ++k) {
      const cv::Vec3d& g0 = *untiltedTemplates[k];
      // A template that predicts this shadow pays nothing for it.
      if (!(p.bound && g0.dot(dark) <= 0.0)) sumUntilted[k] += cv::norm(n - g0);
      if (!tilted) continue;
      const cv::Vec3d g = k == 0 ? turned(g0) : k == 1 ? (right ? prismRightTurned : prismLeftTurned) : cuboidTurned;
      if (!(p.bound && g.dot(dark) <= 0.0)) sum[k] += cv::norm(n - g);
    }
  }
  if (!tilted) std::copy(sumUntilted, sumUntilted + 3, sum);
  fit.validFraction = itemPixels > 0 ? static_cast<double>(fit.samples - completedSamples) / itemPixels : 0.0;
  fit.completedFraction = itemPixels > 0 ? static_cast<double>(completedSamples) / itemPixels : 0.0;
  if (fit.samples == 0) {
    for (ShapeKind k : kinds) fit.distances[k] = fit.untiltedDistances[k] = 2.0;
    return fit;
  }
  int best = 0;
  for (int k = 0; k < 3; ++k) {
    fit.untiltedDistances[kinds[k]] = sumUntilted[k] / fit.samples;
    fit.distances[kinds[k]] = sum[k] / fit.samples;
    if (sum[k] < sum[best]) best = k;
  }
  fit.best = kinds[best];
  double second = 1e300;
  for (int k = 0; k < 3; ++k)
    if (k != best) second = std::min(second, sum[k] / fit.samples);
  const double first = sum[best] / fit.samples;
  fit.margin = second > 0.0 ? std::clamp((second - first) / second, 0.0, 1.0) : 0.0;
  if (stt > 0.0) {
    fit.curvature = sqt / stt;
    double r = 0.0;
    for (const auto& [model, measured] : slopes) r += (measured - fit.curvature * model) * (measured - fit.curvature * model);
    fit.curvatureResidual = std::sqrt(r / slopes.size());
  }
  (void)sqq;
  fit.profile = crossProfile(binNx, binNz, cosTh, sinTh, d3);
  return fit;
}

}  // namespace vigil
