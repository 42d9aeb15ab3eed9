// The VP test bench's scenes (vp_bench_scenes.h): planar pieces in a world frame (x along
// the tracks, y to the left, z up), drawn by the painter's algorithm at twice the output
// resolution and area-averaged down, so that every edge is anti-aliased at its exact
// sub-pixel position; then optics blur, gain, sensor noise and 8-bit quantisation.
#include "vigil/vp/vp_bench_scenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include <Eigen/Geometry>

#include "vigil/core/error.h"
#include "vigil/vp/vp_detector.h"

namespace vigil {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr int kSuper = 2;       // drawing resolution over the output's
constexpr int kShift = 4;       // fixed-point bits of cv drawing coordinates
constexpr double kNear = 0.5;   // m, near clipping plane

using V3 = Eigen::Vector3d;

struct Piece {
  std::array<V3, 4> corner;  // a planar quad, in order
  double grey = 128;
  int layer = 1;             // 0 big surfaces, 1 details on them, 2 raised objects, 3 people
  bool textured = false;     // big surfaces: a noise texture inside
};

struct Camera {
  Eigen::Matrix3d R;  // cv (x right, y down, z forward) from world
  V3 centre;
  double f, cx, cy;
  V3 toCamera(const V3& p) const { return R * (p - centre); }
  cv::Point2d project(const V3& c) const { return {f * c.x() / c.z() + cx, f * c.y() / c.z() + cy}; }
};

Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, V3::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, V3::UnitZ()).toRotationMatrix(); }

// Axis-aligned-in-a-frame box as its faces: origin o, edges a, b, c (vectors).
void addBox(std::vector<Piece>& out, const V3& o, const V3& a, const V3& b, const V3& c, double grey, int layer) {
  const V3 q[8] = {o, o + a, o + a + b, o + b, o + c, o + a + c, o + a + b + c, o + b + c};
  const int faces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 2, 6, 5}};
  for (int k = 0; k < 6; ++k) {
    Piece p;
    for (int j = 0; j < 4; ++j) p.corner[j] = q[faces[k][j]];
    // Faces differ in shade as lit faces do.
    p.grey = std::clamp(grey * (0.75 + 0.1 * k), 5.0, 250.0);
    p.layer = layer;
    out.push_back(p);
  }
}

void addQuad(std::vector<Piece>& out, const V3& o, const V3& a, const V3& b, double grey, int layer,
             bool textured = false) {
  Piece p;
  p.corner = {o, o + a, o + a + b, o + b};
  p.grey = grey;
  p.layer = layer;
  p.textured = textured;
  out.push_back(p);
}

// Sutherland–Hodgman against the near plane, in camera coordinates.
std::vector<V3> clipNear(const std::vector<V3>& poly) {
  std::vector<V3> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const V3& a = poly[i];
    const V3& b = poly[(i + 1) % poly.size()];
    const bool ina = a.z() >= kNear, inb = b.z() >= kNear;
    if (ina) out.push_back(a);
    if (ina != inb) out.push_back(a + (b - a) * ((kNear - a.z()) / (b.z() - a.z())));
  }
  return out;
}

cv::Point fixedPoint(const cv::Point2d& p) {
  // Output pixel x ↔ drawing pixel kSuper·x + (kSuper − 1)/2, in 1/16 px.
  const double s = double(1 << kShift), off = (kSuper - 1) / 2.0;
  auto clampd = [](double v) { return std::clamp(v, -1e6, 1e6); };
  return {int(std::lround(clampd((kSuper * p.x + off) * s))), int(std::lround(clampd((kSuper * p.y + off) * s)))};
}

struct World {
  std::vector<Piece> pieces;
  std::vector<std::pair<std::string, V3>> directions;  // the scene's VP directions
};

World buildWorld(std::mt19937& rng, bool sparse, bool stairs, bool turnedWall) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto U = [&](double a, double b) { return a + (b - a) * u(rng); };
  World w;
  const V3 X = V3::UnitX(), Y = V3::UnitY(), Z = V3::UnitZ();
  const double x0 = -20, x1 = sparse ? U(25, 45) : U(80, 140), P = U(6, 10);  // platform width
  const double g = U(0.7, 1.3);  // overall reflectance
  auto G = [&](double v) { return std::clamp(v * g * U(0.85, 1.15), 8.0, 245.0); };
  addQuad(w.pieces, V3(x0, -11, 0), (x1 - x0) * X, 11 * Y, G(70), 0, true);
  addQuad(w.pieces, V3(x0, 0, 1), (x1 - x0) * X, P * Y, G(140), 0, true);
  addQuad(w.pieces, V3(x0, 0, 0), (x1 - x0) * X, Z, G(95), 0);
  addQuad(w.pieces, V3(x0, P + 1, 0), (x1 - x0) * X, 6 * Z, G(160), 0, true);
  const double band = U(0.4, 0.8);
  addQuad(w.pieces, V3(x0, band, 1), (x1 - x0) * X, U(0.1, 0.3) * Y, G(210), 1);
  const int tracks = sparse ? 1 : 2;
  for (int t = 0; t < tracks; ++t) {
    const double yt = -2.4 - 4.6 * t;
    for (double side : {-0.75, 0.75})
      addQuad(w.pieces, V3(x0, yt + side, 0.16), (x1 - x0) * X, 0.07 * Y, G(185), 1);
    if (!sparse)
      for (double x = x0 + U(0, 0.65); x < std::min(x1, 70.0); x += 0.65)
        addQuad(w.pieces, V3(x, yt - 1.3, 0.1), 0.25 * X, 2.6 * Y, G(100), 1);
  }
  if (!sparse) {
    for (double x = x0 + U(0, 1.5); x < std::min(x1, 50.0); x += 1.5)  // tile joints
      addQuad(w.pieces, V3(x, 0, 1.002), 0.02 * X, P * Y, G(118), 1);
    for (double h : {1.5, 3.0, 4.5})  // wall joints
      addQuad(w.pieces, V3(x0, P + 0.99, h), (x1 - x0) * X, 0.03 * Z, G(130), 1);
  }
  // Canopy: cross beams and longitudinal beams.
  const double roof = U(4.8, 6.5);
  const double beamStep = sparse ? 12.0 : U(4, 7);
  for (double x = x0 + U(0, beamStep); x < std::min(x1, 80.0); x += beamStep)
    addBox(w.pieces, V3(x, -0.5, roof), 0.2 * X, (P + 1.5) * Y, 0.3 * Z, G(120), 2);
  for (double y : {1.0, P / 2, P - 0.5})
    if (!sparse || y == 1.0) addBox(w.pieces, V3(x0, y, roof - 0.2), (x1 - x0) * X, 0.2 * Y, 0.2 * Z, G(110), 2);
  // Poles and pilasters.
  const double poleStep = U(6, 10);
  for (double x = x0 + U(0, poleStep); x < std::min(x1, 90.0); x += poleStep) {
    addBox(w.pieces, V3(x, U(2.5, 3.5), 1), 0.15 * X, 0.15 * Y, (roof - 1) * Z, G(90), 2);
    if (!sparse) addBox(w.pieces, V3(x + 1, P + 0.7, 0), 0.4 * X, 0.3 * Y, 6 * Z, G(150), 2);
  }
  // Benches.
  if (!sparse)
    for (double x = x0 + U(0, 12); x < std::min(x1, 60.0); x += U(9, 14)) {
      const double y = U(P - 2.5, P - 0.8);
      addBox(w.pieces, V3(x, y, 1.45), 1.8 * X, 0.45 * Y, 0.06 * Z, G(100), 2);
      addBox(w.pieces, V3(x, y + 0.4, 1.5), 1.8 * X, 0.05 * Y, 0.45 * Z, G(105), 2);
      for (double lx : {0.1, 1.6}) addBox(w.pieces, V3(x + lx, y + 0.1, 1), 0.08 * X, 0.3 * Y, 0.45 * Z, G(60), 2);
    }
  w.directions = {{"tracks", X}, {"horizontal", Y}, {"vertical", Z}};
  if (stairs) {  // an escalator rising along the platform: handrails, side panels and steps
    const double a = U(20, 35) * kDeg, L = U(8, 14), xs = U(5, 25), ys = U(1.5, P - 3);
    const V3 d(std::cos(a), 0, std::sin(a));
    for (double y : {ys, ys + 1.6}) {
      addQuad(w.pieces, V3(xs, y, 1), L * d, 0.9 * Z, G(170), 2);
      addBox(w.pieces, V3(xs, y - 0.04, 2.0), L * d, 0.08 * Y, 0.08 * Z, G(60), 2);
    }
    for (double s = 0.3; s < L; s += 0.4)
      addQuad(w.pieces, V3(xs, ys, 1) + s * d + V3(0, 0, 0.02), 0.03 * X, 1.6 * Y, G(80), 2);
    w.directions.push_back({"stairs", d});
  }
  if (turnedWall) {  // a kiosk wall turned about the vertical, with horizontal joints
    const double b = (u(rng) < 0.5 ? 1 : -1) * U(20, 70) * kDeg, L = U(6, 12);
    const V3 d(std::cos(b), std::sin(b), 0), o(U(12, 35), U(1.5, P - 1.5), 1);
    addQuad(w.pieces, o, L * d, 3.2 * Z, G(175), 2);
    for (double h = 0.4; h < 3.2; h += U(0.35, 0.7))
      addQuad(w.pieces, o + V3(0, 0, h) - 0.02 * d.cross(Z), L * d, 0.04 * Z, G(110), 2);
    w.directions.push_back({"turned-wall", d});
  }
  if (sparse) {  // few lines: keep a random third of the details
    std::vector<Piece> kept;
    for (const Piece& p : w.pieces)
      if (p.layer == 0 || u(rng) < 0.35) kept.push_back(p);
    w.pieces = kept;
  }
  return w;
}

void addPeople(std::vector<Piece>& out, std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < count; ++k) {
    const V3 foot(3 + 35 * u(rng), 0.5 + 6 * u(rng), 1);
    const double yaw = u(rng) * kPi;
    const V3 a = 0.5 * V3(std::cos(yaw), std::sin(yaw), 0), b = 0.32 * V3(-std::sin(yaw), std::cos(yaw), 0);
    addBox(out, foot - a / 2 - b / 2, a, b, 1.5 * V3::UnitZ(), 30 + 180 * u(rng), 3);
    addBox(out, foot - a / 4 - b / 4 + V3(0, 0, 1.5), a / 2, b / 2, 0.25 * V3::UnitZ(), 150, 3);
  }
}

}  // namespace

const char* toString(VpBenchHalf half) { return half == VpBenchHalf::Tuning ? "tuning" : "held-back"; }

VpBenchScene makeVpBenchScene(VpBenchHalf half, int index, int width, int height) {
  checkInput(width >= 160 && height >= 120, "a bench scene needs at least 160×120 pixels");
  checkInput(index >= 0, "a bench scene index must not be negative");
  // Disjoint seed ranges for the halves.
  std::mt19937 rng(std::uint32_t(index) * 2654435761u + (half == VpBenchHalf::Tuning ? 17u : 1000003u));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto U = [&](double a, double b) { return a + (b - a) * u(rng); };
  VpBenchScene s;
  s.render = u(rng) < 0.5 ? "lines" : "textured";
  s.clutter = u(rng) < 0.4;
  s.occluders = u(rng) < 0.5;
  s.sparse = u(rng) < 0.25;
  s.dark = u(rng) < 0.3;
  const bool stairs = u(rng) < 0.6, turned = u(rng) < 0.5;
  s.yawDeg = U(-35, 35), s.pitchDeg = U(-25, 25), s.rollDeg = U(-15, 15);
  s.focal = std::exp(U(std::log(600.0), std::log(2000.0))) * width / 1280.0;
  s.cx = (width - 1) / 2.0, s.cy = (height - 1) / 2.0;
  World world = buildWorld(rng, s.sparse, stairs, turned);
  if (s.occluders) addPeople(world.pieces, rng, 3 + int(u(rng) * 10));

  Camera cam;
  Eigen::Matrix3d base;
  base << 0, -1, 0, 0, 0, -1, 1, 0, 0;  // looking along +x, level
  // Positive pitch looks down towards the tracks.
  cam.R = Eigen::AngleAxisd(s.rollDeg * kDeg, V3::UnitZ()).toRotationMatrix() * rotX(s.pitchDeg * kDeg) * base *
          rotZ(s.yawDeg * kDeg).transpose();
  cam.centre = V3(0, U(0.5, 6), U(2.5, 4.5));
  cam.f = s.focal, cam.cx = s.cx, cam.cy = s.cy;

  // Draw far to near within each layer.
  const cv::Size big(width * kSuper, height * kSuper);
  const double background = U(60, 170);
  cv::Mat canvas(big, CV_8U, cv::Scalar(background));
  {  // a slow shading gradient, so "flat" is never exactly flat
    cv::Mat ramp(2, 2, CV_32F);
    for (int k = 0; k < 4; ++k) ramp.at<float>(k / 2, k % 2) = float(U(-15, 15));
    cv::resize(ramp, ramp, big, 0, 0, cv::INTER_LINEAR);
    cv::Mat c;
    canvas.convertTo(c, CV_32F);
    c += ramp;
    c.convertTo(canvas, CV_8U);
  }
  cv::Mat texture(big, CV_8U);
  {
    cv::RNG local(rng());
    cv::Mat n(big / 8, CV_32F);
    local.fill(n, cv::RNG::NORMAL, 0, 1);
    cv::resize(n, n, big, 0, 0, cv::INTER_CUBIC);
    cv::Mat fine(big, CV_32F);
    local.fill(fine, cv::RNG::NORMAL, 0, 1);
    cv::GaussianBlur(fine, fine, cv::Size(), 1.2);
    cv::Mat t = 128 + 14 * n + 18 * fine;
    t.convertTo(texture, CV_8U);
  }
  struct Drawn {
    double depth;
    int layer;
    const Piece* piece;
  };
  std::vector<Drawn> order;
  for (const Piece& p : world.pieces) {
    V3 c = V3::Zero();
    for (const V3& q : p.corner) c += cam.toCamera(q) / 4.0;
    order.push_back({c.norm(), p.layer, &p});
  }
  std::sort(order.begin(), order.end(), [](const Drawn& a, const Drawn& b) {
    return a.layer != b.layer ? a.layer < b.layer : a.depth > b.depth;
  });
  const bool lines = s.render == "lines";
  const cv::Rect frame(0, 0, width, height);
  std::vector<int> segments(world.directions.size(), 0);
  std::vector<double> visible(world.directions.size(), 0.0);
  for (const Drawn& d : order) {
    const Piece& p = *d.piece;
    std::vector<V3> poly;
    for (const V3& q : p.corner) poly.push_back(cam.toCamera(q));
    poly = clipNear(poly);
    if (poly.size() < 3) continue;
    std::vector<cv::Point> pts;
    std::vector<cv::Point2d> image;
    for (const V3& q : poly) image.push_back(cam.project(q)), pts.push_back(fixedPoint(image.back()));
    const double contrast = (u(rng) < 0.5 ? -1 : 1) * U(6, 60);
    if (lines) {
      if (p.layer == 0) continue;  // surfaces: their edges come with the details
      const double v = std::clamp(background + contrast, 0.0, 255.0);
      cv::polylines(canvas, std::vector<std::vector<cv::Point>>{pts}, true, cv::Scalar(v), u(rng) < 0.7 ? 1 : 2,
                    cv::LINE_AA, kShift);
    } else {
      cv::fillPoly(canvas, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(p.grey), cv::LINE_AA, kShift);
      if (p.textured) {
        cv::Mat mask(big, CV_8U, cv::Scalar(0));
        cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255), cv::LINE_8, kShift);
        cv::Mat shade;
        cv::addWeighted(texture, p.grey / 128.0, canvas, 0.0, 0.0, shade);
        shade.copyTo(canvas, mask);
      }
    }
    if (p.layer == 3) continue;  // people are not structure
    // Support of the truth: the piece's visible edges (before occlusion).
    for (size_t k = 0; k < p.corner.size(); ++k) {
      const V3 e = (p.corner[(k + 1) % 4] - p.corner[k]);
      if (e.norm() < 1e-9) continue;
      for (size_t j = 0; j < world.directions.size(); ++j) {
        if (std::abs(e.normalized().dot(world.directions[j].second)) < std::cos(0.2 * kDeg)) continue;
        std::vector<V3> seg = clipNear({cam.toCamera(p.corner[k]), cam.toCamera(p.corner[(k + 1) % 4])});
        if (seg.size() < 2) continue;
        cv::Point2d a = cam.project(seg[0]), b = cam.project(seg[1]);
        cv::Point ia(int(std::clamp(a.x, -1e6, 1e6)), int(std::clamp(a.y, -1e6, 1e6)));
        cv::Point ib(int(std::clamp(b.x, -1e6, 1e6)), int(std::clamp(b.y, -1e6, 1e6)));
        if (!cv::clipLine(frame, ia, ib)) continue;
        const double len = std::hypot(double(ib.x - ia.x), double(ib.y - ia.y));
        if (len >= 15) ++segments[j], visible[j] += len;
      }
    }
  }
  if (s.clutter) {  // random segments and arcs in no particular direction
    const int n = 100 + int(u(rng) * 200);
    for (int k = 0; k < n; ++k) {
      const cv::Point2d a(U(0, width), U(0, height));
      const double t = U(0, kPi), len = U(10, 90);
      const cv::Point2d b = a + len * cv::Point2d(std::cos(t), std::sin(t));
      cv::line(canvas, fixedPoint(a), fixedPoint(b), cv::Scalar(U(0, 255)), 1 + int(u(rng) * 2), cv::LINE_AA, kShift);
    }
    for (int k = 0; k < 30; ++k)
      cv::ellipse(canvas, fixedPoint({U(0, width), U(0, height)}),
                  cv::Size(int(U(5, 60) * kSuper) << kShift, int(U(5, 60) * kSuper) << kShift), U(0, 180), 0,
                  U(60, 360), cv::Scalar(U(0, 255)), 2, cv::LINE_AA, kShift);
  }
  cv::Mat small, img;
  cv::resize(canvas, small, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  small.convertTo(img, CV_32F);
  cv::GaussianBlur(img, img, cv::Size(), U(0.5, 1.0));
  const double gain = s.dark ? U(0.15, 0.3) : U(0.7, 1.1);
  cv::Mat noise(img.size(), CV_32F);
  cv::RNG sensor(rng());
  sensor.fill(noise, cv::RNG::NORMAL, 0, s.dark ? U(1.0, 2.0) : U(1.0, 3.0));
  img = img * gain + noise;
  img.convertTo(s.image, CV_8U);

  for (size_t j = 0; j < world.directions.size(); ++j) {
    const auto& [name, d] = world.directions[j];
    const VpLabel label = name == "tracks" ? VpLabel::Tracks
                          : name == "horizontal" ? VpLabel::Horizontal
                          : name == "vertical" ? VpLabel::Vertical : VpLabel::Other;
    const V3 c = cam.R * d;
    const V3 h(cam.f * c.x() + cam.cx * c.z(), cam.f * c.y() + cam.cy * c.z(), c.z());
    const std::optional<VanishingPoint> vp = imageVp(h, width, height, label, 0.0);
    if (!vp) continue;
    VpBenchTruth t;
    t.vp = *vp;
    t.name = name;
    t.segments = segments[j];
    t.visiblePx = visible[j];
    t.scorable = t.segments >= 3 && t.visiblePx >= 0.15 * std::hypot(double(width), double(height));
    s.truth.push_back(t);
  }
  // Horizon: the image of the plane orthogonal to the vertical, l = K⁻ᵀ R z.
  const V3 z = cam.R * V3::UnitZ();
  V3 l(z.x() / cam.f, z.y() / cam.f, z.z() - cam.cx * z.x() / cam.f - cam.cy * z.y() / cam.f);
  s.horizon = l / std::hypot(l.x(), l.y());
  return s;
}

}  // namespace vigil
