#include "vigil/hw/sim/depth_bench.h"

#include <cmath>
#include <random>

#include "vigil/core/error.h"
#include "vigil/hw/sim/kinect_model.h"
#include "vigil/hw/sim/sim_scene.h"

namespace vigil::sim {
namespace {

// A world plane (unit normal nWorld, through pointWorld) in the camera's Vigil frame, its
// normal turned towards the camera.
TruePlane truePlane(const std::string& name, const PinholeCamera& cam, const Eigen::Vector3d& nWorld,
                    const Eigen::Vector3d& pointWorld) {
  TruePlane t;
  t.name = name;
  t.normal = cam.toVigilDirection(nWorld).normalized();
  t.d = -t.normal.dot(cam.toVigilPoint(pointWorld));
  if (t.d < 0) t.normal = -t.normal, t.d = -t.d;
  return t;
}

DepthCase stationCase(std::uint32_t seed) {
  SceneOptions o;
  o.kind = SceneKind::Station;
  o.seed = seed;
  o.width = 640, o.height = 480;
  o.timeSeconds = 3.0 * (seed % 7);  // people somewhere along their walk
  SimScene s = buildScene(o);
  mountForDepth(s);
  KinectModel model;
  const PinholeCamera depthCam = depthCameraOf(s.camera, model);
  DepthCase c;
  c.scene = "station";
  c.seed = seed;
  c.depthMm = kinectReading(trueDepth(s.scene, &s.walkers, depthCam), model, seed);
  c.depthIntrinsics = depthCam.intrinsics();
  // The platform top at world Z = 1.1 m, the back wall's face at X = 6.0 m (sim_scene.cpp).
  c.planes.push_back(truePlane("platform", depthCam, Eigen::Vector3d::UnitZ(), {0, 0, 1.1}));
  c.planes.push_back(truePlane("back wall", depthCam, Eigen::Vector3d::UnitX(), {6.0, 0, 0}));
  c.colourIntrinsics = s.camera.intrinsics();
  c.vps = s.vps;
  c.colourFromDepth = Eigen::Translation3d(model.baseline);
  c.colourCameraHeight = s.camera.centre().z() - 1.1;
  return c;
}

template <class P>
void addSolid(Scene& scene, std::unique_ptr<P> prim, int id) {
  prim->objectId = id;
  prim->material = Material::plain(0.6, 0.6, 0.6);
  scene.add(std::move(prim));
}

DepthCase cornerCase(std::uint32_t seed) {
  std::mt19937 rng(seed * 7919u + 3u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // World: Z up, the walls' faces X = 0 and Y = 0, the floor Z = 0.
  Scene scene;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  addSolid(scene, makeBox({2.5, 2.5, -0.05}, I, {2.6, 2.6, 0.05}), 1);
  addSolid(scene, makeBox({-0.05, 2.5, 1.5}, I, {0.05, 2.6, 1.6}), 2);
  addSolid(scene, makeBox({2.5, -0.05, 1.5}, I, {2.6, 0.05, 1.6}), 3);
  const double yaw = (10.0 + 60.0 * u(rng)) * M_PI / 180.0;
  const Eigen::Vector3d half(0.2 + 0.1 * u(rng), 0.15 + 0.1 * u(rng), 0.15 + 0.1 * u(rng));
  const Eigen::Vector3d centre(0.7 + 0.4 * u(rng), 0.7 + 0.4 * u(rng), half.z());
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  addSolid(scene, makeBox(centre, turn, half), 4);
  scene.build();
  const Eigen::Vector3d eye(2.6 + 0.4 * u(rng), 2.4 + 0.4 * u(rng), 1.4 + 0.3 * u(rng));
  const PinholeCamera cam = PinholeCamera::lookAt(Intrinsics::centred(640, 480, 525.0), eye,
                                                  {0.5 + 0.3 * u(rng), 0.5 + 0.3 * u(rng), 0.3},
                                                  Eigen::Vector3d::UnitZ(), 4.0 * u(rng) - 2.0);
  KinectModel model;
  model.sigmaAtOneMetre = 0, model.disparityStep = 0, model.constantSigma = 0.005;
  model.rangeStart = 7.0, model.rangeEnd = 7.5;
  model.baseline = Eigen::Vector3d::Zero();
  DepthCase c;
  c.scene = "corner";
  c.seed = seed;
  c.depthMm = kinectReading(trueDepth(scene, nullptr, cam), model, seed);
  c.depthIntrinsics = cam.intrinsics();
  c.planes.push_back(truePlane("floor", cam, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()));
  c.planes.push_back(truePlane("wall x", cam, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero()));
  c.planes.push_back(truePlane("wall y", cam, Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero()));
  c.planes.push_back(truePlane("box top", cam, Eigen::Vector3d::UnitZ(), centre + Eigen::Vector3d(0, 0, half.z())));
  for (int axis = 0; axis < 2; ++axis)
    for (int side : {-1, 1}) {
      const Eigen::Vector3d n = side * turn.col(axis);
      c.planes.push_back(truePlane("box side", cam, n, centre + half[axis] * n));
    }
  c.colourIntrinsics = cam.intrinsics();
  for (int axis = 0; axis < 3; ++axis)
    c.vps.push_back(VanishingPoint::fromHomogeneous(cam.vanishingPoint(Eigen::Vector3d::Unit(axis)),
                                                    axis == 2 ? VpLabel::Vertical : VpLabel::Horizontal));
  c.colourCameraHeight = eye.z();
  return c;
}

}  // namespace

DepthCase makeDepthCase(const std::string& scene, std::uint32_t seed) {
  if (scene == "station") return stationCase(seed);
  if (scene == "corner") return cornerCase(seed);
  throw InputError("unknown depth scene \"" + scene + "\" (known: station, corner)");
}

std::vector<Eigen::Vector3f> depthCasePoints(const DepthCase& c) {
  std::vector<Eigen::Vector3f> out;
  const Intrinsics& k = c.depthIntrinsics;
  for (int v = 0; v < c.depthMm.rows; ++v)
    for (int u = 0; u < c.depthMm.cols; ++u) {
      const std::uint16_t mm = c.depthMm.at<std::uint16_t>(v, u);
      if (mm == 0) continue;
      const double z = mm / 1000.0;
      out.emplace_back(static_cast<float>((u - k.cx) * z / k.fx), static_cast<float>(-(v - k.cy) * z / k.fy),
                       static_cast<float>(-z));
    }
  return out;
}

std::vector<PlaneMatch> matchPlanes(const DepthCase& c, const std::vector<planes::Plane>& found) {
  std::vector<PlaneMatch> out;
  for (const planes::Plane& p : found) {
    const Eigen::Vector3d n(p.a, p.b, p.c);
    PlaneMatch best;
    double score = 1e9;
    for (std::size_t t = 0; t < c.planes.size(); ++t) {
      const double dot = n.dot(c.planes[t].normal);
      const double angle = std::acos(std::min(1.0, std::abs(dot))) * 180.0 / M_PI;
      const double offset = std::abs((dot < 0 ? -p.d : p.d) - c.planes[t].d);
      if (angle > 10.0 || offset > 0.15) continue;
      if (angle / 10.0 + offset / 0.15 < score)
        score = angle / 10.0 + offset / 0.15, best = {static_cast<int>(t), angle, offset};
    }
    out.push_back(best);
  }
  return out;
}

}  // namespace vigil::sim
