#pragma once
// Private to engine/segment: the weighted FCM pass shared by fuzzyCMeans and the cluster
// count. Points are stored channel by channel (float) for a tight inner loop; sums in double.

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "vigil/segment/colour_histogram.h"
#include "vigil/segment/fuzzy_cmeans.h"

namespace vigil::segment::detail {

struct Points {
  std::vector<float> b, g, r;
  std::vector<double> w, scatter;

  explicit Points(const ColourHistogram& h) {
    const std::size_t n = h.colours.size();
    b.resize(n), g.resize(n), r.resize(n);
    for (std::size_t k = 0; k < n; ++k) b[k] = h.colours[k][0], g[k] = h.colours[k][1], r[k] = h.colours[k][2];
    w = h.weights;
    scatter = h.scatter;
    scatter.resize(n, 0.0);
  }
  int size() const { return static_cast<int>(w.size()); }
  cv::Vec3d colour(int k) const {
    const auto i = static_cast<std::size_t>(k);
    return {b[i], g[i], r[i]};
  }
  double distance2(int k, const cv::Vec3d& c) const {
    const auto i = static_cast<std::size_t>(k);
    const double db = b[i] - c[0], dg = g[i] - c[1], dr = r[i] - c[2];
    return db * db + dg * dg + dr * dr;
  }
};

// Sums of one pass: numerators sum w u^m x, denominators sum w u^m, objective J_m, and the
// partition-coefficient sum sum w sum u^2.
struct Accumulator {
  explicit Accumulator(int clusters)
      : num(static_cast<std::size_t>(clusters), cv::Vec3d(0, 0, 0)),
        den(static_cast<std::size_t>(clusters), 0.0),
        d2(static_cast<std::size_t>(clusters)),
        t(static_cast<std::size_t>(clusters)) {}
  std::vector<float> scratch;
  std::vector<double> sums;
  std::vector<cv::Vec3d> num;
  std::vector<double> den;
  double objective = 0.0;
  double pcSum = 0.0;
  std::vector<float> d2, t;  // scratch

  // The updated centre i, or `previous` when no point has any membership in it.
  cv::Vec3d centre(int i, const cv::Vec3d& previous) const {
    const double d = den[static_cast<std::size_t>(i)];
    return d > 0.0 ? num[static_cast<std::size_t>(i)] / d : previous;
  }
};

constexpr float kZeroDistance = 1e-12f;

// Memberships of one colour x in centres v (u has centres.size() entries).
inline void memberships(const cv::Vec3d& x, const std::vector<cv::Vec3d>& v, double m, double* u) {
  const std::size_t c = v.size();
  int zeros = 0;
  std::vector<double> d(c);
  for (std::size_t i = 0; i < c; ++i) {
    const cv::Vec3d diff = x - v[i];
    d[i] = diff.dot(diff);
    zeros += d[i] < kZeroDistance;
  }
  if (zeros > 0) {
    for (std::size_t i = 0; i < c; ++i) u[i] = d[i] < kZeroDistance ? 1.0 / zeros : 0.0;
    return;
  }
  const double e = 1.0 / (m - 1.0);
  double s = 0.0;
  for (std::size_t i = 0; i < c; ++i) s += (u[i] = std::pow(d[i], -e));
  for (std::size_t i = 0; i < c; ++i) u[i] /= s;
}

// One FCM pass: memberships from `centres`, then the sums for the next centres, J_m at
// (U, centres) and the partition-coefficient sum. The cluster loops run over plain arrays
// so the compiler can vectorise them; sums over points are kept in double.
inline void fcmPass(const Points& p, const std::vector<cv::Vec3d>& centres, double m, Accumulator& acc) {
  const int c = static_cast<int>(centres.size());
  const auto cs = static_cast<std::size_t>(c);
  acc.scratch.assign(13 * cs, 0.0f);
  acc.sums.assign(4 * cs, 0.0);
  float* __restrict cb = acc.scratch.data();
  float* __restrict cg = cb + cs;
  float* __restrict cr = cg + cs;
  float* __restrict d2 = cr + cs;
  float* __restrict t = d2 + cs;
  float* __restrict wum = t + cs;
  double* __restrict nb = acc.sums.data();
  double* __restrict ng = nb + cs;
  double* __restrict nr = ng + cs;
  double* __restrict den = nr + cs;
  for (std::size_t i = 0; i < cs; ++i)
    cb[i] = static_cast<float>(centres[i][0]), cg[i] = static_cast<float>(centres[i][1]),
    cr[i] = static_cast<float>(centres[i][2]);
  double objective = 0.0, pcSum = 0.0;
  const bool square = m == 2.0;
  const double e = 1.0 / (m - 1.0);
  const int n = p.size();
  const float* __restrict pb = p.b.data();
  const float* __restrict pg = p.g.data();
  const float* __restrict pr = p.r.data();
  for (int k = 0; k < n; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const float xb = pb[ks], xg = pg[ks], xr = pr[ks];
    const double w = p.w[ks];
    float dmin = std::numeric_limits<float>::infinity();
    for (int i = 0; i < c; ++i) {
      const float db = xb - cb[i], dg = xg - cg[i], dr = xr - cr[i];
      d2[i] = db * db + dg * dg + dr * dr;
    }
    for (int i = 0; i < c; ++i) dmin = d2[i] < dmin ? d2[i] : dmin;
    double sumUm = 0.0, pc = 0.0;
    if (dmin < kZeroDistance) {  // on a centre: full membership there
      int zeros = 0;
      for (int i = 0; i < c; ++i) zeros += d2[i] < kZeroDistance;
      const double u = 1.0 / zeros;
      const double um = square ? u * u : std::pow(u, m);
      for (int i = 0; i < c; ++i) {
        const bool on = d2[i] < kZeroDistance;
        wum[i] = on ? static_cast<float>(w * um) : 0.0f;
        sumUm += on ? um : 0.0;
        pc += on ? u * u : 0.0;
      }
    } else {
      float s = 0.0f;
      if (square) {
        for (int i = 0; i < c; ++i) t[i] = 1.0f / d2[i];
      } else {
        for (int i = 0; i < c; ++i) t[i] = static_cast<float>(std::pow(static_cast<double>(d2[i]), -e));
      }
      for (int i = 0; i < c; ++i) s += t[i];
      const float inv = 1.0f / s;
      const float wf = static_cast<float>(w);
      float pcf = 0.0f, umf = 0.0f;
      if (square) {
        for (int i = 0; i < c; ++i) {
          const float u = t[i] * inv;
          const float um = u * u;
          wum[i] = wf * um;
          umf += um;
        }
        pcf = umf;
      } else {
        for (int i = 0; i < c; ++i) {
          const float u = t[i] * inv;
          const float um = static_cast<float>(std::pow(static_cast<double>(u), m));
          wum[i] = wf * um;
          umf += um;
          pcf += u * u;
        }
      }
      sumUm = umf;
      pc = pcf;
      // sum_i u_i^m d_i = (sum_i d_i^(-1/(m-1)))^(1-m)
      objective += w * (square ? static_cast<double>(inv) : std::pow(static_cast<double>(s), 1.0 - m));
    }
    for (int i = 0; i < c; ++i) {
      const double a = wum[i];
      nb[i] += a * xb;
      ng[i] += a * xg;
      nr[i] += a * xr;
      den[i] += a;
    }
    pcSum += w * pc;
    objective += p.scatter[ks] * sumUm;
  }
  for (std::size_t i = 0; i < cs; ++i) {
    acc.num[i] = cv::Vec3d(nb[i], ng[i], nr[i]);
    acc.den[i] = den[i];
  }
  acc.objective = objective;
  acc.pcSum = pcSum;
}

inline int nearest(const Points& p, int k, const std::vector<cv::Vec3d>& centres) {
  int best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(centres.size()); ++i) {
    const double d = p.distance2(k, centres[static_cast<std::size_t>(i)]);
    if (d < bestD) bestD = d, best = i;
  }
  return best;
}

// Hard labels (and memberships when asked) of every pixel of bgr for result.centres.
void labelImage(const cv::Mat& bgr, const ColourHistogram& histogram, FcmResult& result, double m,
                bool memberships);

}  // namespace vigil::segment::detail
