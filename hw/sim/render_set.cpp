#include "vigil/hw/sim/render_set.h"

#include <opencv2/imgproc.hpp>

#include "vigil/core/output_folder.h"

namespace vigil::sim {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json mat3(const Eigen::Matrix3d& m) {
  return {{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}};
}

nlohmann::json rect(const cv::Rect& r) {
  if (r.empty()) return nullptr;
  return {r.x, r.y, r.width, r.height};
}

}  // namespace

std::uint64_t frameNoiseSeed(std::uint32_t seed, int index) {
  return (static_cast<std::uint64_t>(seed) << 8) + static_cast<std::uint64_t>(index) + 1;
}

cv::Rect visibleBox(const cv::Mat& objectIds, int id) {
  cv::Mat mask = objectIds == id;
  if (cv::countNonZero(mask) == 0) return {};
  return cv::boundingRect(mask);
}

nlohmann::json truthJson(const SimScene& sim, const GeometryBuffers& buffers) {
  using nlohmann::json;
  const SceneOptions& o = sim.options;
  json t;
  t["scene"] = toString(o.kind);
  t["seed"] = o.seed;
  t["width"] = sim.camera.width();
  t["height"] = sim.camera.height();
  t["K"] = mat3(sim.camera.intrinsics().K());
  t["camera"] = {{"cv_from_world", mat3(sim.camera.cvFromWorld())},
                 {"centre", vec(sim.camera.centre())},
                 {"frames", "world: scene frame (m); cv: x right, y down, z forward; "
                            "normals and lights: x right, y up, z towards the camera"}};
  t["ambient"] = sim.rig.ambient;
  t["noise_sigma"] = sim.sensor.noiseSigma;
  t["time"] = o.timeSeconds;
  json lights = json::array();
  for (const auto& l : sim.rig.lights) {
    lights.push_back({{"direction", vec(l.direction)},
                      {"position", l.position ? vec(*l.position) : json(nullptr)},
                      {"intensity", l.intensity}});
  }
  t["lights"] = lights;
  json items = json::array();
  for (const ItemTruth& item : sim.items) {
    items.push_back({{"id", item.objectId}, {"label", item.label}, {"angle", item.angleDeg},
                     {"roi", rect(visibleBox(buffers.objectId, item.objectId))},
                     {"centre", vec(item.centre)}, {"axis", vec(item.axis)}});
  }
  t["items"] = items;
  // The held item (knife, umbrella, station); the board has several shapes and no holder.
  const bool held = o.kind != SceneKind::Board && !sim.items.empty();
  t["roi"] = held ? items[0]["roi"] : json(nullptr);
  t["label"] = held ? json(sim.items[0].label) : json(nullptr);
  t["angle"] = sim.items.empty() ? 0.0 : sim.items[0].angleDeg;
  json vps = json::array();
  for (const VanishingPoint& vp : sim.vps)
    vps.push_back({{"x", vp.x}, {"y", vp.y}, {"w", vp.w}, {"label", toString(vp.label)}});
  t["vps"] = vps;
  json objects = json::array();
  for (const ObjectInfo& obj : sim.scene.objects())
    objects.push_back({{"id", obj.id}, {"name", obj.name}});
  t["objects"] = objects;
  json people = json::array();
  for (const PersonTruth& p : sim.people) {
    const auto px = sim.camera.project(p.foot);
    people.push_back({{"id", p.objectId}, {"foot", vec(p.foot)}, {"walking", p.walking},
                      {"on_band", p.onBand},
                      {"foot_pixel", px ? json{px->x(), px->y()} : json(nullptr)}});
  }
  t["people"] = people;
  if (!sim.bandOutline.empty()) {
    json band = json::array();
    for (const auto& p : sim.bandOutline) band.push_back(vec(p));
    t["band_outline"] = band;
  }
  return t;
}

RenderedSet renderSet(const SceneOptions& options, Progress& progress) {
  RenderedSet set;
  set.sim = buildScene(options);
  set.buffers = renderGeometry(set.sim.scene, set.sim.camera, set.sim.rig, progress);
  if (set.sim.walkers.size() > 0)
    set.buffers = renderWithDynamic(set.sim.scene, set.buffers, set.sim.walkers, set.sim.camera,
                                    set.sim.rig);
  const size_t n = set.sim.rig.lights.size();
  std::vector<bool> on(n, false);
  set.ambient = composeFrame(set.buffers, set.sim.rig, on, set.sim.sensor,
                             frameNoiseSeed(options.seed, 0));
  for (size_t k = 0; k < n; ++k) {
    progress.checkCancelled();
    std::vector<bool> only(n, false);
    only[k] = true;
    set.lit.push_back(composeFrame(set.buffers, set.sim.rig, only, set.sim.sensor,
                                   frameNoiseSeed(options.seed, static_cast<int>(k) + 1)));
  }
  set.truth = truthJson(set.sim, set.buffers);
  return set;
}

void writeRenderSet(const RenderedSet& set, const std::string& folder) {
  OutputFolder out(folder);
  out.writeImage("ambient.png", set.ambient);
  for (size_t k = 0; k < set.lit.size(); ++k)
    out.writeImage("light" + std::to_string(k + 1) + ".png", set.lit[k]);
  // TIFF samples in (x, y, z) order: OpenCV swaps the first and third channel on write.
  cv::Mat zyx;
  cv::cvtColor(set.buffers.normals, zyx, cv::COLOR_RGB2BGR);
  out.writeImage("gt_normals.tiff", zyx);
  out.writeImage("gt_mask.png", set.buffers.objectId);
  out.writeText("truth.json", set.truth.dump(2) + "\n");
  out.commit();
}

}  // namespace vigil::sim
