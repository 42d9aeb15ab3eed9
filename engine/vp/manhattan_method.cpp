// The general detector: LSD segments and a sequential consensus on the Gaussian sphere, then
// a joint least-squares fit of the scene's structure (zenith, horizon, orthogonal pairs).
//
// Why a sequential consensus rather than J-Linkage: J-Linkage clusters every segment
// against every hypothesis (quadratic in the segments, about 1 s per image here), while
// the VPs of a man-made scene differ by orders of magnitude in support; taking the best
// hypothesis, refining it by maximum likelihood (endpoint distances, Tardif's residual) and
// removing its inliers finds the same VPs in a few milliseconds, and the joint fit that
// follows is what gives the accuracy: every vertical and horizontal segment constrains the
// zenith, the focal length and the horizon together ("Atlanta world"), and orthogonal
// horizontal pairs (tracks ⟂ sleepers) share one angle.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <random>

#include <Eigen/Dense>

#include "manhattan_frame.h"
#include "segment_join.h"
#include "vigil/vp/segment_refine.h"
#include "vigil/vp/vp_detector.h"

namespace vigil {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct Segment {
  Eigen::Vector2d p1, p2, mid, dir;  // centred pixels; dir unit
  double len = 0;
  Eigen::Vector3d line;  // unit homogeneous line in S-normalised coordinates
  double vertAngle = 0;  // angle to the image vertical, degrees [0, 90]
};

// Endpoint distance (px) of segment s from the line through its midpoint and the VP V
// (homogeneous, centred pixels).
inline double residual(const Segment& s, const Eigen::Vector3d& V) {
  const Eigen::Vector2d d(V.x() - V.z() * s.mid.x(), V.y() - V.z() * s.mid.y());
  const double n = d.norm();
  if (!(n > 1e-12)) return s.len / 2;
  // A finite VP lying on the segment itself does not explain it.
  if (V.z() != 0.0 && n / std::abs(V.z()) < s.len / 2) return s.len / 2;
  return 0.5 * s.len * std::abs(d.x() * s.dir.y() - d.y() * s.dir.x()) / n;
}

inline double sinAngle(const Segment& s, const Eigen::Vector3d& V) {
  const Eigen::Vector2d d(V.x() - V.z() * s.mid.x(), V.y() - V.z() * s.mid.y());
  const double n = d.norm();
  if (!(n > 1e-12)) return 1.0;
  return std::abs(d.x() * s.dir.y() - d.y() * s.dir.x()) / n;
}

struct Consensus {
  double tau = 1.5;              // px, endpoint distance of an inlier
  double maxSin = std::sin(2.5 * kDeg);
  bool inlier(const Segment& s, const Eigen::Vector3d& V) const {
    return residual(s, V) <= tau && sinAngle(s, V) <= maxSin;
  }
  // The hot loop of the consensus: residual() and sinAngle() from one cross product.
  // The outliers (most pairs) are rejected on squares, before any root or division.
  double score(const Segment& s, const Eigen::Vector3d& V) const {
    const double dx = V.x() - V.z() * s.mid.x(), dy = V.y() - V.z() * s.mid.y();
    const double n2 = dx * dx + dy * dy;
    if (!(n2 > 1e-24)) return 0.0;
    if (V.z() != 0.0 && n2 < 0.25 * s.len * s.len * V.z() * V.z()) return 0.0;
    const double cross = dx * s.dir.y() - dy * s.dir.x(), c2 = cross * cross;
    const double limit = std::min(maxSin, 2.0 * tau / s.len);
    if (c2 > limit * limit * n2) return 0.0;
    const double r = 0.5 * s.len * std::abs(cross) / std::sqrt(n2);
    return s.len * (1.0 - (r / tau) * (r / tau));
  }
};

// Huber-robust residual.
inline double robust(double r, double k) {
  const double a = std::abs(r);
  return a <= k ? r : std::sqrt(2 * k * a - k * k);
}

// Levenberg–Marquardt with a numeric Jacobian. f(x, r) fills r (fixed size m).
template <class F>
void levenberg(Eigen::VectorXd& x, int m, const F& f, int iterations = 15) {
  if (m == 0 || x.size() == 0) return;
  Eigen::VectorXd r(m), r2(m);
  f(x, r);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  Eigen::MatrixXd J(m, x.size());
  for (int it = 0; it < iterations; ++it) {
    for (int j = 0; j < x.size(); ++j) {
      Eigen::VectorXd xp = x;
      const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
      xp[j] += h;
      f(xp, r2);
      J.col(j) = (r2 - r) / h;
    }
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 6 && !improved; ++tries) {
      Eigen::MatrixXd Ad = A;
      for (int j = 0; j < x.size(); ++j) Ad(j, j) += lambda * A(j, j) + 1e-12;
      const Eigen::VectorXd dx = Ad.ldlt().solve(-g);
      if (!dx.allFinite()) break;
      const Eigen::VectorXd xn = x + dx;
      f(xn, r2);
      const double c2 = r2.squaredNorm();
      if (std::isfinite(c2) && c2 < cost) {
        x = xn, r = r2, cost = c2, lambda = std::max(1e-9, lambda / 3), improved = true;
        if (dx.norm() < 1e-10) return;
      } else {
        lambda *= 5;
      }
    }
    if (!improved) return;
  }
}

// Orthonormal basis of the plane orthogonal to u.
std::pair<Eigen::Vector3d, Eigen::Vector3d> tangent(const Eigen::Vector3d& u) {
  const Eigen::Vector3d ref = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d a = (ref - ref.dot(u) * u).normalized();
  return {a, u.cross(a)};
}

struct Candidate {
  Eigen::Vector3d V;  // homogeneous, centred pixels, unit
  std::vector<int> inliers;
  double support = 0;
};

Eigen::Vector3d unit(const Eigen::Vector3d& v) { return v / v.norm(); }

// ML refinement of one VP on its inliers (endpoint distances), on the sphere.
Eigen::Vector3d refineVp(const std::vector<Segment>& segs, const std::vector<int>& ids,
                         Eigen::Vector3d V, double S, double tau) {
  if (ids.size() < 2) return V;
  // Algebraic start: smallest eigenvector of sum len * l l^T (S-normalised).
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (int i : ids) M += segs[i].len * segs[i].line * segs[i].line.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
  Eigen::Vector3d u = es.eigenvectors().col(0);
  Eigen::Vector3d Va(S * u.x(), S * u.y(), u.z());
  Va = unit(Va);
  double ca = 0, cb = 0;
  for (int i : ids) ca += std::pow(residual(segs[i], Va), 2), cb += std::pow(residual(segs[i], V), 2);
  if (ca < cb) V = Va;
  // Work on the S-normalised sphere for a well-conditioned tangent parametrisation.
  Eigen::Vector3d u0 = unit(Eigen::Vector3d(V.x() / S, V.y() / S, V.z()));
  const auto [e1, e2] = tangent(u0);
  auto toV = [&](const Eigen::VectorXd& p) {
    const Eigen::Vector3d u1 = unit(u0 + p[0] * e1 + p[1] * e2);
    return unit(Eigen::Vector3d(S * u1.x(), S * u1.y(), u1.z()));
  };
  Eigen::VectorXd p = Eigen::VectorXd::Zero(2);
  levenberg(p, int(ids.size()), [&](const Eigen::VectorXd& q, Eigen::VectorXd& r) {
    const Eigen::Vector3d W = toV(q);
    for (size_t k = 0; k < ids.size(); ++k) r[k] = robust(residual(segs[ids[k]], W), tau);
  });
  return toV(p);
}

}  // namespace

VpResult detectManhattan(const cv::Mat& grey8, std::optional<double> knownFocal) {
  VpResult result;
  const int w = grey8.cols, h = grey8.rows;
  const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
  const double diag = std::hypot(double(w), double(h));
  const double S = knownFocal.value_or(diag / 2);

  // Contrast: stretch a dark or flat image to its 1–99 % range so LSD sees its edges.
  cv::Mat grey;  // never a header on grey8: the caller's pixels stay as they are
  {
    int hist[256] = {0};
    for (int y = 0; y < h; y += 2) {
      const uchar* p = grey8.ptr<uchar>(y);
      for (int x = 0; x < w; x += 2) ++hist[p[x]];
    }
    const int total = std::accumulate(hist, hist + 256, 0);
    int lo = 0, hi = 255, acc = 0;
    for (int v = 0; v < 256; ++v) if ((acc += hist[v]) >= 0.01 * total) { lo = v; break; }
    acc = 0;
    for (int v = 255; v >= 0; --v) if ((acc += hist[v]) >= 0.01 * total) { hi = v; break; }
    if (hi - lo < 8) return result;  // flat: no structure to find
    if (hi - lo < 160) {
      grey8.convertTo(grey, CV_8U, 255.0 / (hi - lo), -255.0 * lo / (hi - lo));
    } else {
      grey = grey8;
    }
  }

  // LSD at a working scale of about 700 px on the long side.
  const double scale = std::min(0.8, 700.0 / std::max(w, h));
  cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD, scale);
  std::vector<cv::Vec4f> raw;
  lsd->detect(grey, raw);
  // Near-horizontal and near-vertical edges of an aliased image come out of LSD as runs of
  // exactly axis-aligned pieces between the pixel steps, which biases far VPs towards
  // infinity. Pieces that continue each other are joined first.
  raw = vpdetail::joinCollinear(raw, std::max(1.0, 1.2 * diag / 1600.0));
  refineSegments(edgeGradient(grey), raw);
  const double minLen = std::max(12.0, 0.012 * diag);
  std::vector<Segment> segs;
  for (const cv::Vec4f& v : raw) {
    Segment s;
    s.p1 = Eigen::Vector2d(v[0] - cx, v[1] - cy);
    s.p2 = Eigen::Vector2d(v[2] - cx, v[3] - cy);
    s.len = (s.p2 - s.p1).norm();
    if (!(s.len >= minLen) || !s.p1.allFinite() || !s.p2.allFinite()) continue;
    s.mid = 0.5 * (s.p1 + s.p2);
    s.dir = (s.p2 - s.p1) / s.len;
    s.line = unit(Eigen::Vector3d(s.p1.x() / S, s.p1.y() / S, 1).cross(Eigen::Vector3d(s.p2.x() / S, s.p2.y() / S, 1)));
    s.vertAngle = std::acos(std::min(1.0, std::abs(s.dir.y()))) / kDeg;
    segs.push_back(s);
  }
  std::vector<int> byLength(segs.size());
  std::iota(byLength.begin(), byLength.end(), 0);
  std::sort(byLength.begin(), byLength.end(), [&](int a, int b) { return segs[a].len > segs[b].len; });
  if (segs.size() < 4) {
    for (const Segment& s : segs)
      result.lines.push_back({s.p1.x() + cx, s.p1.y() + cy, s.p2.x() + cx, s.p2.y() + cy, -1});
    return result;
  }

  // Sequential consensus.
  Consensus cons;
  cons.tau = std::max(1.0, 1.5 * diag / 1600.0);
  std::vector<bool> used(segs.size(), false);
  std::vector<Candidate> cands;
  std::mt19937 rng(12345);
  for (int round = 0; round < 8; ++round) {
    std::vector<int> free;
    for (int i : byLength) if (!used[i]) free.push_back(i);
    if (free.size() < 4) break;
    std::vector<int> scorers(free.begin(), free.begin() + std::min<size_t>(free.size(), 400));
    std::vector<Eigen::Vector3d> hyps;
    const int top = std::min<int>(int(free.size()), 40);
    auto addHyp = [&](int a, int b) {
      Eigen::Vector3d u = segs[a].line.cross(segs[b].line);
      const double n = u.norm();
      if (n < 1e-9) return;
      u /= n;
      hyps.push_back(unit(Eigen::Vector3d(S * u.x(), S * u.y(), u.z())));
    };
    for (int a = 0; a < top; ++a)
      for (int b = a + 1; b < top; ++b) addHyp(free[a], free[b]);
    std::vector<double> cum(free.size());
    double run = 0;
    for (size_t k = 0; k < free.size(); ++k) cum[k] = (run += segs[free[k]].len);
    std::uniform_real_distribution<double> U(0.0, run);
    for (int k = 0; k < 800; ++k) {
      const int a = int(std::lower_bound(cum.begin(), cum.end(), U(rng)) - cum.begin());
      const int b = int(std::lower_bound(cum.begin(), cum.end(), U(rng)) - cum.begin());
      if (a != b && a < int(free.size()) && b < int(free.size())) addHyp(free[a], free[b]);
    }
    double bestScore = 0;
    Eigen::Vector3d best;
    for (const Eigen::Vector3d& V : hyps) {
      double sc = 0;
      for (int i : scorers) sc += cons.score(segs[i], V);
      if (sc > bestScore) bestScore = sc, best = V;
    }
    if (bestScore <= 0) break;
    Candidate c;
    c.V = best;
    for (int pass = 0; pass < 3; ++pass) {
      c.inliers.clear();
      for (int i : free) if (cons.inlier(segs[i], c.V)) c.inliers.push_back(i);
      if (c.inliers.size() < 2) break;
      c.V = refineVp(segs, c.inliers, c.V, S, cons.tau);
    }
    c.inliers.clear();
    c.support = 0;
    for (int i : free)
      if (cons.inlier(segs[i], c.V)) c.inliers.push_back(i), c.support += segs[i].len;
    if (c.inliers.size() < 6 || c.support < 0.4 * diag) break;
    for (int i : c.inliers) used[i] = true;
    // The same VP found again (its leftovers): merge.
    bool merged = false;
    const Eigen::Vector3d uc = unit(Eigen::Vector3d(c.V.x() / S, c.V.y() / S, c.V.z()));
    for (Candidate& o : cands) {
      const Eigen::Vector3d uo = unit(Eigen::Vector3d(o.V.x() / S, o.V.y() / S, o.V.z()));
      if (std::abs(uc.dot(uo)) > std::cos(2.0 * kDeg)) {
        o.inliers.insert(o.inliers.end(), c.inliers.begin(), c.inliers.end());
        o.support += c.support;
        merged = true;
        break;
      }
    }
    if (!merged) cands.push_back(c);
  }

  // Orientation statistics of each candidate's inliers.
  const int n = int(cands.size());
  // Upright: within 40° of the image vertical, which a vertical edge at the image border
  // still is at a pitch of 25° and a roll of 15° with a short focal length.
  std::vector<double> fracVert(n, 0), fracUpright(n, 0), fracOblique(n, 0);
  for (int k = 0; k < n; ++k) {
    double tot = 0, v = 0, u = 0, o = 0;
    for (int i : cands[k].inliers) {
      tot += segs[i].len;
      if (segs[i].vertAngle < 20) v += segs[i].len;
      if (segs[i].vertAngle < 40) u += segs[i].len;
      if (segs[i].vertAngle > 15 && segs[i].vertAngle < 75) o += segs[i].len;
    }
    fracVert[k] = tot > 0 ? v / tot : 0;
    fracUpright[k] = tot > 0 ? u / tot : 0;
    fracOblique[k] = tot > 0 ? o / tot : 0;
  }
  auto isFiniteNear = [&](const Eigen::Vector3d& V, double diags) {
    return std::abs(V.z()) > 1e-12 && std::hypot(V.x() / V.z(), V.y() / V.z()) <= diags * diag;
  };
  // Zenith: the strongest VP of mostly vertical segments, in a near-vertical direction.
  int zen = -1;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d& V = cands[k].V;
    const bool upDown = std::abs(V.z()) < 1e-12
                            ? std::abs(V.y()) > std::abs(V.x()) * std::tan(60 * kDeg)
                            : std::abs(V.y() / V.z()) > std::abs(V.x() / V.z()) * std::tan(60 * kDeg) &&
                                  std::hypot(V.x() / V.z(), V.y() / V.z()) > 0.6 * diag;
    if (fracUpright[k] >= 0.6 && upDown && (zen < 0 || cands[k].support > cands[zen].support)) zen = k;
  }

  auto toRay = [&](const Eigen::Vector3d& V, double fo) { return unit(Eigen::Vector3d(V.x() / fo, V.y() / fo, V.z())); };
  auto toImage = [&](const Eigen::Vector3d& d, double fo) { return unit(Eigen::Vector3d(fo * d.x(), fo * d.y(), d.z())); };
  // Support of the VPs within 4° of the horizon that the focal length fo gives the zenith.
  auto horizonSupport = [&](double fo) {
    const Eigen::Vector3d zr = toRay(cands[zen].V, fo);
    double sum = 0;
    for (int k = 0; k < n; ++k)
      if (k != zen && std::abs(toRay(cands[k].V, fo).dot(zr)) < std::sin(4.0 * kDeg)) sum += cands[k].support;
    return sum;
  };

  // Focal length: given, or from the zenith and each finite horizontal VP (Atlanta world:
  // (h − c)·(z − c) = −f²), within a plausible range: the support-weighted median, unless
  // another pair's focal length puts more support on the horizon (one strong VP off the
  // horizon, a sloping street, must not set the focal length for all).
  double f = knownFocal.value_or(0.0);
  if (!knownFocal) {
    std::vector<std::pair<double, double>> est;  // (f, weight)
    if (zen >= 0 && std::abs(cands[zen].V.z()) > 1e-12) {
      const Eigen::Vector2d z = cands[zen].V.head<2>() / cands[zen].V.z();
      for (int k = 0; k < n; ++k) {
        if (k == zen || std::abs(cands[k].V.z()) < 1e-12) continue;
        const double f2 = -(cands[k].V.head<2>() / cands[k].V.z()).dot(z);
        if (f2 > std::pow(0.25 * diag, 2) && f2 < std::pow(3.0 * diag, 2))
          est.push_back({std::sqrt(f2), cands[k].support});
      }
    }
    if (!est.empty()) {
      std::sort(est.begin(), est.end());
      double tot = 0, acc = 0;
      for (auto& e : est) tot += e.second;
      for (auto& e : est) if ((acc += e.second) >= tot / 2) { f = e.first; break; }
      double best = horizonSupport(f);
      const double median = f;
      for (auto& e : est) {
        const double sup = horizonSupport(e.first);
        if (sup > best * 1.001 || (sup >= best && std::abs(e.first - median) < std::abs(f - median)))
          best = sup, f = e.first;
      }
    } else {
      f = 0.9 * std::max(w, h);
    }
  }

  // The orthogonal frame: a pair of VPs orthogonal to each other (and to the zenith) given
  // the focal length. Without a known focal length, the focal lengths that orthogonal pairs
  // imply are tried too (a level camera's zenith is at infinity and gives none), and the one
  // whose frame and horizon hold the most support wins.
  std::vector<Eigen::Vector3d> candV;
  std::vector<double> candSupport;
  for (const Candidate& c : cands) candV.push_back(c.V), candSupport.push_back(c.support);
  if (!knownFocal) {
    std::vector<double> focals = vpdetail::pairFocals(candV, zen, 0.25 * diag, 3.0 * diag);
    const vpdetail::OrthogonalFrame best = vpdetail::bestOrthogonalFrame(candV, candSupport, zen, focals);
    const vpdetail::OrthogonalFrame now = vpdetail::bestOrthogonalFrame(candV, candSupport, zen, {f});
    if (best.a >= 0 && best.score > 1.001 * now.score) f = best.focal;
  }
  const vpdetail::OrthogonalFrame frame = vpdetail::bestOrthogonalFrame(candV, candSupport, zen, {f});

  // Atlanta structure: horizontal VPs within 4° of the plane orthogonal to the zenith.
  std::vector<int> horiz;
  int tracks = -1, partner = -1;
  Eigen::Vector3d zRay;
  if (zen >= 0) {
    zRay = toRay(cands[zen].V, f);
    for (int k = 0; k < n; ++k)
      if (k != zen && std::abs(toRay(cands[k].V, f).dot(zRay)) < std::sin(4.0 * kDeg)) horiz.push_back(k);
  } else {
    for (int k = 0; k < n; ++k) horiz.push_back(k);
  }
  // Tracks: of the frame's pair, the one nearer the optical axis (the receding direction);
  // without a frame, the finite VP nearest the image whose segments are mostly oblique.
  if (frame.a >= 0) {
    const double za = std::abs(toRay(cands[frame.a].V, f).z()), zb = std::abs(toRay(cands[frame.b].V, f).z());
    tracks = za >= zb ? frame.a : frame.b;
    partner = za >= zb ? frame.b : frame.a;
  }
  for (int k : horiz) {
    if (frame.a >= 0) break;
    if (fracOblique[k] < 0.5 || !isFiniteNear(cands[k].V, 1.0)) continue;
    const double d = std::hypot(cands[k].V.x() / cands[k].V.z(), cands[k].V.y() / cands[k].V.z());
    if (tracks < 0 || d < std::hypot(cands[tracks].V.x() / cands[tracks].V.z(), cands[tracks].V.y() / cands[tracks].V.z()))
      tracks = k;
  }
  // Its orthogonal partner among the horizontals (Manhattan), or the predicted one when
  // enough segments point at it.
  if (zen >= 0 && tracks >= 0 && partner < 0) {
    const Eigen::Vector3d tRay = toRay(cands[tracks].V, f);
    const Eigen::Vector3d pred = unit(tRay.cross(zRay));
    double bestDot = std::sin(5.0 * kDeg);
    for (int k : horiz) {
      if (k == tracks) continue;
      const double d = std::abs(toRay(cands[k].V, f).dot(tRay));
      if (d < bestDot) bestDot = d, partner = k;
    }
    if (partner < 0) {
      Candidate c;
      c.V = toImage(pred, f);
      for (int i = 0; i < int(segs.size()); ++i)
        if (!used[i] && cons.inlier(segs[i], c.V)) c.inliers.push_back(i), c.support += segs[i].len;
      if (c.inliers.size() >= 4) {
        for (int i : c.inliers) used[i] = true;
        cands.push_back(c);
        fracVert.push_back(0), fracOblique.push_back(0);
        partner = int(cands.size()) - 1;
        horiz.push_back(partner);
      }
    }
  }

  // Joint fit: zenith (2), log focal (1, when unknown and identifiable), one angle per
  // horizontal VP on the horizon (the partner shares the tracks' angle + 90°).
  if (zen >= 0 && !horiz.empty()) {
    const Eigen::Vector3d z0 = zRay;
    const auto [e1, e2] = tangent(z0);
    const bool freeFocal = !knownFocal && std::abs(cands[zen].V.z()) > 1e-12;
    std::vector<int> hs;
    for (int k : horiz) if (k != partner) hs.push_back(k);
    const int base = 2 + (freeFocal ? 1 : 0);
    Eigen::VectorXd p = Eigen::VectorXd::Zero(base + int(hs.size()));
    auto frameOf = [&](const Eigen::VectorXd& q, Eigen::Vector3d& z, Eigen::Vector3d& a, Eigen::Vector3d& b, double& fo) {
      z = unit(z0 + q[0] * e1 + q[1] * e2);
      fo = freeFocal ? f * std::exp(q[2]) : f;
      a = unit(e1 - e1.dot(z) * z);
      b = z.cross(a);
    };
    {  // initial angles
      Eigen::Vector3d z, a, b;
      double fo;
      frameOf(p, z, a, b, fo);
      for (size_t j = 0; j < hs.size(); ++j) {
        const Eigen::Vector3d r = toRay(cands[hs[j]].V, f);
        p[base + j] = std::atan2(r.dot(b), r.dot(a));
      }
    }
    int m = 0;
    for (int k : horiz) m += int(cands[k].inliers.size());
    m += int(cands[zen].inliers.size()) + 1;
    const double prior = cons.tau;  // a weak pull towards the first focal estimate
    // Short segments of aliased edges still lean towards the pixel axes; in the joint fit a
    // segment's residual counts in proportion to its length up to `longSegment`, so the
    // long edges (poles, wall corners, rails) decide the focal length and the far VPs.
    const double longSegment = 300.0 * diag / 1600.0;
    auto model = [&](const Eigen::VectorXd& q, std::vector<Eigen::Vector3d>& V) {
      Eigen::Vector3d z, a, b;
      double fo;
      frameOf(q, z, a, b, fo);
      V.assign(cands.size(), Eigen::Vector3d::Zero());
      V[zen] = toImage(z, fo);
      for (size_t j = 0; j < hs.size(); ++j) {
        const double phi = q[base + j];
        V[hs[j]] = toImage(std::cos(phi) * a + std::sin(phi) * b, fo);
        if (hs[j] == tracks && partner >= 0)
          V[partner] = toImage(-std::sin(phi) * a + std::cos(phi) * b, fo);
      }
      return fo;
    };
    std::vector<Eigen::Vector3d> V;
    levenberg(p, m, [&](const Eigen::VectorXd& q, Eigen::VectorXd& r) {
      model(q, V);
      int k = 0;
      auto wt = [&](int i) { return std::min(1.0, segs[i].len / longSegment); };
      for (int i : cands[zen].inliers) r[k++] = wt(i) * robust(residual(segs[i], V[zen]), cons.tau);
      for (int c : horiz)
        for (int i : cands[c].inliers) r[k++] = wt(i) * robust(residual(segs[i], V[c]), cons.tau);
      r[k++] = freeFocal ? prior * q[2] : 0.0;
    }, 20);
    const double fo = model(p, V);
    if (std::isfinite(fo) && fo > 0.1 * diag && fo < 10 * diag) {
      // The tracks VP keeps the maximum-likelihood fit of its own segments: it is the
      // best-measured direction (the longest edges, rails and platform lines, nearest the
      // image), and the joint fit would move it by the errors of the weaker VPs (a zenith
      // of few short edges, an uncertain focal length). Bench tuning half: tracks hits
      // 84 → 89 %, median error 0.046° → 0.031°; the others keep the joint fit.
      for (int c : horiz)
        cands[c].V = c == tracks ? refineVp(segs, cands[c].inliers, cands[c].V, S, cons.tau) : V[c];
      cands[zen].V = V[zen];
      f = fo;
    }
  }
  if (zen >= 0) {
    result.focal = f;
    // The horizon: the image of the plane orthogonal to the zenith, a·x + b·y + c = 0 in
    // centred pixels with (a, b, c) = (z_x / f, z_y / f, z_z), then moved to pixel origin.
    const Eigen::Vector3d zr = toRay(cands[zen].V, f);
    Eigen::Vector3d l(zr.x() / f, zr.y() / f, zr.z() - zr.x() / f * cx - zr.y() / f * cy);
    const double norm = std::hypot(l.x(), l.y());
    if (l.allFinite() && norm > 0) {
      l /= norm;
      if (l.y() < 0 || (l.y() == 0 && l.x() < 0)) l = -l;
      result.horizon = VpHorizon{l, HorizonSource::Zenith};
    }
  }

  // Final assignment: every segment to the VP that explains it best.
  std::vector<double> votes(cands.size(), 0.0);
  std::vector<int> assign(segs.size(), -1);
  for (int i = 0; i < int(segs.size()); ++i) {
    double best = cons.tau;
    for (int k = 0; k < int(cands.size()); ++k) {
      if (sinAngle(segs[i], cands[k].V) > cons.maxSin) continue;
      const double r = residual(segs[i], cands[k].V);
      if (r <= best) best = r, assign[i] = k;
    }
    if (assign[i] >= 0) votes[assign[i]] += segs[i].len;
  }

  // Labels and the order: the structure (zenith, horizon VPs) by vote, then the others.
  std::vector<int> order(cands.size());
  std::iota(order.begin(), order.end(), 0);
  auto inStructure = [&](int k) {
    return k == zen || std::find(horiz.begin(), horiz.end(), k) != horiz.end() || zen < 0;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (inStructure(a) != inStructure(b)) return inStructure(a);
    return votes[a] > votes[b];
  });
  int firstHorizontal = -1;
  std::vector<int> rank(cands.size(), -1);
  for (int k : order) {
    if (votes[k] <= 0) continue;
    VpLabel label = VpLabel::Other;
    if (k == zen) label = VpLabel::Vertical;
    else if (k == tracks) label = VpLabel::Tracks;
    else if (k == partner) label = VpLabel::Horizontal;
    else if (inStructure(k) && partner < 0 && firstHorizontal < 0 && fracVert[k] < 0.6)
      label = VpLabel::Horizontal, firstHorizontal = k;
    const Eigen::Vector3d& c = cands[k].V;
    const std::optional<VanishingPoint> vp =
        imageVp(Eigen::Vector3d(c.x() + cx * c.z(), c.y() + cy * c.z(), c.z()), w, h, label, votes[k]);
    if (!vp) continue;
    rank[k] = int(result.vps.size());
    result.vps.push_back(*vp);
  }
  for (int i = 0; i < int(segs.size()); ++i) {
    const Segment& s = segs[i];
    result.lines.push_back({s.p1.x() + cx, s.p1.y() + cy, s.p2.x() + cx, s.p2.y() + cy,
                            assign[i] >= 0 ? rank[assign[i]] : -1});
  }
  return result;
}

}  // namespace vigil
