#include "vigil/vp/segment_refine.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include <Eigen/Dense>

namespace vigil {

EdgeGradient edgeGradient(const cv::Mat& grey8) {
  // The 5×5 Sobel is a derivative of a binomial blur (σ ≈ 1): the blur spreads each aliased
  // step over a few pixels, so the derivative's peak moves smoothly with the true edge
  // instead of jumping pixel by pixel.
  EdgeGradient g;
  cv::Sobel(grey8, g.gx, CV_32F, 1, 0, 5, 1.0 / 48);
  cv::Sobel(grey8, g.gy, CV_32F, 0, 1, 5, 1.0 / 48);
  return g;
}

namespace {

// Bilinear sample of the derivative along (nx, ny) at (x, y); the caller keeps (x, y) one
// pixel inside the image.
inline double directional(const EdgeGradient& g, double x, double y, double nx, double ny) {
  const int x0 = int(x), y0 = int(y);
  const double ax = x - x0, ay = y - y0;
  const float* gx0 = g.gx.ptr<float>(y0) + x0;
  const float* gx1 = g.gx.ptr<float>(y0 + 1) + x0;
  const float* gy0 = g.gy.ptr<float>(y0) + x0;
  const float* gy1 = g.gy.ptr<float>(y0 + 1) + x0;
  const double w00 = (1 - ax) * (1 - ay), w01 = ax * (1 - ay), w10 = (1 - ax) * ay, w11 = ax * ay;
  const double dx = w00 * gx0[0] + w01 * gx0[1] + w10 * gx1[0] + w11 * gx1[1];
  const double dy = w00 * gy0[0] + w01 * gy0[1] + w10 * gy1[0] + w11 * gy1[1];
  return dx * nx + dy * ny;
}

// Weighted total least squares: a point on the line and its unit direction.
bool fitLine(const std::vector<EdgePoint>& pts, Eigen::Vector2d& mean, Eigen::Vector2d& dir) {
  double wsum = 0;
  mean.setZero();
  for (const EdgePoint& e : pts) mean += e.strength * Eigen::Vector2d(e.x, e.y), wsum += e.strength;
  if (!(wsum > 0)) return false;
  mean /= wsum;
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (const EdgePoint& e : pts) {
    const Eigen::Vector2d d = Eigen::Vector2d(e.x, e.y) - mean;
    C += e.strength * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  dir = es.eigenvectors().col(1);
  return dir.allFinite();
}

int sampleCount(double len, int maxSamples) { return std::min(maxSamples, int(len - 4.0)); }

constexpr double kMaxMove = 1.5;  // px an endpoint may move
constexpr int kRefineSamples = 96;  // along one segment: enough to average the noise out

}  // namespace

std::vector<EdgePoint> traceEdge(const EdgeGradient& g, double ax, double ay, double bx, double by,
                                 int reach, int maxSamples) {
  std::vector<EdgePoint> pts;
  const Eigen::Vector2d a(ax, ay), b(bx, by);
  const double len = (b - a).norm();
  if (!(len >= 8.0) || reach < 1 || maxSamples < 1 || g.gx.empty()) return pts;
  const double xmax = g.gx.cols - 2.0, ymax = g.gx.rows - 2.0;
  const Eigen::Vector2d d = (b - a) / len, n(-d.y(), d.x());
  // Samples away from the ends, where corners and junctions bend the edge.
  const int count = sampleCount(len, maxSamples);
  const double step = (len - 4.0) / count;
  const int taps = 2 * reach + 3;  // offsets -reach-1 .. reach+1
  std::vector<double> profile(size_t(taps) * count);
  std::vector<Eigen::Vector2d> base(count);
  std::vector<bool> inside(count, false);
  double polarity = 0;
  int valid = 0;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d c = a + (2.0 + (k + 0.5) * step) * d;
    base[k] = c;
    const Eigen::Vector2d lo = c - (reach + 1) * n, hi = c + (reach + 1) * n;
    if (std::min({lo.x(), hi.x(), lo.y(), hi.y()}) < 1.0 || std::max(lo.x(), hi.x()) > xmax ||
        std::max(lo.y(), hi.y()) > ymax)
      continue;
    inside[k] = true;
    for (int t = 0; t < taps; ++t) {
      const Eigen::Vector2d q = c + double(t - reach - 1) * n;
      profile[size_t(k) * taps + t] = directional(g, q.x(), q.y(), n.x(), n.y());
    }
    polarity += profile[size_t(k) * taps + reach + 1];
    ++valid;
  }
  if (valid < 6 || polarity == 0.0) return pts;
  const double sign = polarity > 0 ? 1.0 : -1.0;
  std::vector<double> peaks;
  for (int k = 0; k < count; ++k) {
    if (!inside[k]) continue;
    const double* v = &profile[size_t(k) * taps];
    int best = 1;
    for (int t = 2; t < taps - 1; ++t)
      if (sign * v[t] > sign * v[best]) best = t;
    const double l = sign * v[best - 1], m = sign * v[best], r = sign * v[best + 1];
    if (!(m > 0 && m >= l && m >= r)) continue;
    const double curv = l - 2 * m + r;
    const double delta = curv < 0 ? std::clamp(0.5 * (l - r) / curv, -0.5, 0.5) : 0.0;
    const Eigen::Vector2d p = base[k] + (best - reach - 1 + delta) * n;
    pts.push_back({p.x(), p.y(), m});
    peaks.push_back(m);
  }
  if (int(pts.size()) < std::max(6, count / 2)) return {};
  // Weak peaks are noise or a neighbouring edge: keep those above a third of the median.
  std::nth_element(peaks.begin(), peaks.begin() + peaks.size() / 2, peaks.end());
  const double floor = peaks[peaks.size() / 2] / 3.0;
  pts.erase(std::remove_if(pts.begin(), pts.end(), [&](const EdgePoint& e) { return e.strength < floor; }),
            pts.end());
  return pts;
}

void refineSegments(const EdgeGradient& g, std::vector<cv::Vec4f>& segments) {
  for (cv::Vec4f& s : segments) {
    const Eigen::Vector2d a(s[0], s[1]), b(s[2], s[3]);
    std::vector<EdgePoint> pts = traceEdge(g, a.x(), a.y(), b.x(), b.y(), 2, kRefineSamples);
    if (pts.empty()) continue;
    const int enough = std::max(6, sampleCount((b - a).norm(), kRefineSamples) / 2);
    Eigen::Vector2d mean, dir;
    bool ok = int(pts.size()) >= enough && fitLine(pts, mean, dir);
    if (ok) {
      // One robust pass: points more than 0.75 px off the first fit are dropped.
      const Eigen::Vector2d nn(-dir.y(), dir.x());
      pts.erase(std::remove_if(pts.begin(), pts.end(),
                               [&](const EdgePoint& e) {
                                 return std::abs(nn.dot(Eigen::Vector2d(e.x, e.y) - mean)) > 0.75;
                               }),
                pts.end());
      ok = int(pts.size()) >= enough && fitLine(pts, mean, dir);
    }
    if (!ok) continue;
    const Eigen::Vector2d nn(-dir.y(), dir.x());
    if (std::abs(nn.dot(a - mean)) > kMaxMove || std::abs(nn.dot(b - mean)) > kMaxMove) continue;
    const Eigen::Vector2d a2 = mean + dir.dot(a - mean) * dir, b2 = mean + dir.dot(b - mean) * dir;
    s = cv::Vec4f(float(a2.x()), float(a2.y()), float(b2.x()), float(b2.y()));
  }
}

}  // namespace vigil
