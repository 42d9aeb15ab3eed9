#include "vigil/hw/station/simulated_station.h"

#include <cmath>
#include <memory>

#include "vigil/calib/vp_calibration.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/vp/vp_detector.h"

namespace vigil::hw {
namespace {

std::string platformName(int k) {
  return k == 1 ? "simulated station" : "simulated station (platform " + std::to_string(k) + ")";
}

}  // namespace

void commissionSimulatedCamera(CameraConfig& camera, bool calibrate) {
  checkInput(camera.source.kind == SourceKind::Sim, "only a simulated camera can be commissioned from its scene");
  sim::SceneOptions o;
  o.kind = sim::sceneKindFromString(camera.source.sim.scene);
  o.seed = camera.source.sim.seed;
  // The VP check uses a still from the camera's full-resolution main stream, twice the live
  // stream's size (as an IP camera's main stream and sub-stream): a VP's direction is found
  // twice as precisely, which the focal length needs. The calibration keeps that size and is
  // scaled to the live frames.
  o.width = 2 * camera.source.sim.width;
  o.height = 2 * camera.source.sim.height;
  o.lightCount = std::max(2, camera.lightCount());
  // The picture only when the VPs are to be found in it.
  sim::RenderedSet rendered;
  sim::SimScene built;
  std::unique_ptr<SimStation> mounted;  // a camera hung for its depth sensor
  if (camera.source.sim.depthMount) {
    SimStationOptions so;
    so.scene = o;
    so.depthMount = true;
    mounted = std::make_unique<SimStation>(so);
    if (calibrate) rendered.ambient = mounted->render(mounted->start(), mounted->frameSeed(0));
  } else if (calibrate) {
    rendered = sim::renderSet(o);
  } else {
    built = sim::buildScene(o);
  }
  const sim::SimScene& world = mounted ? mounted->world() : calibrate ? rendered.sim : built;
  // The lights as mounted, measured with a tape.
  camera.placements.clear();
  for (const LightSource& light : world.rig.lights) {
    LightPlacement p;
    p.aim = world.rig.aim;
    p.distant = !light.isNear();
    p.position = light.position.value_or(p.aim + light.direction * 10.0);
    p.intensity = light.intensity;
    camera.placements.push_back(p);
  }
  camera.aimDistanceM = std::max(0.0, -world.rig.aim.z());
  camera.calibration.reset();
  if (!calibrate) return;
  // The technician's VP check on the camera's own picture: detect, accept the best
  // orthogonal pair.
  const cv::Mat& picture = rendered.ambient;
  const VpResult found = detectVanishingPoints(picture);
  std::vector<VanishingPoint> used;
  VpCalibration k;
  try {
    k = calibrateFromDetectedVps(found.vps, picture.cols, picture.rows, &used);
  } catch (const InputError&) {
    return;  // no orthogonal pair: the camera stays uncalibrated, and says so
  }
  CameraCalibration c;
  c.acceptedVps = used;
  c.focalPx = k.focal;
  c.cx = k.cx;
  c.cy = k.cy;
  c.rotation = stationPose(k, used).cvFromWorld;
  c.width = picture.cols;
  c.height = picture.rows;
  if (const auto floor = sim::floorLevel(o.kind))
    c.heightM = std::round((world.camera.centre().z() - *floor) * 100.0) / 100.0;
  c.acceptedBy = "simulated commissioning";
  camera.calibration = c;
}

StationConfig simulatedStation(const SimulatedStationRequest& r) {
  checkInput(r.cameras >= 1 && r.cameras <= 16, "a simulated station has 1 to 16 cameras");
  sim::sceneKindFromString(r.scene);  // names the known scenes when it is not one
  StationConfig config;
  config.name = "simulated station";
  for (int k = 1; k <= r.cameras; ++k) {
    CameraConfig c;
    c.name = platformName(k);
    c.source.kind = SourceKind::Sim;
    c.source.sim.scene = r.scene;
    c.source.sim.seed = r.seed + static_cast<std::uint32_t>(k - 1);  // wraps: still a seed
    c.source.sim.width = r.width;
    c.source.sim.height = r.height;
    c.source.fps = r.fps;
    c.lights.kind = LightsKind::Sim;
    commissionSimulatedCamera(c, r.calibrate);
    config.cameras.push_back(std::move(c));
  }
  return config;
}

}  // namespace vigil::hw
