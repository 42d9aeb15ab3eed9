// The thesis's "station" method (SPEC.md, thesis §4-1), with its weak points fixed when
// `adaptive` is set: Canny thresholds from the image's gradient statistics (dark indoor
// scenes), a Hough threshold that lets the 50 strongest lines be found whatever the image
// size, pixel tolerances scaled with the image (the thesis worked on 1280×960 enhanced
// frames), near-duplicate Hough peaks removed before the 50 are counted.
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vigil/vp/vp_detector.h"

namespace vigil {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

enum Cluster { kTracks = 0, kHorizontal = 1, kVertical = 2 };

struct PolarLine {
  double rho = 0, thetaDeg = 0;  // thesis convention: rho >= 0, theta in [0, 360)
  double vote = 1;
  int cluster = kTracks;
  int merged = -1;  // index of its merged line
};

double angleDiff(double a, double b) {  // degrees, in [0, 180]
  double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

int clusterOf(double t) {
  if (std::abs(t - 90.0) <= 3.0 || std::abs(t - 270.0) <= 7.0) return kHorizontal;
  if (t <= 3.0 || t >= 353.0) return kVertical;
  return kTracks;
}

struct Point {
  Eigen::Vector3d h;  // homogeneous: (x, y, 1) or (dx, dy, 0)
  double vote = 0;
  std::vector<int> lines;  // merged lines that made it
};

// Canny thresholds from the gradient statistics: the high threshold at the 90th percentile
// of the L1 gradient magnitude (Canny's own measure), at least 5 × its median (noise) and
// within [20, 200]; low = high / 4 as the thesis's 50/200.
std::pair<double, double> adaptiveCanny(const cv::Mat& blurred) {
  cv::Mat gx, gy;
  cv::Sobel(blurred, gx, CV_16S, 1, 0, 3);
  cv::Sobel(blurred, gy, CV_16S, 0, 1, 3);
  std::vector<int> hist(2048, 0);
  long total = 0;
  for (int y = 0; y < gx.rows; y += 2) {
    const short* a = gx.ptr<short>(y);
    const short* b = gy.ptr<short>(y);
    for (int x = 0; x < gx.cols; x += 2) {
      const int m = std::min(2047, std::abs(a[x]) + std::abs(b[x]));
      ++hist[m], ++total;
    }
  }
  long acc = 0;
  int p50 = -1, p90 = 2047;
  for (int m = 0; m < 2048; ++m) {
    acc += hist[m];
    if (p50 < 0 && acc >= 0.5 * total) p50 = m;
    if (acc >= 0.9 * total) { p90 = m; break; }
  }
  // Above the noise (5 × the median gradient, mostly noise in any image) and above 20.
  const double high = std::clamp(std::max(double(p90), 5.0 * p50), 20.0, 200.0);
  return {high / 4.0, high};
}

// The chord of the line x cos t + y sin t = rho inside the image.
VpLine chord(double rho, double t, int w, int h) {
  const double c = std::cos(t), s = std::sin(t);
  std::vector<cv::Point2d> pts;
  auto add = [&](double x, double y) {
    if (x >= -0.5 && x <= w - 0.5 && y >= -0.5 && y <= h - 0.5) pts.emplace_back(x, y);
  };
  if (std::abs(s) > 1e-9) {
    add(-0.5, (rho + 0.5 * c) / s);
    add(w - 0.5, (rho - (w - 0.5) * c) / s);
  }
  if (std::abs(c) > 1e-9) {
    add((rho + 0.5 * s) / c, -0.5);
    add((rho - (h - 0.5) * s) / c, h - 0.5);
  }
  VpLine l;
  if (pts.size() >= 2) {
    l.x1 = pts[0].x, l.y1 = pts[0].y, l.x2 = pts[1].x, l.y2 = pts[1].y;
    for (size_t i = 1; i < pts.size(); ++i)
      if (std::hypot(pts[i].x - pts[0].x, pts[i].y - pts[0].y) > std::hypot(l.x2 - l.x1, l.y2 - l.y1))
        l.x2 = pts[i].x, l.y2 = pts[i].y;
  }
  return l;
}

}  // namespace

VpResult detectStation(const cv::Mat& grey, bool adaptive) {
  VpResult result;
  const int w = grey.cols, h = grey.rows;
  const double scale = adaptive ? std::hypot(double(w), double(h)) / 1600.0 : 1.0;

  cv::Mat blurred, edges;
  cv::GaussianBlur(grey, blurred, cv::Size(5, 5), 1.4);
  double lowT = 50, highT = 200;
  if (adaptive) std::tie(lowT, highT) = adaptiveCanny(blurred);
  cv::Canny(blurred, edges, lowT, highT, 3, false);

  // Standard Hough (1 px, 1°). OpenCV returns the peaks sorted by votes.
  std::vector<cv::Vec3f> peaks;
  const int houghThreshold =
      adaptive ? std::max(30, int(std::lround(0.05 * std::min(w, h)))) : 100;
  cv::HoughLines(edges, peaks, 1.0, kDeg, houghThreshold);

  std::vector<PolarLine> lines;
  for (const cv::Vec3f& p : peaks) {
    if (lines.size() >= 50) break;
    PolarLine l;
    l.rho = p[0];
    l.thetaDeg = p[1] / kDeg;
    if (l.rho < 0) l.rho = -l.rho, l.thetaDeg += 180.0;
    l.thetaDeg = std::fmod(l.thetaDeg, 360.0);
    if (adaptive) {  // a neighbouring peak of a line already kept is the same edge
      bool dup = false;
      for (const PolarLine& k : lines)
        dup = dup || (std::abs(k.rho - l.rho) <= 3.0 && angleDiff(k.thetaDeg, l.thetaDeg) <= 2.0);
      if (dup) continue;
    }
    l.cluster = clusterOf(l.thetaDeg);
    lines.push_back(l);
  }

  // Flag and vote, per cluster.
  const double lineTol[3][2] = {{20, 7}, {19, 15}, {20, 15}};  // tracks, horizontal, vertical
  std::vector<PolarLine> merged;
  for (int c = 0; c < 3; ++c) {
    std::vector<int> members;
    for (int i = 0; i < int(lines.size()); ++i)
      if (lines[i].cluster == c) members.push_back(i);
    std::vector<int> flag(members.size(), -1);
    for (size_t a = 0; a < members.size(); ++a) {
      if (flag[a] >= 0) continue;
      flag[a] = int(merged.size());
      const PolarLine& la = lines[members[a]];
      double rhoSum = 0, thetaSum = 0;
      int n = 0;
      for (size_t b = a; b < members.size(); ++b) {
        const PolarLine& lb = lines[members[b]];
        if (b != a && (flag[b] >= 0 || std::abs(lb.rho - la.rho) > lineTol[c][0] * scale ||
                       angleDiff(lb.thetaDeg, la.thetaDeg) > lineTol[c][1]))
          continue;
        flag[b] = flag[a];
        rhoSum += lb.rho;
        // Circular mean around the first member (vertical lines straddle 0°/360°).
        double d = lb.thetaDeg - la.thetaDeg;
        if (d > 180) d -= 360;
        if (d < -180) d += 360;
        thetaSum += d;
        ++n;
        lines[members[b]].merged = flag[a];
      }
      PolarLine m;
      m.rho = rhoSum / n;
      m.thetaDeg = std::fmod(la.thetaDeg + thetaSum / n + 360.0, 360.0);
      m.vote = n;
      m.cluster = c;
      merged.push_back(m);
    }
  }

  // Pairwise intersections per cluster, vote = product; parallel lines meet at infinity.
  const double pointTol[3][2] = {{100, 100}, {-1, 50}, {200, 1500}};
  const VpLabel labels[3] = {VpLabel::Tracks, VpLabel::Horizontal, VpLabel::Vertical};
  for (int c = 0; c < 3; ++c) {
    std::vector<int> ids;
    for (int i = 0; i < int(merged.size()); ++i)
      if (merged[i].cluster == c) ids.push_back(i);
    std::vector<Point> points;
    for (size_t a = 0; a < ids.size(); ++a) {
      for (size_t b = a + 1; b < ids.size(); ++b) {
        const PolarLine& l1 = merged[ids[a]];
        const PolarLine& l2 = merged[ids[b]];
        const double t1 = l1.thetaDeg * kDeg, t2 = l2.thetaDeg * kDeg;
        const double det = std::cos(t1) * std::sin(t2) - std::sin(t1) * std::cos(t2);
        Point p;
        if (std::abs(det) < 1e-9) {
          const double t = 0.5 * (t1 + t2);
          p.h = Eigen::Vector3d(-std::sin(t), std::cos(t), 0.0);
        } else {
          p.h = Eigen::Vector3d((l1.rho * std::sin(t2) - l2.rho * std::sin(t1)) / det,
                                (std::cos(t1) * l2.rho - std::cos(t2) * l1.rho) / det, 1.0);
        }
        p.vote = l1.vote * l2.vote;
        p.lines = {ids[a], ids[b]};
        points.push_back(p);
      }
    }
    // A single merged line: its VP lies along it, the thesis's far-away case → infinity.
    if (ids.size() == 1) {
      const double t = merged[ids[0]].thetaDeg * kDeg;
      points.push_back({Eigen::Vector3d(-std::sin(t), std::cos(t), 0.0), merged[ids[0]].vote, {ids[0]}});
    }
    // Intersection merging (flag and vote on points); points at infinity merge by direction.
    std::vector<int> flag(points.size(), -1);
    std::vector<Point> groups;
    for (size_t a = 0; a < points.size(); ++a) {
      if (flag[a] >= 0) continue;
      flag[a] = int(groups.size());
      Point g;
      g.h = Eigen::Vector3d::Zero();
      int n = 0;
      for (size_t b = a; b < points.size(); ++b) {
        if (flag[b] >= 0 && b != a) continue;
        const Eigen::Vector3d& pa = points[a].h;
        const Eigen::Vector3d& pb = points[b].h;
        bool same = false;
        if (pa.z() == 0 && pb.z() == 0) {
          same = std::abs(pa.x() * pb.y() - pa.y() * pb.x()) < std::sin(2.0 * kDeg);
        } else if (pa.z() != 0 && pb.z() != 0) {
          same = (pointTol[c][0] < 0 || std::abs(pa.x() - pb.x()) <= pointTol[c][0] * scale) &&
                 std::abs(pa.y() - pb.y()) <= pointTol[c][1] * scale;
        }
        if (!same && b != a) continue;
        flag[b] = flag[a];
        Eigen::Vector3d hb = pb;
        if (pb.z() == 0 && hb.dot(pa) < 0) hb = -hb;
        g.h += hb;
        g.vote += points[b].vote;
        g.lines.insert(g.lines.end(), points[b].lines.begin(), points[b].lines.end());
        ++n;
      }
      g.h /= n;
      groups.push_back(g);
    }
    if (groups.empty()) continue;
    const Point& best = *std::max_element(groups.begin(), groups.end(),
                                          [](const Point& x, const Point& y) { return x.vote < y.vote; });
    const std::optional<VanishingPoint> vp = imageVp(best.h, w, h, labels[c], best.vote);
    if (!vp) continue;
    const int index = int(result.vps.size());
    result.vps.push_back(*vp);
    for (int m : best.lines) merged[m].merged = -2 - index;  // mark: supports VP `index`
  }

  // Strongest first; remap the line assignments.
  std::vector<int> order(result.vps.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return result.vps[a].vote > result.vps[b].vote; });
  std::vector<int> rank(order.size());
  std::vector<VanishingPoint> sorted;
  for (size_t i = 0; i < order.size(); ++i) rank[order[i]] = int(i), sorted.push_back(result.vps[order[i]]);
  result.vps = sorted;
  for (const PolarLine& l : lines) {
    VpLine out = chord(l.rho, l.thetaDeg * kDeg, w, h);
    if (l.merged >= 0 && merged[l.merged].merged <= -2) out.vp = rank[-2 - merged[l.merged].merged];
    result.lines.push_back(out);
  }
  return result;
}

}  // namespace vigil
