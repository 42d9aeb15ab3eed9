#include "vigil/calib/radial_from_lines.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <vector>

#include <Eigen/Dense>

#include "vigil/core/error.h"
#include "vigil/vp/segment_refine.h"

namespace vigil {

bool undistortPoint(double k1, double cx, double cy, double norm, double& x, double& y) {
  const double dx = (x - cx) / norm, dy = (y - cy) / norm;
  const double rd = std::hypot(dx, dy);
  if (rd == 0.0 || k1 == 0.0) return true;
  // Newton on r + k1 r³ = rd from r = rd; only the monotone branch (1 + 3 k1 r² > 0) counts.
  double r = rd;
  for (int it = 0; it < 20; ++it) {
    const double slope = 1.0 + 3.0 * k1 * r * r;
    if (!(slope > 1e-6)) return false;
    const double step = (r + k1 * r * r * r - rd) / slope;
    r -= step;
    if (!(r > 0.0)) return false;
    if (std::abs(step) < 1e-12) break;
  }
  if (std::abs(r + k1 * r * r * r - rd) > 1e-9 || !(1.0 + 3.0 * k1 * r * r > 0)) return false;
  x = cx + dx * (r / rd) * norm;
  y = cy + dy * (r / rd) * norm;
  return true;
}

cv::Mat distortRadial(const cv::Mat& image, double k1) {
  checkInput(!image.empty(), "no image to distort");
  checkInput(std::isfinite(k1) && std::abs(k1) < 1.0, "k1 must lie in (-1, 1)");
  const double cx = (image.cols - 1) / 2.0, cy = (image.rows - 1) / 2.0, norm = std::hypot(cx, cy);
  cv::Mat mapX(image.size(), CV_32F), mapY(image.size(), CV_32F);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      double ux = x, uy = y;
      if (!undistortPoint(k1, cx, cy, norm, ux, uy)) ux = uy = -1e4;  // outside: border colour
      mapX.at<float>(y, x) = float(ux);
      mapY.at<float>(y, x) = float(uy);
    }
  cv::Mat out;
  cv::remap(image, out, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  return out;
}

namespace {

cv::Mat toGrey8(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4) cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else if (image.channels() == 1) grey = image;
  else throw InputError("an image for k1 needs 1, 3 or 4 channels, this one has " + std::to_string(image.channels()));
  if (grey.depth() == CV_8U) return grey;
  cv::Mat f, out;
  grey.convertTo(f, CV_32F);
  cv::patchNaNs(f, 0.0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(f, &lo, &hi);
  if (!(hi > lo) || !std::isfinite(hi - lo)) return cv::Mat::zeros(grey.size(), CV_8U);
  f.convertTo(out, CV_8U, 255.0 / (hi - lo), -lo * 255.0 / (hi - lo));
  return out;
}

struct Piece {
  Eigen::Vector2d a, b, d;  // d: unit, a → b
  double len;
};

// Links segment ends that continue each other: the gap below `maxGap`, directions within
// 8°, the other end within 1.5 px (+ 5 % of the gap) of the line, and ahead of it. Each end
// keeps its best partner, and a link is made only when both ends agree, so chains are
// paths. Returns the chains as lists of segment indices.
std::vector<std::vector<int>> linkChains(const std::vector<Piece>& s, double maxGap) {
  const int n = int(s.size());
  // End e of segment i: 2i (a, outward −d) or 2i+1 (b, outward +d).
  auto endPoint = [&](int e) { return (e & 1) ? s[e / 2].b : s[e / 2].a; };
  auto outward = [&](int e) { return (e & 1) ? s[e / 2].d : Eigen::Vector2d(-s[e / 2].d); };
  const double cosTol = std::cos(8.0 * 3.14159265358979323846 / 180.0);
  std::vector<int> best(2 * n, -1);
  std::vector<double> bestScore(2 * n, 1e300);
  // Grid of ends, cell = maxGap, for near-linear time.
  std::vector<std::pair<long long, int>> cells;
  auto key = [&](const Eigen::Vector2d& p) {
    return (long long)(std::floor(p.x() / maxGap)) * 1000003LL + (long long)(std::floor(p.y() / maxGap));
  };
  for (int e = 0; e < 2 * n; ++e) cells.push_back({key(endPoint(e)), e});
  std::sort(cells.begin(), cells.end());
  for (int e = 0; e < 2 * n; ++e) {
    const Eigen::Vector2d p = endPoint(e), u = outward(e);
    const long long gx = (long long)std::floor(p.x() / maxGap), gy = (long long)std::floor(p.y() / maxGap);
    for (long long ix = gx - 1; ix <= gx + 1; ++ix)
      for (long long iy = gy - 1; iy <= gy + 1; ++iy) {
        const long long k = ix * 1000003LL + iy;
        auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, -1));
        for (; it != cells.end() && it->first == k; ++it) {
          const int f = it->second;
          if (f / 2 == e / 2) continue;
          const Eigen::Vector2d q = endPoint(f), v = outward(f);
          const double gap = (q - p).norm();
          if (gap > maxGap || -u.dot(v) < cosTol) continue;
          const double ahead = (q - p).dot(u);
          const double lateral = std::abs(Eigen::Vector2d(-u.y(), u.x()).dot(q - p));
          if (ahead < -3.0 || lateral > 1.5 + 0.05 * gap) continue;
          const double score = gap + 3.0 * lateral;
          if (score < bestScore[e]) bestScore[e] = score, best[e] = f;
        }
      }
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int e = 0; e < 2 * n; ++e) {
    const int f = best[e];
    if (f >= 0 && best[f] == e && e < f) {
      const int ra = root(e / 2), rb = root(f / 2);
      if (ra != rb) parent[ra] = rb;  // a cycle (a closed outline) is left open
    }
  }
  std::vector<std::vector<int>> groups(n);
  for (int i = 0; i < n; ++i) groups[root(i)].push_back(i);
  std::vector<std::vector<int>> chains;
  for (auto& g : groups)
    if (!g.empty()) chains.push_back(std::move(g));
  return chains;
}

struct Chain {
  std::vector<Eigen::Vector2d> p;  // distorted pixels
  std::vector<double> w;
};

constexpr double kSigma = 0.5;  // px: edge noise scale of the robust cost

// Mean square distance (px²) of the undistorted points of a chain from their weighted TLS
// line; negative when a point has no undistorted position.
double chainMs(const Chain& c, double k1, double cx, double cy, double norm) {
  double wsum = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> u(c.p.size());
  for (size_t i = 0; i < c.p.size(); ++i) {
    double x = c.p[i].x(), y = c.p[i].y();
    if (!undistortPoint(k1, cx, cy, norm, x, y)) return -1.0;
    u[i] = Eigen::Vector2d(x, y);
    mean += c.w[i] * u[i], wsum += c.w[i];
  }
  mean /= wsum;
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (size_t i = 0; i < u.size(); ++i) C += c.w[i] * (u[i] - mean) * (u[i] - mean).transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(C, Eigen::EigenvaluesOnly).eigenvalues()[0] / wsum;
}

double totalCost(const std::vector<Chain>& chains, double k1, double cx, double cy, double norm) {
  double cost = 0;
  for (const Chain& c : chains) {
    const double ms = chainMs(c, k1, cx, cy, norm);
    if (ms < 0) return 1e300;
    cost += double(c.p.size()) * std::log1p(ms / (kSigma * kSigma));
  }
  return cost;
}

double medianRms(const std::vector<Chain>& chains, double k1, double cx, double cy, double norm) {
  std::vector<double> r;
  for (const Chain& c : chains) r.push_back(std::sqrt(std::max(0.0, chainMs(c, k1, cx, cy, norm))));
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return r[r.size() / 2];
}

// Grid over [kMinK1, kMaxK1], then golden section between the best node's neighbours.
double searchK1(const std::vector<Chain>& chains, double cx, double cy, double norm) {
  const double step = 0.01;
  double bestK = 0, bestCost = 1e300;
  for (double k = kMinK1; k <= kMaxK1 + 1e-12; k += step) {
    const double c = totalCost(chains, k, cx, cy, norm);
    if (c < bestCost) bestCost = c, bestK = k;
  }
  double a = std::max(kMinK1, bestK - step), b = std::min(kMaxK1, bestK + step);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double f1 = totalCost(chains, x1, cx, cy, norm), f2 = totalCost(chains, x2, cx, cy, norm);
  for (int it = 0; it < 30; ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - phi * (b - a), f1 = totalCost(chains, x1, cx, cy, norm);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + phi * (b - a), f2 = totalCost(chains, x2, cx, cy, norm);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

// The observability check of the estimate (see its use).
constexpr double kProbeK1 = 0.02;
constexpr double kMinCostRise = 0.01;

RadialEstimate estimateRadialK1(const cv::Mat& image) {
  checkInput(!image.empty() && image.cols >= 64 && image.rows >= 64,
             "k1 needs an image of at least 64×64 pixels");
  cv::Mat grey = toGrey8(image);
  // k1 is defined on r over the half diagonal, so it does not change with the image's scale:
  // a huge still (8000×6000) is measured on a 1600 px copy.
  if (std::max(grey.cols, grey.rows) > 2000) {
    const double factor = 1600.0 / std::max(grey.cols, grey.rows);
    cv::Mat small;
    cv::resize(grey, small, cv::Size(), factor, factor, cv::INTER_AREA);
    grey = small;
  }
  const double cx = (grey.cols - 1) / 2.0, cy = (grey.rows - 1) / 2.0, norm = std::hypot(cx, cy);
  const double diag = 2.0 * norm;
  // Full-resolution LSD: its segments follow a curved edge as chords of a few dozen pixels.
  cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<cv::Vec4f> raw;
  lsd->detect(grey, raw);
  std::vector<Piece> pieces;
  const double minLen = std::max(12.0, 0.01 * diag);
  for (const cv::Vec4f& v : raw) {
    Piece p{Eigen::Vector2d(v[0], v[1]), Eigen::Vector2d(v[2], v[3]), Eigen::Vector2d::Zero(), 0.0};
    p.len = (p.b - p.a).norm();
    if (!(p.len >= minLen) || !p.a.allFinite() || !p.b.allFinite()) continue;
    p.d = (p.b - p.a) / p.len;
    pieces.push_back(p);
  }
  const EdgeGradient g = edgeGradient(grey);
  std::vector<Chain> chains;
  for (const std::vector<int>& ids : linkChains(pieces, std::max(10.0, 0.01 * diag))) {
    Chain c;
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (int i : ids) {
      const Piece& s = pieces[i];
      // Curves leave a long chord by a few pixels: trace 3 px either side.
      for (const EdgePoint& e : traceEdge(g, s.a.x(), s.a.y(), s.b.x(), s.b.y(), 3, int(s.len / 2))) {
        c.p.emplace_back(e.x, e.y);
        c.w.push_back(e.strength);
        lo = lo.cwiseMin(c.p.back()), hi = hi.cwiseMax(c.p.back());
      }
    }
    // Only long chains see the curvature; a chain is kept from a fifth of the half diagonal.
    if (c.p.size() >= 20 && (hi - lo).norm() >= 0.2 * norm) chains.push_back(std::move(c));
  }
  RadialEstimate out;
  out.chains = int(chains.size());
  double extent = 0;
  for (const Chain& c : chains) out.points += int(c.p.size());
  for (const Chain& c : chains) {
    Eigen::Vector2d lo = c.p[0], hi = c.p[0];
    for (const auto& p : c.p) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    extent += (hi - lo).norm();
  }
  checkInput(out.chains >= 8 && extent >= 0.1 * diag * 8,
             "too few long straight edges to estimate k1 (" + std::to_string(out.chains) +
                 " edge chains of at least a fifth of the half diagonal)");
  double k1 = searchK1(chains, cx, cy, norm);
  // Chains that stay bent at the estimate are not straight in the world (or join two
  // lines): dropped, when they lie beyond 2.5 × the median rms, and the search repeated.
  const double limit = 2.5 * medianRms(chains, k1, cx, cy, norm);
  std::vector<Chain> straight;
  for (const Chain& c : chains)
    if (std::sqrt(std::max(0.0, chainMs(c, k1, cx, cy, norm))) <= limit) straight.push_back(c);
  if (straight.size() >= 8 && straight.size() < chains.size()) {
    chains = std::move(straight);
    k1 = searchK1(chains, cx, cy, norm);
  }
  out.chains = int(chains.size());
  out.points = 0;
  for (const Chain& c : chains) out.points += int(c.p.size());
  out.k1 = k1;
  out.rmsBefore = medianRms(chains, 0.0, cx, cy, norm);
  out.rmsAfter = medianRms(chains, out.k1, cx, cy, norm);
  // Observability: edges that tell k1 make the cost rise clearly when k1 moves by 0.02 (on
  // station renders, lit or distorted: by 4 % to 31 %); faint, short edges leave it flat (a
  // dark ambient-only frame: 0.03 %, where the search had settled on a meaningless 0.117).
  const double c0 = totalCost(chains, k1, cx, cy, norm);
  const double c1 = std::min(totalCost(chains, k1 + kProbeK1, cx, cy, norm),
                             totalCost(chains, k1 - kProbeK1, cx, cy, norm));
  checkInput(c0 > 0.0 && (c1 - c0) >= kMinCostRise * c0,
             "the edges do not constrain k1 (the fit hardly changes when k1 moves by 0.02); use a well lit "
             "frame with long straight edges");
  return out;
}

}  // namespace vigil
