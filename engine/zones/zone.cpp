#include "vigil/zones/zone.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <set>

#include "vigil/core/error.h"

namespace vigil::zones {
namespace {

double cross(cv::Point2d o, cv::Point2d a, cv::Point2d b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

int sign(double v, double scale) {
  const double tol = 1e-12 * scale;
  return v > tol ? 1 : v < -tol ? -1 : 0;
}

bool onSegment(cv::Point2d a, cv::Point2d b, cv::Point2d p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segments ab and cd share a point.
bool segmentsMeet(cv::Point2d a, cv::Point2d b, cv::Point2d c, cv::Point2d d) {
  const double scale = 1.0 + std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y),
                                       std::abs(c.x), std::abs(c.y), std::abs(d.x), std::abs(d.y)});
  const double s2 = scale * scale;
  const int d1 = sign(cross(a, b, c), s2), d2 = sign(cross(a, b, d), s2);
  const int d3 = sign(cross(c, d, a), s2), d4 = sign(cross(c, d, b), s2);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && onSegment(a, b, c)) || (d2 == 0 && onSegment(a, b, d)) ||
         (d3 == 0 && onSegment(c, d, a)) || (d4 == 0 && onSegment(c, d, b));
}

std::string pointText(cv::Point2d p) {
  auto f = [](double v) {
    std::string s = std::to_string(std::round(v * 10.0) / 10.0);
    return s.substr(0, s.find('.') + 2);
  };
  return "(" + f(p.x) + ", " + f(p.y) + ")";
}

void checkPolygon(const Zone& zone, cv::Size size) {
  const std::string who = "zone \"" + zone.name + "\": ";
  const auto& poly = zone.polygon;
  const int n = static_cast<int>(poly.size());
  checkInput(n >= 3, who + "a polygon needs at least 3 vertices, got " + std::to_string(n));
  for (int i = 0; i < n; ++i) {
    const cv::Point2d p = poly[static_cast<std::size_t>(i)];
    checkInput(std::isfinite(p.x) && std::isfinite(p.y), who + "vertex " + std::to_string(i + 1) + " is not a number");
    checkInput(p.x >= 0.0 && p.y >= 0.0 && p.x <= size.width && p.y <= size.height,
               who + "vertex " + std::to_string(i + 1) + " " + pointText(p) + " lies outside the " +
                   sizeToString(size.width, size.height) + " image");
  }
  for (int i = 0; i < n; ++i)
    checkInput(poly[static_cast<std::size_t>(i)] != poly[static_cast<std::size_t>((i + 1) % n)],
               who + "vertices " + std::to_string(i + 1) + " and " + std::to_string((i + 1) % n + 1) +
                   " are the same point");
  const auto [a, b] = firstSelfIntersection(poly);
  checkInput(a < 0, who + "the polygon crosses itself (edge " + std::to_string(a + 1) + " meets edge " +
                        std::to_string(b + 1) + "); draw its outline without crossing");
  checkInput(std::abs(polygonArea(poly)) >= 1.0, who + "the polygon encloses no area (less than one pixel)");
}

}  // namespace

const char* toString(ZoneKind kind) { return kind == ZoneKind::Polygon ? "polygon" : "colour_cluster"; }

double polygonArea(const std::vector<cv::Point2d>& polygon) {
  double a = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d p = polygon[i], q = polygon[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

std::pair<int, int> firstSelfIntersection(const std::vector<cv::Point2d>& polygon) {
  const int n = static_cast<int>(polygon.size());
  auto at = [&](int i) { return polygon[static_cast<std::size_t>(i % n)]; };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back over each other.
        const int s = i == 0 && j == n - 1 ? 0 : j;  // the shared vertex
        const cv::Point2d shared = at(s), p = at(s == 0 ? n - 1 : s - 1), q = at(s + 1);
        const double scale = 1.0 + std::abs(shared.x) + std::abs(shared.y);
        if (sign(cross(shared, p, q), scale * scale) == 0 && (p - shared).dot(q - shared) > 0.0)
          return {i, j};
        continue;
      }
      if (segmentsMeet(at(i), at(i + 1), at(j), at(j + 1))) return {i, j};
    }
  return {-1, -1};
}

bool insidePolygon(const std::vector<cv::Point2d>& polygon, cv::Point2d point) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const cv::Point2d a = polygon[i], b = polygon[j];
    const double scale = 1.0 + std::abs(a.x) + std::abs(a.y) + std::abs(b.x) + std::abs(b.y);
    if (sign(cross(a, b, point), scale * scale) == 0 && onSegment(a, b, point)) return true;
    if ((a.y > point.y) != (b.y > point.y) &&
        point.x < (b.x - a.x) * (point.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

std::vector<cv::Point2d> clipToImage(const std::vector<cv::Point2d>& polygon, cv::Size size) {
  std::vector<cv::Point2d> out = polygon;
  // Each image edge as "inside when f(p) >= 0".
  const double w = size.width, h = size.height;
  const std::function<double(cv::Point2d)> edges[] = {
      [](cv::Point2d p) { return p.x; }, [w](cv::Point2d p) { return w - p.x; },
      [](cv::Point2d p) { return p.y; }, [h](cv::Point2d p) { return h - p.y; }};
  for (const auto& f : edges) {
    std::vector<cv::Point2d> in;
    in.swap(out);
    const std::size_t n = in.size();
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Point2d a = in[i], b = in[(i + 1) % n];
      const double fa = f(a), fb = f(b);
      if (fa >= 0.0) out.push_back(a);
      if ((fa >= 0.0) != (fb >= 0.0)) out.push_back(a + (b - a) * (fa / (fa - fb)));
    }
  }
  for (cv::Point2d& p : out)  // rounding can leave a vertex a hair outside
    p.x = std::clamp(p.x, 0.0, w), p.y = std::clamp(p.y, 0.0, h);
  return out;
}

void CameraZones::check() const {
  checkInput(imageSize.width >= 1 && imageSize.height >= 1 && imageSize.width <= 16384 &&
                 imageSize.height <= 16384,
             "the zones' image size must lie between 1 and 16384 pixels a side, got " +
                 sizeToString(imageSize.width, imageSize.height));
  std::set<std::string> names;
  for (const Zone& z : zones) {
    checkInput(!z.name.empty(), "every zone needs a name");
    checkInput(names.insert(z.name).second, "two zones are named \"" + z.name + "\"; names must differ");
    const std::string who = "zone \"" + z.name + "\": ";
    if (z.kind == ZoneKind::Polygon || !z.polygon.empty()) checkPolygon(z, imageSize);
    if (z.kind == ZoneKind::ColourCluster) {
      checkInput(z.centres.size() >= 2 && z.centres.size() <= 255,
                 who + "a colour cluster needs the 2..255 cluster centres it was picked from, got " +
                     std::to_string(z.centres.size()));
      for (const cv::Vec3d& c : z.centres)
        for (int k = 0; k < 3; ++k)
          checkInput(std::isfinite(c[k]) && c[k] >= 0.0 && c[k] <= 255.0,
                     who + "cluster centres must be B, G, R levels in 0..255");
      checkInput(z.cluster >= 0 && z.cluster < static_cast<int>(z.centres.size()),
                 who + "cluster " + std::to_string(z.cluster) + " is not one of the " +
                     std::to_string(z.centres.size()) + " centres (0.." +
                     std::to_string(z.centres.size() - 1) + ")");
    }
  }
}

CameraZones CameraZones::scaledTo(cv::Size size) const {
  checkInput(size.width > 0 && size.height > 0, "cannot apply zones to an empty image");
  if (size == imageSize) return *this;
  const double sx = static_cast<double>(size.width) / imageSize.width;
  const double sy = static_cast<double>(size.height) / imageSize.height;
  checkInput(std::abs(sx / sy - 1.0) <= 0.01,
             "the zones were drawn on a " + sizeToString(imageSize.width, imageSize.height) +
                 " image but the camera gives " + sizeToString(size.width, size.height) +
                 " (another aspect ratio): draw the zones again for this camera");
  CameraZones out = *this;
  out.imageSize = size;
  for (Zone& z : out.zones)
    for (cv::Point2d& p : z.polygon)
      p = {std::clamp(p.x * sx, 0.0, double(size.width)), std::clamp(p.y * sy, 0.0, double(size.height))};
  return out;
}

cv::Mat zoneMask(const Zone& zone, cv::Size size, const cv::Mat& background) {
  cv::Mat polygonMask(size, CV_8U, cv::Scalar(zone.polygon.empty() ? 255 : 0));
  // Scan lines through the pixel centres (x + 0.5, y + 0.5): a pixel is in when its centre
  // is (even-odd rule, as insidePolygon).
  const std::vector<cv::Point2d>& poly = zone.polygon;
  const std::size_t n = poly.size();
  std::vector<double> xs;
  for (int y = 0; y < size.height && n >= 3; ++y) {
    const double cy = y + 0.5;
    xs.clear();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const cv::Point2d a = poly[i], b = poly[j];
      if ((a.y > cy) != (b.y > cy)) xs.push_back(a.x + (b.x - a.x) * (cy - a.y) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    std::uint8_t* row = polygonMask.ptr<std::uint8_t>(y);
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int from = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int to = std::min(size.width - 1, static_cast<int>(std::floor(xs[k + 1] - 0.5)));
      for (int x = from; x <= to; ++x) row[x] = 255;
    }
  }
  if (zone.kind == ZoneKind::Polygon) return polygonMask;
  checkInput(!background.empty() && background.size() == size && background.type() == CV_8UC3,
             "zone \"" + zone.name + "\" is a colour cluster: it needs an 8-bit colour picture of the empty scene of " +
                 sizeToString(size.width, size.height));
  cv::Mat mask(size, CV_8U);
  const std::size_t c = zone.centres.size();
  for (int y = 0; y < size.height; ++y) {
    const cv::Vec3b* row = background.ptr<cv::Vec3b>(y);
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < size.width; ++x) {
      std::size_t best = 0;
      double bestD = 1e300;
      for (std::size_t i = 0; i < c; ++i) {
        const cv::Vec3d d = cv::Vec3d(row[x][0], row[x][1], row[x][2]) - zone.centres[i];
        const double d2 = d.dot(d);
        if (d2 < bestD) bestD = d2, best = i;
      }
      out[x] = best == static_cast<std::size_t>(zone.cluster) ? 255 : 0;
    }
  }
  // Noise leaves specks of other clusters inside the band and of the band's colour
  // elsewhere; 3 px structures at 640 px width.
  const int k = std::max(3, (size.width / 320) | 1);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k});
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, kernel);
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
  return mask & polygonMask;
}

}  // namespace vigil::zones
