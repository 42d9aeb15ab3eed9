#pragma once
// The simulated station's ray caster: one primary ray per pixel centre, exact hits,
// Lambertian shading, cast shadows by shadow rays, then sensor noise, 8-bit quantisation and
// saturation.
//
// Image model, per colour channel c (BGR) and pixel:
//   radiance_c = albedo_c · (ambient + Σ_{k on} E_k · max(0, L_k·N) · visible_k · falloff_k)
//   value_c    = clamp(round(255 · radiance_c + n), 0, 255),   n ~ N(0, σ²)
// with L_k the unit vector from the surface to light k, falloff_k = 1 for a distant light
// and (d_aim / d)² · beam(θ) for a near light at distance d (d_aim: its distance to the aim
// point, θ: the angle between the aim axis and the ray from the light to the surface).

#include <opencv2/core.hpp>
#include <cstdint>
#include <vector>

#include "vigil/core/light.h"
#include "vigil/core/progress.h"
#include "vigil/geometry/pinhole_camera.h"
#include "vigil/hw/sim/scene.h"

namespace vigil::sim {

struct LightRig {
  std::vector<LightSource> lights;  // Vigil camera frame
  double ambient = 0.2;             // ambient irradiance (fraction of full scale)
  // Near lights only: a spotlight's beam, a Gaussian in the angle off the aim axis with this
  // standard deviation (degrees); 0 = no beam shaping.
  double beamSigmaDeg = 0.0;
  // The point the rig's lights are aimed at (Vigil camera frame, m), as mounted.
  Eigen::Vector3d aim = Eigen::Vector3d(0, 0, -3);
};

struct SensorModel {
  double noiseSigma = 2.0;  // grey levels
};

// What the camera sees before lighting is chosen: everything needed to compose any frame.
struct GeometryBuffers {
  cv::Mat normals;   // CV_32FC3 (x, y, z) Vigil camera frame, unit on surfaces, 0 elsewhere
  cv::Mat albedo;    // CV_32FC3 BGR in [0, 1]
  cv::Mat objectId;  // CV_8U ground-truth ids (0 = no surface)
  cv::Mat depth;     // CV_32F distance along the ray (m), 0 where no surface
  std::vector<cv::Mat> shading;  // per light, CV_32F E·max(0, L·N)·visible·falloff
};

// Casts the scene. Rows run in parallel; the result does not depend on the thread count.
GeometryBuffers renderGeometry(const Scene& scene, const PinholeCamera& camera,
                               const LightRig& rig, Progress& progress = Progress::none());

// The same buffers as renderGeometry on the union of staticScene and dynamicScene, reusing
// staticBuffers = renderGeometry(staticScene, camera, rig): only the pixels the dynamic
// primitives cover are cast again, and the shadows they throw are added. This is how the
// live stream moves people at 15 fps without re-rendering the station.
GeometryBuffers renderWithDynamic(const Scene& staticScene, const GeometryBuffers& staticBuffers,
                                  const Scene& dynamicScene, const PinholeCamera& camera,
                                  const LightRig& rig);
// The same into `out`, reusing its memory from the previous frame (fresh 10 MB buffers per
// frame cost more in page faults than the casting itself).
void renderWithDynamic(const Scene& staticScene, const GeometryBuffers& staticBuffers,
                       const Scene& dynamicScene, const PinholeCamera& camera,
                       const LightRig& rig, GeometryBuffers& out);

// One 8-bit BGR frame with the given lights on. noiseSeed makes the noise reproducible.
cv::Mat composeFrame(const GeometryBuffers& buffers, const LightRig& rig,
                     const std::vector<bool>& lightsOn, const SensorModel& sensor,
                     std::uint64_t noiseSeed);

}  // namespace vigil::sim
