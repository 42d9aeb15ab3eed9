#include "vigil/vp/vp_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace vigil {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
Eigen::Vector3d homogeneous(const VanishingPoint& v) { return {v.x, v.y, v.w}; }
}  // namespace

double thesisRatio(const VanishingPoint& e, const VanishingPoint& g, double cx, double cy) {
  if (e.atInfinity() && g.atInfinity()) return std::abs(e.x * g.y - e.y * g.x) / (std::hypot(e.x, e.y) * std::hypot(g.x, g.y));
  if (e.atInfinity()) return 1.0;
  if (g.atInfinity()) return kInf;
  const double num = std::hypot(e.x - g.x, e.y - g.y);
  const double den = std::hypot(e.x - cx, e.y - cy);
  if (den == 0.0) return num == 0.0 ? 0.0 : kInf;
  return num / den;
}

double angularErrorDeg(const VanishingPoint& a, const VanishingPoint& b, double f, double cx, double cy) {
  auto ray = [&](const VanishingPoint& v) {
    return Eigen::Vector3d((v.x - cx * v.w) / f, (v.y - cy * v.w) / f, v.w).normalized();
  };
  const double c = std::min(1.0, std::abs(ray(a).dot(ray(b))));
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

std::optional<Eigen::Vector3d> horizonThroughVps(const std::vector<VanishingPoint>& d, int width,
                                                 int height, bool* twoVps) {
  std::vector<const VanishingPoint*> hs;
  const VanishingPoint* vertical = nullptr;
  for (const VanishingPoint& v : d) {
    if (v.label == VpLabel::Vertical) {
      if (!vertical) vertical = &v;
    } else if (hs.size() < 2) {
      hs.push_back(&v);
    }
  }
  if (hs.empty() || height <= 0) return std::nullopt;
  Eigen::Vector3d line;
  if (hs.size() == 2) {
    line = homogeneous(*hs[0]).cross(homogeneous(*hs[1]));
  } else {
    if (hs[0]->atInfinity()) return std::nullopt;
    // Orthogonal to the vertical direction, through the one horizontal VP.
    Eigen::Vector2d up(0, 1);
    if (vertical) {
      const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
      up = vertical->atInfinity() ? Eigen::Vector2d(vertical->x, vertical->y)
                                  : Eigen::Vector2d(vertical->x - cx, vertical->y - cy);
      if (up.norm() == 0) up = Eigen::Vector2d(0, 1);
    }
    up.normalize();
    line = Eigen::Vector3d(up.x(), up.y(), -(up.x() * hs[0]->x + up.y() * hs[0]->y));
  }
  const double n = std::hypot(line.x(), line.y());
  if (!line.allFinite() || !(n > 0)) return std::nullopt;
  line /= n;
  if (line.y() < 0 || (line.y() == 0 && line.x() < 0)) line = -line;
  if (twoVps) *twoVps = hs.size() == 2;
  return line;
}

std::optional<double> horizonLineError(const Eigen::Vector3d& line, double y0, double yW, int width,
                                       int height) {
  if (!line.allFinite() || height <= 0 || std::abs(line.y()) < 1e-12 * line.norm()) return std::nullopt;
  const double e0 = -(line.z()) / line.y();
  const double eW = -(line.x() * width + line.z()) / line.y();
  const double err = std::max(std::abs(e0 - y0), std::abs(eW - yW)) / height;
  if (!std::isfinite(err)) return std::nullopt;
  return err;
}

std::optional<double> horizonError(const std::vector<VanishingPoint>& d, double y0, double yW,
                                   int width, int height) {
  const std::optional<Eigen::Vector3d> line = horizonThroughVps(d, width, height);
  if (!line) return std::nullopt;
  return horizonLineError(*line, y0, yW, width, height);
}

double horizonAuc(const std::vector<std::optional<double>>& errors, double limit) {
  if (errors.empty() || !(limit > 0)) return 0.0;
  double sum = 0;
  for (const auto& e : errors)
    if (e) sum += std::max(0.0, limit - *e);
  return sum / (limit * errors.size());
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * (v.size() - 1);
  const size_t i = size_t(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - i) * (v[i + 1] - v[i]);
}

}  // namespace vigil
