#include "vigil/hw/sim/renderer.h"

#include <opencv2/core/utility.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace vigil::sim {
namespace {

struct WorldLight {
  bool isNear = false;
  Eigen::Vector3d direction;  // world, towards the light (distant) / aim axis (near)
  Eigen::Vector3d position;   // world (near)
  double intensity = 0.0;
  double aimDistanceSq = 1.0;
};

// The scenes a ray is cast against: one, or a static one plus a dynamic one.
struct SceneSet {
  const Scene* first = nullptr;
  const Scene* second = nullptr;

  bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit, const Scene** which) const {
    bool found = false;
    if (first->intersect(ray, tMin, tMax, hit)) found = true, tMax = hit.t, *which = first;
    if (second && second->intersect(ray, tMin, tMax, hit)) found = true, *which = second;
    return found;
  }
  bool occluded(const Ray& ray, double tMin, double tMax) const {
    return first->occluded(ray, tMin, tMax) || (second && second->occluded(ray, tMin, tMax));
  }
};

std::vector<WorldLight> toWorld(const LightRig& rig, const PinholeCamera& camera,
                                const SceneSet& scenes) {
  std::vector<WorldLight> out;
  for (const auto& l : rig.lights) {
    WorldLight w;
    w.intensity = l.intensity;
    w.direction = camera.fromVigilDirection(l.direction).normalized();
    if (l.position) {
      w.isNear = true;
      w.position = camera.fromVigilPoint(*l.position);
      // Falloff is 1 at the aim point: the first surface from the light along -direction
      // (the light's direction is given at its aim point).
      Hit hit;
      const Scene* which = nullptr;
      const double d = scenes.intersect(Ray{w.position, -w.direction}, 1e-6, 1e6, hit, &which)
                           ? hit.t
                           : 1.0;
      w.aimDistanceSq = d * d;
    }
    out.push_back(w);
  }
  return out;
}

// Unit vector to light l from p, with the distance to test for occluders and the falloff.
Eigen::Vector3d towards(const WorldLight& l, const LightRig& rig, const Eigen::Vector3d& p,
                        double* maxT, double* falloff) {
  *maxT = 1e6;
  *falloff = 1.0;
  if (!l.isNear) return l.direction;
  Eigen::Vector3d toLight = l.position - p;
  const double d2 = toLight.squaredNorm();
  *maxT = std::sqrt(d2);
  toLight /= *maxT;
  *falloff = l.aimDistanceSq / d2;
  if (rig.beamSigmaDeg > 0.0) {
    const double offAxis = std::acos(std::clamp(toLight.dot(l.direction), -1.0, 1.0));
    const double s = offAxis / (rig.beamSigmaDeg * M_PI / 180.0);
    *falloff *= std::exp(-0.5 * s * s);
  }
  return toLight;
}

// Offsets a shadow ray's origin off the surface, proportional to the distance, so that a
// surface does not shadow itself through rounding.
Eigen::Vector3d shadowOrigin(const Eigen::Vector3d& p, const Eigen::Vector3d& normal, double t) {
  return p + normal * (1e-5 + 1e-6 * t);
}

// Casts pixel (x, y) against the scenes (nearest hit below tMax) and writes it into out.
// Returns false (leaving the pixel alone) when nothing is hit.
bool castPixel(const SceneSet& scenes, const PinholeCamera& camera, const LightRig& rig,
               const std::vector<WorldLight>& lights, int x, int y, double tMax,
               GeometryBuffers& out) {
  const Ray ray{camera.centre(), camera.rayDirection(x, y)};
  Hit hit;
  const Scene* which = nullptr;
  if (!scenes.intersect(ray, 1e-6, tMax, hit, &which)) return false;
  const Primitive& prim = which->primitive(hit.primitive);
  Eigen::Vector3d normal = hit.normal;
  if (normal.dot(ray.direction) > 0.0) normal = -normal;  // seen from inside: flip
  const Eigen::Vector3d p = ray.origin + hit.t * ray.direction;
  const Eigen::Vector3d nv = camera.vigilFromWorld() * normal;
  out.normals.at<cv::Vec3f>(y, x) = cv::Vec3f(static_cast<float>(nv.x()),
                                              static_cast<float>(nv.y()),
                                              static_cast<float>(nv.z()));
  const Eigen::Vector3d alb = albedoAt(prim.material, prim.toLocal(p));
  out.albedo.at<cv::Vec3f>(y, x) = cv::Vec3f(static_cast<float>(alb[0]),
                                             static_cast<float>(alb[1]),
                                             static_cast<float>(alb[2]));
  out.objectId.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(prim.objectId);
  out.depth.at<float>(y, x) = static_cast<float>(hit.t);
  const Eigen::Vector3d origin = shadowOrigin(p, normal, hit.t);
  for (size_t k = 0; k < lights.size(); ++k) {
    double maxT = 0.0, falloff = 0.0;
    const Eigen::Vector3d toLight = towards(lights[k], rig, p, &maxT, &falloff);
    const double cosine = normal.dot(toLight);
    float value = 0.0f;
    if (cosine > 0.0 && !scenes.occluded(Ray{origin, toLight}, 0.0, maxT))
      value = static_cast<float>(lights[k].intensity * cosine * falloff);
    out.shading[k].at<float>(y, x) = value;
  }
  return true;
}

GeometryBuffers emptyBuffers(int width, int height, size_t lightCount) {
  GeometryBuffers out;
  out.normals = cv::Mat::zeros(height, width, CV_32FC3);
  out.albedo = cv::Mat::zeros(height, width, CV_32FC3);
  out.objectId = cv::Mat::zeros(height, width, CV_8U);
  out.depth = cv::Mat::zeros(height, width, CV_32F);
  for (size_t k = 0; k < lightCount; ++k)
    out.shading.push_back(cv::Mat::zeros(height, width, CV_32F));
  return out;
}

// Pixel rectangle that a box can cover; the whole image when a corner lies behind the camera.
cv::Rect screenRect(const Aabb& box, const PinholeCamera& camera) {
  const cv::Rect image(0, 0, camera.width(), camera.height());
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? box.hi.x() : box.lo.x(),
                                 (c & 2) ? box.hi.y() : box.lo.y(),
                                 (c & 4) ? box.hi.z() : box.lo.z());
    const auto px = camera.project(corner);
    if (!px) return image;
    x0 = std::min(x0, px->x()), x1 = std::max(x1, px->x());
    y0 = std::min(y0, px->y()), y1 = std::max(y1, px->y());
  }
  if (x1 < -2 || y1 < -2 || x0 > camera.width() + 2 || y0 > camera.height() + 2) return {};
  const cv::Rect r(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
                   static_cast<int>(std::ceil(x1 - x0)) + 3, static_cast<int>(std::ceil(y1 - y0)) + 3);
  return r & image;
}

// Pixels whose ray may meet one of the scene's primitives (their screen rectangles).
cv::Mat coverage(const Scene& scene, const PinholeCamera& camera, cv::Rect* bounds) {
  cv::Mat mask = cv::Mat::zeros(camera.height(), camera.width(), CV_8U);
  *bounds = cv::Rect();
  for (int i = 0; i < scene.size(); ++i) {
    const cv::Rect r = screenRect(scene.primitive(i).bounds(), camera);
    if (r.empty()) continue;
    mask(r).setTo(1);
    *bounds = bounds->empty() ? r : (*bounds | r);
  }
  return mask;
}

// A conservative test of whether a dynamic primitive can block the segment from a surface
// point to a light: the primitives' boxes projected through the light onto a plane facing
// it, rasterised into a grid. Points whose cell is empty cannot be shadowed by them.
class ShadowScreen {
 public:
  // A near light at `light`, or (orthographic) a distant light shining along -towardsScene.
  ShadowScreen(const Scene& scene, const Eigen::Vector3d& light,
               const Eigen::Vector3d& towardsScene, bool orthographic)
      : light_(light), a_(towardsScene.normalized()), orthographic_(orthographic) {
    e1_ = a_.unitOrthogonal();
    e2_ = a_.cross(e1_);
    std::vector<std::array<double, 4>> rects;
    for (int i = 0; i < scene.size() && !everywhere_; ++i) {
      const Aabb box = scene.primitive(i).bounds();
      std::array<double, 4> r{1e300, 1e300, -1e300, -1e300};
      for (int c = 0; c < 8 && !everywhere_; ++c) {
        const Eigen::Vector3d corner((c & 1) ? box.hi.x() : box.lo.x(),
                                     (c & 2) ? box.hi.y() : box.lo.y(),
                                     (c & 4) ? box.hi.z() : box.lo.z());
        double u = 0, v = 0;
        if (!project(corner, &u, &v)) everywhere_ = true;  // box reaches behind the light
        r = {std::min(r[0], u), std::min(r[1], v), std::max(r[2], u), std::max(r[3], v)};
      }
      rects.push_back(r);
      u0_ = std::min(u0_, r[0]), v0_ = std::min(v0_, r[1]);
      u1_ = std::max(u1_, r[2]), v1_ = std::max(v1_, r[3]);
    }
    if (everywhere_ || rects.empty()) return;
    cellU_ = std::max(1e-12, (u1_ - u0_) / kCells), cellV_ = std::max(1e-12, (v1_ - v0_) / kCells);
    grid_.assign(kCells * kCells, 0);
    for (const auto& r : rects) {
      // One cell of margin against rounding.
      const int i0 = std::max(0, cell(r[0], u0_, cellU_) - 1);
      const int i1 = std::min(kCells - 1, cell(r[2], u0_, cellU_) + 1);
      const int j0 = std::max(0, cell(r[1], v0_, cellV_) - 1);
      const int j1 = std::min(kCells - 1, cell(r[3], v0_, cellV_) + 1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) grid_[j * kCells + i] = 1;
    }
  }

  // False only when no dynamic primitive can lie between p and the light.
  bool mayBlock(const Eigen::Vector3d& p) const {
    if (everywhere_) return true;
    if (grid_.empty()) return false;
    double u = 0, v = 0;
    if (!project(p, &u, &v)) return true;
    const double mu = 2 * cellU_, mv = 2 * cellV_;
    if (u < u0_ - mu || u > u1_ + mu || v < v0_ - mv || v > v1_ + mv) return false;
    return grid_[cell(v, v0_, cellV_) * kCells + cell(u, u0_, cellU_)] != 0;
  }

 private:
  static constexpr int kCells = 256;
  bool project(const Eigen::Vector3d& p, double* u, double* v) const {
    const Eigen::Vector3d d = p - light_;
    if (orthographic_) {
      *u = d.dot(e1_);
      *v = d.dot(e2_);
      return true;
    }
    const double depth = d.dot(a_);
    if (depth <= 1e-6) return false;
    *u = d.dot(e1_) / depth;
    *v = d.dot(e2_) / depth;
    return true;
  }
  static int cell(double x, double origin, double size) {
    return std::clamp(static_cast<int>((x - origin) / size), 0, kCells - 1);
  }
  Eigen::Vector3d light_, a_, e1_, e2_;
  double u0_ = 1e300, v0_ = 1e300, u1_ = -1e300, v1_ = -1e300, cellU_ = 1, cellV_ = 1;
  std::vector<std::uint8_t> grid_;
  bool orthographic_ = false;
  bool everywhere_ = false;
};

Aabb sceneBounds(const Scene& scene) {
  Aabb box;
  for (int i = 0; i < scene.size(); ++i) box.extend(scene.primitive(i).bounds());
  return box;
}

}  // namespace

GeometryBuffers renderGeometry(const Scene& scene, const PinholeCamera& camera,
                               const LightRig& rig, Progress& progress) {
  const SceneSet scenes{&scene, nullptr};
  const std::vector<WorldLight> lights = toWorld(rig, camera, scenes);
  GeometryBuffers out = emptyBuffers(camera.width(), camera.height(), lights.size());
  progress.report(0.0, "casting rays");
  cv::parallel_for_(cv::Range(0, camera.height()), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y)
      for (int x = 0; x < camera.width(); ++x) castPixel(scenes, camera, rig, lights, x, y, 1e6, out);
  });
  progress.report(1.0, "casting rays");
  return out;
}

GeometryBuffers renderWithDynamic(const Scene& staticScene, const GeometryBuffers& staticBuffers,
                                  const Scene& dynamicScene, const PinholeCamera& camera,
                                  const LightRig& rig) {
  GeometryBuffers out;
  renderWithDynamic(staticScene, staticBuffers, dynamicScene, camera, rig, out);
  return out;
}

void renderWithDynamic(const Scene& staticScene, const GeometryBuffers& staticBuffers,
                       const Scene& dynamicScene, const PinholeCamera& camera,
                       const LightRig& rig, GeometryBuffers& out) {
  staticBuffers.normals.copyTo(out.normals);
  staticBuffers.albedo.copyTo(out.albedo);
  staticBuffers.objectId.copyTo(out.objectId);
  staticBuffers.depth.copyTo(out.depth);
  out.shading.resize(staticBuffers.shading.size());
  for (size_t k = 0; k < staticBuffers.shading.size(); ++k)
    staticBuffers.shading[k].copyTo(out.shading[k]);
  if (dynamicScene.size() == 0) return;

  const SceneSet both{&staticScene, &dynamicScene};
  const std::vector<WorldLight> lights = toWorld(rig, camera, both);
  cv::Rect region;
  const cv::Mat candidates = coverage(dynamicScene, camera, &region);
  cv::Mat replaced = cv::Mat::zeros(camera.height(), camera.width(), CV_8U);
  const SceneSet dynamicOnly{&dynamicScene, nullptr};

  // 1. Pixels where a dynamic primitive lies in front of the static surface.
  cv::parallel_for_(cv::Range(region.y, region.y + region.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const auto* candidate = candidates.ptr<std::uint8_t>(y);
      for (int x = region.x; x < region.x + region.width; ++x) {
        if (!candidate[x]) continue;
        const float staticDepth = staticBuffers.depth.at<float>(y, x);
        const double tMax = staticDepth > 0.0f ? staticDepth : 1e6;
        const Ray ray{camera.centre(), camera.rayDirection(x, y)};
        Hit hit;
        const Scene* which = nullptr;
        if (!dynamicOnly.intersect(ray, 1e-6, tMax, hit, &which)) continue;
        castPixel(both, camera, rig, lights, x, y, 1e6, out);
        replaced.at<std::uint8_t>(y, x) = 1;
      }
    }
  });

  // 2. Shadows that the dynamic primitives throw on static surfaces.
  const Aabb dynBox = sceneBounds(dynamicScene);
  std::vector<ShadowScreen> screens;
  for (const WorldLight& l : lights) {
    if (l.isNear) {
      screens.emplace_back(dynamicScene, l.position, dynBox.centre() - l.position, false);
    } else {
      screens.emplace_back(dynamicScene, dynBox.centre(), -l.direction, true);
    }
  }
  const Eigen::Matrix3d worldFromVigil = camera.vigilFromWorld().transpose();
  cv::parallel_for_(cv::Range(0, camera.height()), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      for (int x = 0; x < camera.width(); ++x) {
        const float depth = out.depth.at<float>(y, x);
        if (depth <= 0.0f || replaced.at<std::uint8_t>(y, x)) continue;
        const Eigen::Vector3d p = camera.centre() + depth * camera.rayDirection(x, y);
        const cv::Vec3f nv = out.normals.at<cv::Vec3f>(y, x);
        const Eigen::Vector3d normal = worldFromVigil * Eigen::Vector3d(nv[0], nv[1], nv[2]);
        const Eigen::Vector3d origin = shadowOrigin(p, normal, depth);
        for (size_t k = 0; k < lights.size(); ++k) {
          float& value = out.shading[k].at<float>(y, x);
          if (value <= 0.0f || !screens[k].mayBlock(p)) continue;
          double maxT = 0.0, falloff = 0.0;
          const Eigen::Vector3d toLight = towards(lights[k], rig, p, &maxT, &falloff);
          const Ray shadow{origin, toLight};
          if (!dynBox.intersect(shadow, toLight.cwiseInverse(), 0.0, maxT)) continue;
          if (dynamicScene.occluded(shadow, 0.0, maxT)) value = 0.0f;
        }
      }
    }
  });
}

namespace {

// Standard normal samples, generated once. A frame's noise is a window into this table at an
// offset drawn from its seed: reproducible, and far cheaper than drawing 3 values per pixel.
const std::vector<float>& gaussianTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(1 << 22);
    cv::RNG rng(0x5DEECE66Dull);
    cv::Mat view(1, static_cast<int>(t.size()), CV_32F, t.data());
    rng.fill(view, cv::RNG::NORMAL, 0.0, 1.0);
    return t;
  }();
  return table;
}

}  // namespace

cv::Mat composeFrame(const GeometryBuffers& buffers, const LightRig& rig,
                     const std::vector<bool>& lightsOn, const SensorModel& sensor,
                     std::uint64_t noiseSeed) {
  if (lightsOn.size() != buffers.shading.size())
    throw std::invalid_argument("composeFrame: one on/off flag per light is needed");
  const int rows = buffers.albedo.rows, cols = buffers.albedo.cols;
  std::vector<const cv::Mat*> on;
  for (size_t k = 0; k < lightsOn.size(); ++k)
    if (lightsOn[k]) on.push_back(&buffers.shading[k]);
  const std::vector<float>& table = gaussianTable();
  const size_t mask = table.size() - 1;
  cv::RNG pick(noiseSeed ^ 0x9E3779B97F4A7C15ull);
  const size_t offset = pick.next() & mask;
  // Each row starts at its own pseudo-random stride so that rows do not repeat the table.
  const auto sigma = static_cast<float>(sensor.noiseSigma);
  cv::Mat frame(rows, cols, CV_8UC3);
  for (int y = 0; y < rows; ++y) {
    const auto* albedo = buffers.albedo.ptr<cv::Vec3f>(y);
    auto* px = frame.ptr<cv::Vec3b>(y);
    size_t n = (offset + static_cast<size_t>(y) * 2654435761u) & mask;
    for (int x = 0; x < cols; ++x) {
      float irradiance = static_cast<float>(rig.ambient);
      for (const cv::Mat* s : on) irradiance += s->ptr<float>(y)[x];
      for (int c = 0; c < 3; ++c) {
        const float noise = sigma > 0.0f ? sigma * table[n] : 0.0f;
        n = (n + 1) & mask;
        px[x][c] = cv::saturate_cast<std::uint8_t>(255.0f * albedo[x][c] * irradiance + noise);
      }
    }
  }
  return frame;
}

}  // namespace vigil::sim
