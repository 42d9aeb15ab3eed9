#include "segment_join.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace vigil::vpdetail {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
}  // namespace

std::vector<cv::Vec4f> joinCollinear(std::vector<cv::Vec4f> in, double offset) {
  struct S {
    Eigen::Vector2d a, b;
    double len;
    bool alive = true;
  };
  std::vector<S> s;
  for (const cv::Vec4f& v : in) {
    S x{Eigen::Vector2d(v[0], v[1]), Eigen::Vector2d(v[2], v[3]), 0.0};
    x.len = (x.b - x.a).norm();
    if (std::isfinite(x.len) && x.len > 0.5) s.push_back(x);
  }
  std::sort(s.begin(), s.end(), [](const S& p, const S& q) { return p.len > q.len; });
  // Bucket by angle (10° bins, with neighbours) to keep this near linear.
  auto angleOf = [](const S& x) {
    double t = std::atan2(x.b.y() - x.a.y(), x.b.x() - x.a.x());
    if (t < 0) t += kPi;
    if (t >= kPi) t -= kPi;
    return t;
  };
  const double cosTol = std::cos(3.0 * kDeg);
  for (int pass = 0; pass < 2; ++pass) {
    const int bins = 18;
    std::vector<std::vector<int>> bucket(bins);
    for (int i = 0; i < int(s.size()); ++i)
      if (s[i].alive) bucket[std::min(bins - 1, int(angleOf(s[i]) / kPi * bins))].push_back(i);
    bool changed = false;
    for (int i = 0; i < int(s.size()); ++i) {
      if (!s[i].alive) continue;
      const int bi = std::min(bins - 1, int(angleOf(s[i]) / kPi * bins));
      for (int db = -1; db <= 1; ++db) {
        for (int j : bucket[(bi + db + bins) % bins]) {
          if (j == i || !s[j].alive || !s[i].alive) continue;
          S& p = s[i];
          const S& q = s[j];
          // Cheap bound first: joinable segments have midpoints at most this far apart.
          const double reach = 0.5 * (p.len + q.len) + std::max(8.0, 0.25 * q.len) + offset;
          if ((0.5 * (p.a + p.b - q.a - q.b)).squaredNorm() > reach * reach) continue;
          const Eigen::Vector2d d = (p.b - p.a) / p.len;
          const Eigen::Vector2d e = (q.b - q.a) / q.len;
          if (std::abs(d.dot(e)) < cosTol) continue;
          const Eigen::Vector2d nrm(-d.y(), d.x());
          if (std::abs(nrm.dot(q.a - p.a)) > offset || std::abs(nrm.dot(q.b - p.a)) > offset) continue;
          const Eigen::Vector2d en(-e.y(), e.x());
          if (std::abs(en.dot(p.a - q.a)) > offset || std::abs(en.dot(p.b - q.a)) > offset) continue;
          const double t0 = 0, t1 = p.len;
          double u0 = d.dot(q.a - p.a), u1 = d.dot(q.b - p.a);
          if (u0 > u1) std::swap(u0, u1);
          const double gap = std::max(u0 - t1, t0 - u1);
          if (gap > std::max(8.0, 0.25 * q.len)) continue;
          // Total least squares through the four endpoints, weighted by length.
          const Eigen::Vector2d pts[4] = {p.a, p.b, q.a, q.b};
          const double wts[4] = {p.len, p.len, q.len, q.len};
          Eigen::Vector2d mean = Eigen::Vector2d::Zero();
          double wsum = 0;
          for (int k = 0; k < 4; ++k) mean += wts[k] * pts[k], wsum += wts[k];
          mean /= wsum;
          Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
          for (int k = 0; k < 4; ++k) C += wts[k] * (pts[k] - mean) * (pts[k] - mean).transpose();
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
          const Eigen::Vector2d dir = es.eigenvectors().col(1);
          double lo = 1e300, hi = -1e300;
          for (const auto& x : pts) lo = std::min(lo, dir.dot(x - mean)), hi = std::max(hi, dir.dot(x - mean));
          p.a = mean + lo * dir;
          p.b = mean + hi * dir;
          p.len = hi - lo;
          s[j].alive = false;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  std::vector<cv::Vec4f> out;
  for (const S& x : s)
    if (x.alive) out.emplace_back(float(x.a.x()), float(x.a.y()), float(x.b.x()), float(x.b.y()));
  return out;
}

}  // namespace vigil::vpdetail
