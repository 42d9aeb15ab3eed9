#include "vigil/hw/sim/renderer.h"

#include <opencv2/core/utility.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vigil::sim {
namespace {

struct WorldLight {
  bool isNear = false;
  Eigen::Vector3d direction;  // world, towards the light (distant)
  Eigen::Vector3d position;   // world (near)
  double intensity = 0.0;
  double aimDistanceSq = 1.0;
};

std::vector<WorldLight> toWorld(const LightRig& rig, const PinholeCamera& camera) {
  std::vector<WorldLight> out;
  for (const auto& l : rig.lights) {
    WorldLight w;
    w.intensity = l.intensity;
    w.direction = camera.fromVigilDirection(l.direction).normalized();
    if (l.position) {
      w.isNear = true;
      w.position = camera.fromVigilPoint(*l.position);
    }
    out.push_back(w);
  }
  return out;
}

}  // namespace

GeometryBuffers renderGeometry(const Scene& scene, const PinholeCamera& camera,
                               const LightRig& rig, Progress& progress) {
  const int width = camera.width(), height = camera.height();
  GeometryBuffers out;
  out.normals = cv::Mat::zeros(height, width, CV_32FC3);
  out.albedo = cv::Mat::zeros(height, width, CV_32FC3);
  out.objectId = cv::Mat::zeros(height, width, CV_8U);
  out.depth = cv::Mat::zeros(height, width, CV_32F);
  for (size_t k = 0; k < rig.lights.size(); ++k)
    out.shading.push_back(cv::Mat::zeros(height, width, CV_32F));

  std::vector<WorldLight> lights = toWorld(rig, camera);
  const Eigen::Matrix3d vigilFromWorld = camera.vigilFromWorld();
  const Eigen::Vector3d eye = camera.centre();

  // A near light's falloff is 1 at its aim point: the first surface on the line from the
  // light along -direction (the light's direction is given at the aim point).
  for (size_t k = 0; k < lights.size(); ++k) {
    if (!lights[k].isNear) continue;
    Hit hit;
    const Ray aim{lights[k].position, -lights[k].direction};
    const double d = scene.intersect(aim, 1e-6, 1e6, hit) ? hit.t : 1.0;
    lights[k].aimDistanceSq = d * d;
  }

  progress.report(0.0, "casting rays");
  cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      auto* n = out.normals.ptr<cv::Vec3f>(y);
      auto* a = out.albedo.ptr<cv::Vec3f>(y);
      auto* id = out.objectId.ptr<std::uint8_t>(y);
      auto* dep = out.depth.ptr<float>(y);
      for (int x = 0; x < width; ++x) {
        const Ray ray{eye, camera.rayDirection(x, y)};
        Hit hit;
        if (!scene.intersect(ray, 1e-6, 1e6, hit)) continue;
        const Primitive& prim = scene.primitive(hit.primitive);
        Eigen::Vector3d normal = hit.normal;
        if (normal.dot(ray.direction) > 0.0) normal = -normal;  // seen from inside: flip
        const Eigen::Vector3d p = ray.origin + hit.t * ray.direction;
        const Eigen::Vector3d nv = vigilFromWorld * normal;
        n[x] = cv::Vec3f(static_cast<float>(nv.x()), static_cast<float>(nv.y()),
                         static_cast<float>(nv.z()));
        const Eigen::Vector3d alb = albedoAt(prim.material, prim.toLocal(p));
        a[x] = cv::Vec3f(static_cast<float>(alb[0]), static_cast<float>(alb[1]),
                         static_cast<float>(alb[2]));
        id[x] = static_cast<std::uint8_t>(prim.objectId);
        dep[x] = static_cast<float>(hit.t);
        // Offset the shadow ray's origin off the surface, proportional to the distance, so
        // that a surface does not shadow itself through rounding.
        const Eigen::Vector3d origin = p + normal * (1e-5 + 1e-6 * hit.t);
        for (size_t k = 0; k < lights.size(); ++k) {
          const WorldLight& l = lights[k];
          Eigen::Vector3d toLight = l.direction;
          double maxT = 1e6, falloff = 1.0;
          if (l.isNear) {
            toLight = l.position - p;
            const double d2 = toLight.squaredNorm();
            maxT = std::sqrt(d2);
            toLight /= maxT;
            falloff = l.aimDistanceSq / d2;
            if (rig.beamSigmaDeg > 0.0) {
              const double offAxis = std::acos(std::clamp(toLight.dot(l.direction), -1.0, 1.0));
              const double s = offAxis / (rig.beamSigmaDeg * M_PI / 180.0);
              falloff *= std::exp(-0.5 * s * s);
            }
          }
          const double cosine = normal.dot(toLight);
          if (cosine <= 0.0) continue;
          if (scene.occluded(Ray{origin, toLight}, 0.0, maxT)) continue;
          out.shading[k].ptr<float>(y)[x] = static_cast<float>(l.intensity * cosine * falloff);
        }
      }
    }
  });
  progress.report(1.0, "casting rays");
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
