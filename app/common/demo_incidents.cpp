#include "demo_incidents.h"

#include <nlohmann/json.hpp>

#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/photometric/photometric_stereo.h"
#include "vigil/record/analysis_record.h"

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
  PhotometricOptions po = PhotometricOptions::policy();
  po.nearDistance = set.sim.items.empty() ? 2.0 : -set.sim.items.front().centre.z();
  po.focalPx = set.sim.camera.intrinsics().fx;
  const LightCapture capture{set.lit, set.ambient, set.sim.rig.lights};
  IncidentContext context;
  context.camera = o.camera;
  context.scene = studyScene(set.ambient);
  // Nothing analysed: the frames alone, and no verdict.
  auto framesOnly = [&](const std::string& reason) {
    incidents::NewIncident f;
    f.camera = o.camera;
    f.images.push_back({"ambient", set.ambient});
    for (size_t k = 0; k < set.lit.size(); ++k) f.images.push_back({"light" + std::to_string(k + 1), set.lit[k]});
    f.reason = reason;
    f.vpsJson = context.scene.vpsJson;
    f.clustersJson = context.scene.clustersJson;
    return f;
  };
  incidents::NewIncident n;
  if (truth["roi"].is_array() && truth["roi"].size() == 4) {
    const cv::Rect item(truth["roi"][0].get<int>(), truth["roi"][1].get<int>(), truth["roi"][2].get<int>(),
                        truth["roi"][3].get<int>());
    RegionAnalysisOptions ao;
    ao.photometric = po;
    ao.classifier = o.classifier;
    try {
      const RegionAnalysis a = analyseRegion(capture, operatorRectangle(item, set.ambient.size()), ao);
      n = incidentFromAnalysis(a, capture, context);
    } catch (const InputError& e) {
      n = framesOnly(std::string("not analysed: ") + e.what());
    }
  } else {
    n = framesOnly("no held item in view");
  }
  const std::string label = truth["label"].is_string() ? truth["label"].get<std::string>() : "none";
  n.notes = "demo incident from the simulated station (scene " + std::string(sim::toString(options.kind)) +
            ", seed " + std::to_string(options.seed) + ", item angle " + std::to_string(truth.value("angle", 0.0)) +
            " deg); the scene's ground-truth label is " + label;
  n.tags = "demo,simulated";
  return n;
}

}  // namespace vigil::app
