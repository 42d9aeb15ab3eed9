#include "vigil/hw/sim/renderer.h"

#include <opencv2/core/utility.hpp>
#include <algorithm>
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

// Pixel rectangle that the scene's bounds can cover; the whole image when a corner lies
// behind the camera.
cv::Rect screenBounds(const Scene& scene, const PinholeCamera& camera) {
  const cv::Rect image(0, 0, camera.width(), camera.height());
  if (scene.size() == 0) return {};
  Aabb box;
  for (int i = 0; i < scene.size(); ++i) box.extend(scene.primitive(i).bounds());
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
  const cv::Rect r(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
                   static_cast<int>(std::ceil(x1 - x0)) + 3, static_cast<int>(std::ceil(y1 - y0)) + 3);
  return r & image;
}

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
  out.normals = staticBuffers.normals.clone();
  out.albedo = staticBuffers.albedo.clone();
  out.objectId = staticBuffers.objectId.clone();
  out.depth = staticBuffers.depth.clone();
  for (const cv::Mat& s : staticBuffers.shading) out.shading.push_back(s.clone());
  if (dynamicScene.size() == 0) return out;

  const SceneSet both{&staticScene, &dynamicScene};
  const std::vector<WorldLight> lights = toWorld(rig, camera, both);
  const cv::Rect region = screenBounds(dynamicScene, camera);
  cv::Mat replaced = cv::Mat::zeros(camera.height(), camera.width(), CV_8U);
  const SceneSet dynamicOnly{&dynamicScene, nullptr};

  // 1. Pixels where a dynamic primitive lies in front of the static surface.
  cv::parallel_for_(cv::Range(region.y, region.y + region.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      for (int x = region.x; x < region.x + region.width; ++x) {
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
          if (value <= 0.0f) continue;
          double maxT = 0.0, falloff = 0.0;
          const Eigen::Vector3d toLight = towards(lights[k], rig, p, &maxT, &falloff);
          const Ray shadow{origin, toLight};
          if (!dynBox.intersect(shadow, toLight.cwiseInverse(), 0.0, maxT)) continue;
          if (dynamicScene.occluded(shadow, 0.0, maxT)) value = 0.0f;
        }
      }
    }
  });
  return out;
}

cv::Mat composeFrame(const GeometryBuffers& buffers, const LightRig& rig,
                     const std::vector<bool>& lightsOn, const SensorModel& sensor,
                     std::uint64_t noiseSeed) {
  if (lightsOn.size() != buffers.shading.size())
    throw std::invalid_argument("composeFrame: one on/off flag per light is needed");
  cv::Mat irradiance(buffers.albedo.size(), CV_32F, cv::Scalar(rig.ambient));
  for (size_t k = 0; k < lightsOn.size(); ++k)
    if (lightsOn[k]) irradiance += buffers.shading[k];
  cv::Mat irr3;
  cv::merge(std::vector<cv::Mat>{irradiance, irradiance, irradiance}, irr3);
  cv::Mat radiance = buffers.albedo.mul(irr3, 255.0);
  if (sensor.noiseSigma > 0.0) {
    cv::Mat noise(radiance.size(), CV_32FC3);
    cv::RNG rng(noiseSeed ^ 0x5DEECE66Dull);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, sensor.noiseSigma);
    radiance += noise;
  }
  cv::Mat frame;
  radiance.convertTo(frame, CV_8UC3);  // rounds to nearest and saturates to [0, 255]
  return frame;
}

}  // namespace vigil::sim
