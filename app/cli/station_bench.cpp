#include "station_bench.h"

#include "vigil/calib/item_distance.h"
#include "vigil/hw/station/rig.h"
#include "vigil/hw/station/simulated_station.h"

namespace vigil::cli {

sim::KinectModel stationDepthModel() {
  sim::KinectModel model;
  model.rangeStart = 20.0;
  model.rangeEnd = 20.0;
  return model;
}

std::optional<StationBenchCase> stationBenchCase(std::uint32_t seed, int width, int height) {
  StationBenchCase c;
  sim::SceneOptions o;
  o.seed = seed;
  o.width = width;
  o.height = height;
  c.set = sim::renderSet(o);
  const sim::ItemTruth& truth = c.set.sim.items.front();  // the held item
  const cv::Rect box = sim::visibleBox(c.set.buffers.objectId, truth.objectId);
  if (box.width < 4 || box.height < 8) return std::nullopt;
  c.camera.name = "eval";
  c.camera.source.kind = hw::SourceKind::Sim;
  c.camera.source.sim.seed = seed;
  c.camera.source.sim.width = width;
  c.camera.source.sim.height = height;
  c.camera.lights.kind = hw::LightsKind::Sim;
  hw::commissionSimulatedCamera(c.camera);
  c.roi = operatorRectangle(box, c.set.ambient.size());
  c.label = truth.label;
  c.trueDistance = -truth.centre.z();
  c.observable = std::abs(c.set.sim.options.angleDeg.value_or(truth.angleDeg)) <= 45.0;
  // The depth sensor's reading of the same moment (people where the colour frames have them).
  const sim::KinectModel model = stationDepthModel();
  const PinholeCamera depthCamera = sim::depthCameraOf(c.set.sim.camera, model);
  c.depth.depthMm = sim::kinectReading(sim::trueDepth(c.set.sim.scene, &c.set.sim.walkers, depthCamera), model,
                                       seed * 7919ull + 3);
  const Intrinsics k = model.intrinsics();
  c.depth.fx = k.fx, c.depth.fy = k.fy, c.depth.cx = k.cx, c.depth.cy = k.cy;
  c.depth.colourFromDepth = Eigen::Translation3d(model.baseline);
  return c;
}

bool isStationGeometry(const std::string& name) {
  return name == "truth" || name == "commissioned" || name == "floor" || name == "depth";
}

bool stationGeometry(const StationBenchCase& c, const std::string& geometry, LightCapture* capture,
                     RegionAnalysisOptions* options) {
  RegionAnalysisOptions o;
  o.photometric = PhotometricOptions::policy();
  if (geometry == "truth") {
    const Intrinsics k = c.set.sim.camera.intrinsics();
    o.photometric.focalPx = k.fx;
    o.photometric.principalPoint = cv::Point2d(k.cx, k.cy);
    o.photometric.nearDistance = c.trueDistance;
    *capture = {c.set.lit, c.set.ambient, c.set.sim.rig.lights};
    *options = o;
    return true;
  }
  LightCapture commissioned{c.set.lit, c.set.ambient, hw::lightSourcesOf(c.camera)};
  if (!c.camera.calibration) {
    if (geometry != "commissioned") return false;
    // Uncalibrated: distant lights, as the workstation does.
    for (LightSource& l : commissioned.lights) l = LightSource::distant(l.direction, l.intensity);
    o.geometry = GeometrySource::Uncalibrated;
    *capture = commissioned;
    *options = o;
    return true;
  }
  const hw::CameraCalibration cal = c.camera.calibration->scaledTo(c.set.ambient.cols, c.set.ambient.rows);
  o.photometric.focalPx = cal.focalPx;
  o.photometric.principalPoint = cv::Point2d(cal.cx, cal.cy);
  o.photometric.nearDistance = c.camera.aimDistanceM;
  o.geometry = GeometrySource::LightsAim;
  // The floor under the holder's feet.
  std::optional<double> floor;
  const auto foot = c.set.sim.camera.project(c.set.sim.people.front().foot);
  if (foot && cal.heightM)
    floor = floorDepth({cal.focalPx, cal.cx, cal.cy, cal.upCv(), *cal.heightM}, foot->x(), foot->y());
  if (geometry == "floor" || geometry == "depth") {
    if (floor) {
      o.photometric.nearDistance = *floor;
      o.geometry = GeometrySource::Floor;
    } else if (geometry == "floor") {
      return false;
    }
  }
  if (geometry == "depth") o.depth = &c.depth;  // the floor (or the aim) when it is refused
  o.metresPerPixel = o.photometric.nearDistance / cal.focalPx;
  *capture = commissioned;
  *options = o;
  return true;
}

}  // namespace vigil::cli
