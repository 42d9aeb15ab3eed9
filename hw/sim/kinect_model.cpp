#include "vigil/hw/sim/kinect_model.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "vigil/core/error.h"
#include "vigil/hw/sim/renderer.h"
#include "sim_builders.h"

namespace vigil::sim {

void KinectModel::check() const {
  checkInput(width >= 16 && height >= 16 && width <= 4096 && height <= 4096,
             "the depth camera's size must lie between 16 and 4096 pixels a side");
  checkInput(std::isfinite(focal) && focal >= 0.2 * width && focal <= 20.0 * width,
             "the depth camera's focal length must lie in [0.2, 20] × its width");
  checkInput(std::isfinite(sigmaAtOneMetre) && sigmaAtOneMetre >= 0 && sigmaAtOneMetre <= 0.1,
             "the depth noise at 1 m must lie in [0, 0.1] m");
  checkInput(std::isfinite(constantSigma) && constantSigma >= 0 && constantSigma <= 0.1,
             "the constant depth noise must lie in [0, 0.1] m");
  checkInput(std::isfinite(disparityStep) && disparityStep >= 0 && disparityStep <= 0.1,
             "the quantisation step at 1 m must lie in [0, 0.1] m");
  checkInput(std::isfinite(minRange) && std::isfinite(rangeStart) && std::isfinite(rangeEnd) && minRange >= 0 &&
                 minRange < rangeStart && rangeStart <= rangeEnd && rangeEnd <= 65.0,
             "the depth ranges need 0 <= minimum < fade start <= fade end <= 65 m");
  checkInput(std::isfinite(edgeJump) && edgeJump > 0, "the depth edge jump must be positive");
  checkInput(baseline.allFinite() && baseline.norm() <= 1.0, "the depth camera's baseline must be under 1 m");
}

Intrinsics KinectModel::intrinsics() const {
  return Intrinsics::centred(width, height, focal * width / 640.0);
}

PinholeCamera depthCameraOf(const PinholeCamera& colour, const KinectModel& model) {
  const Eigen::Vector3d centre = colour.fromVigilPoint(model.baseline);
  return PinholeCamera(model.intrinsics(), colour.cvFromWorld(), centre);
}

cv::Mat trueDepth(const Scene& scene, const Scene* dynamic, const PinholeCamera& camera) {
  const LightRig none;
  GeometryBuffers buffers = renderGeometry(scene, camera, none);
  if (dynamic && dynamic->size() > 0) buffers = renderWithDynamic(scene, buffers, *dynamic, camera, none);
  return depthAlongAxis(buffers.depth, camera);
}

cv::Mat depthAlongAxis(const cv::Mat& rayDistance, const PinholeCamera& camera) {
  cv::Mat z(rayDistance.size(), CV_32F);
  const Eigen::Vector3d axis = camera.cvFromWorld().row(2).transpose();
  for (int v = 0; v < z.rows; ++v)
    for (int u = 0; u < z.cols; ++u)
      z.at<float>(v, u) = static_cast<float>(rayDistance.at<float>(v, u) * camera.rayDirection(u, v).dot(axis));
  return z;
}

void mountForDepth(SimScene& s) {
  checkInput(s.options.kind == SceneKind::Station, "only the station has a depth-equipped camera mount");
  // The station's platform top is at world Z = 1.1 m and its back wall's face at X = 6.0 m
  // (sim_scene.cpp); Y runs along the track.
  constexpr double kPlatformTop = 1.1;
  std::mt19937 rng(s.options.seed * 2654435761u + 17u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d eye(4.0 + 0.4 * u(rng), -2.0 + 0.5 * u(rng), kPlatformTop + 2.5 + 0.4 * u(rng));
  const Eigen::Vector3d target(eye.x() + 0.6 + 0.4 * u(rng), eye.y() + 3.0, kPlatformTop + 0.2 + 0.3 * u(rng));
  const PinholeCamera old = s.camera;
  s.camera = PinholeCamera::lookAt(old.intrinsics(), eye, target, Eigen::Vector3d::UnitZ(), 2.0 * u(rng) - 1.0);
  for (ItemTruth& item : s.items) {
    item.centre = s.camera.toVigilPoint(old.fromVigilPoint(item.centre));
    item.axis = s.camera.toVigilDirection(old.fromVigilDirection(item.axis));
  }
  s.vps.clear();
  addWorldAxisVps(s, VpLabel::Tracks);
}

cv::Mat kinectReading(const cv::Mat& trueZ, const KinectModel& model, std::uint64_t seed) {
  model.check();
  checkInput(trueZ.type() == CV_32F && !trueZ.empty(), "a true depth map is a float image");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  cv::Mat out(trueZ.size(), CV_16U, cv::Scalar(0));
  auto at = [&](int v, int u) { return trueZ.at<float>(std::clamp(v, 0, trueZ.rows - 1), std::clamp(u, 0, trueZ.cols - 1)); };
  for (int v = 0; v < trueZ.rows; ++v)
    for (int u = 0; u < trueZ.cols; ++u) {
      const double z = trueZ.at<float>(v, u);
      // Draw every pixel's numbers, used or not, so the noise does not shift with the holes.
      const double n = gauss(rng), fade = uniform(rng);
      if (!(z > model.minRange)) continue;
      if (z > model.rangeStart + (model.rangeEnd - model.rangeStart) * fade) continue;
      // A depth edge within a pixel: the projector's pattern is shadowed or smeared there.
      const double jump = model.edgeJump * z * z;
      bool edge = false;
      for (int dv = -1; dv <= 1 && !edge; ++dv)
        for (int du = -1; du <= 1 && !edge; ++du) {
          const double w = at(v + dv, u + du);
          edge = !(w > 0) || std::abs(w - z) > jump;
        }
      if (edge) continue;
      const double sigma = std::hypot(model.sigmaAtOneMetre * z * z, model.constantSigma);
      double reading = z + sigma * n;
      if (model.disparityStep > 0) {
        // Disparity ∝ 1/z is quantised: z steps of disparityStep · z².
        const double q = 1.0 / model.disparityStep;
        reading = 1.0 / (std::round(q / reading) / q);
      }
      const double mm = std::round(reading * 1000.0);
      if (mm >= 1.0 && mm <= 65535.0) out.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(mm);
    }
  return out;
}

}  // namespace vigil::sim
