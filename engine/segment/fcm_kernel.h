#pragma once
// Private to engine/segment: the weighted FCM pass shared by fuzzyCMeans and the cluster
// count. Points are stored channel by channel (float) for a tight inner loop; sums in double.

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "vigil/segment/colour_histogram.h"
#include "vigil/segment/fuzzy_cmeans.h"

namespace vigil::segment::detail {

// The histogram's points channel by channel, padded with weightless copies of the last
// point to a whole number of kLanes so that fcmPass works on kLanes points at a time.
struct Points {
  static constexpr int kLanes = 8;
  std::vector<float> b, g, r;
  std::vector<double> w, scatter;  // w = 0 and scatter = 0 on the padding

  explicit Points(const ColourHistogram& h) : n_(h.size()) {
    const std::size_t n = h.colours.size();
    const std::size_t padded = (n + kLanes - 1) / kLanes * kLanes;
    b.resize(padded), g.resize(padded), r.resize(padded);
    for (std::size_t k = 0; k < padded; ++k) {
      const cv::Vec3f& x = h.colours[std::min(k, n - 1)];
      b[k] = x[0], g[k] = x[1], r[k] = x[2];
    }
    w = h.weights;
    w.resize(padded, 0.0);
    scatter = h.scatter;
    scatter.resize(padded, 0.0);
  }
  int size() const { return n_; }  // real points, without the padding
  cv::Vec3d colour(int k) const {
    const auto i = static_cast<std::size_t>(k);
    return {b[i], g[i], r[i]};
  }
  double distance2(int k, const cv::Vec3d& c) const {
    const auto i = static_cast<std::size_t>(k);
    const double db = b[i] - c[0], dg = g[i] - c[1], dr = r[i] - c[2];
    return db * db + dg * dg + dr * dr;
  }

 private:
  int n_;
};

// Sums of one pass: numerators sum w u^m x, denominators sum w u^m, objective J_m, and the
// partition-coefficient sum sum w sum u^2.
struct Accumulator {
  explicit Accumulator(int clusters)
      : num(static_cast<std::size_t>(clusters), cv::Vec3d(0, 0, 0)),
        den(static_cast<std::size_t>(clusters), 0.0) {}
  std::vector<float> scratch;
  std::vector<double> sums;
  std::vector<cv::Vec3d> num;
  std::vector<double> den;
  double objective = 0.0;
  double pcSum = 0.0;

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
// (U, centres) and the partition-coefficient sum. Memberships in float, sums in double.
void fcmPass(const Points& p, const std::vector<cv::Vec3d>& centres, double m, Accumulator& acc);

// For k-means++: out[k] = min(d2[k], |x_k - c|^2) over the padded points (out and d2 two
// different arrays); returns sum_k w_k out[k].
double nearestPotential(const Points& p, const double* d2, const cv::Vec3d& c, double* out);

// Index of the nearest centre (lowest among equals) of every padded point into out.
void nearestCentres(const Points& p, const std::vector<cv::Vec3d>& centres, int* out);

// Hard labels (and memberships when asked) of every pixel of bgr for result.centres.
void labelImage(const cv::Mat& bgr, const ColourHistogram& histogram, FcmResult& result, double m,
                bool memberships);

}  // namespace vigil::segment::detail
