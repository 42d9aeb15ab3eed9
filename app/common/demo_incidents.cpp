#include "demo_incidents.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "vigil/classify/verdict.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/photometric/photometric_stereo.h"

namespace vigil::app {

incidents::NewIncident makeDemoIncident(int index, const DemoIncidentOptions& o) {
  checkInput(o.width >= 64 && o.height >= 48 && o.width <= 4096 && o.height <= 4096,
             "demo frames must be 64×48 to 4096×4096, got " + std::to_string(o.width) + "×" +
                 std::to_string(o.height));
  const sim::SceneKind scenes[] = {sim::SceneKind::Knife, sim::SceneKind::Umbrella, sim::SceneKind::Station};
  sim::SceneOptions options;
  options.kind = scenes[index % 3];
  options.seed = o.firstSeed + static_cast<std::uint32_t>(index);
  options.width = o.width;
  options.height = o.height;
  options.timeSeconds = 2.0 * index;
  if (options.kind != sim::SceneKind::Station)
    options.angleDeg = static_cast<double>((options.seed * 37u) % 81u) - 40.0;
  options.check();
  const sim::RenderedSet set = sim::renderSet(options);
  const nlohmann::json& truth = set.truth;
  incidents::NewIncident n;
  n.camera = o.camera;
  n.images.push_back({"ambient", set.ambient});
  for (size_t k = 0; k < set.lit.size(); ++k) n.images.push_back({"light" + std::to_string(k + 1), set.lit[k]});
  PhotometricOptions po = PhotometricOptions::policy();
  po.nearDistance = set.sim.items.empty() ? 2.0 : -set.sim.items.front().centre.z();
  po.focalPx = set.sim.camera.intrinsics().fx;
  const PhotometricStereo solver(set.sim.rig.lights, po);
  const NormalMap normals = solver.solveImages(set.lit, set.ambient);
  n.images.push_back({"nx", normals.nx});
  n.images.push_back({"nz", normals.nz});
  n.images.push_back({"albedo", normals.albedo});
  n.images.push_back({"mask", normals.mask});
  Verdict verdict;
  if (truth["roi"].is_array() && truth["roi"].size() == 4) {
    const cv::Rect item(truth["roi"][0].get<int>(), truth["roi"][1].get<int>(), truth["roi"][2].get<int>(),
                        truth["roi"][3].get<int>());
    const int mx = std::max(2, item.width / 5), my = std::max(2, item.height / 5);
    n.roi = cv::Rect(item.x - mx, item.y - my, item.width + 2 * mx, item.height + 2 * my) &
            cv::Rect(0, 0, set.ambient.cols, set.ambient.rows);
    try {
      verdict = classifyRoi(solver, set.lit, set.ambient, n.roi);
    } catch (const InputError& e) {
      verdict.reason = std::string("not analysed: ") + e.what();
    }
  } else {
    verdict.reason = "no held item in view";
  }
  n.verdict = verdict.verdict;
  n.shape = verdict.verdict == "uncertain" ? "" : toString(verdict.fit.best);
  n.confidence = verdict.confidence;
  n.reason = verdict.reason;
  nlohmann::json distances = nlohmann::json::object();
  for (const auto& [name, d] : verdict.distances) distances[name] = d;
  n.distancesJson = distances.dump();
  const std::string label = truth["label"].is_string() ? truth["label"].get<std::string>() : "none";
  n.notes = "demo incident from the simulated station (scene " + std::string(sim::toString(options.kind)) +
            ", seed " + std::to_string(options.seed) + ", item angle " + std::to_string(truth.value("angle", 0.0)) +
            " deg); the scene's ground-truth label is " + label;
  n.tags = "demo,simulated";
  n.vpsJson = truth["vps"].dump();
  return n;
}

}  // namespace vigil::app
