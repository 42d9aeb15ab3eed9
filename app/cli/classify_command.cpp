// vigil-cli classify: knife / umbrella / uncertain for the item inside a rectangle.


#include "command.h"
#include "option_parsers.h"
#include "photometric_inputs.h"
#include "resource_dir.h"
#include "vigil/classify/object_classifier.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/record/analysis_record.h"
#include "vigil/core/error.h"
#include "vigil/photometric/photometric_files.h"

namespace vigil::cli {
namespace {

// The normals' profile across the item and the templates at the same samples (additive key).
nlohmann::json profileJson(const CrossProfile& p) {
  nlohmann::json templates = nlohmann::json::object();
  for (const auto& [kind, nx] : p.templateNx)
    templates[toString(kind)] = {{"nx", nx}, {"nz", p.templateNz.at(kind)}};
  return {{"offset", p.offset}, {"measured_nx", p.measuredNx}, {"measured_nz", p.measuredNz},
          {"samples", p.samples}, {"templates", templates}};
}

class ClassifyCommand : public Command {
 public:
  const char* name() const override { return "classify"; }
  const char* description() const override {
    return "Knife, umbrella or uncertain for the item inside --roi (shape templates on the normals)";
  }

  void define(CLI::App& app) override {
    inputs_.define(app);
    app.add_option("--roi", roi_, "The operator's rectangle x,y,w,h (pixels)")->required();
    app.add_option("--model", model_,
                   "Object tree (train-classifier): adds the object class and its functionality");
    app.add_flag("--object-class", objectClass_,
                 "Adds the object class and its functionality with the object tree installed "
                 "with Vigil (share/vigil/object_tree.yml); --model FILE takes another tree");
    app.add_flag("--json", json_, "Print the verdict as JSON");
  }

  int run() override {
    const long long start = nowNanoseconds();
    const cv::Rect roi = parseRoi(roi_);
    const PhotometricOptions options = inputs_.options();
    options.check();
    if (objectClass_ && model_.empty()) model_ = vigil::app::findResource("object_tree.yml");
    // The model is read before the images: a bad file fails at once.
    const ObjectClassifier tree = model_.empty() ? ObjectClassifier() : ObjectClassifier::load(model_);
    const PhotometricSet set = inputs_.load();
    RegionAnalysisOptions analysis;
    analysis.photometric = options;
    if (!model_.empty()) {
      analysis.classifier = &tree;
      // Calibrated size only when the focal length is given: pixel size = distance / focal.
      analysis.metresPerPixel = inputs_.focal > 0.0 ? inputs_.distance / inputs_.focal : 0.0;
    }
    const RegionAnalysis a = analyseRegion({set.images, set.ambient, set.lights}, roi, analysis);
    const Verdict& v = a.verdict;
    nlohmann::json out = {
        {"shape", toString(a.fit.best)}, {"verdict", toString(v.label)}, {"confidence", v.confidence},
        {"distances", nlohmann::json::parse(distancesJson(a.fit))}, {"valid_fraction", a.fit.validFraction},
        {"reason", v.reason}, {"reason_code", toString(v.reasonCode)},
        {"axis_deg", a.item.axisAngleDeg}, {"curvature", a.fit.curvature},
        {"shadow_completion", options.completeShadows}, {"completed_fraction", a.fit.completedFraction},
        {"ms", millisecondsSince(start)}};
    out["profile"] = profileJson(a.fit.profile);
    // The object class as the incident log records it (the same keys).
    if (a.object) out["object"] = nlohmann::json::parse(analysisJson(a)).at("object");
    if (json_) {
      printJson(out);
    } else {
      std::cout << toString(v.label) << " (" << toString(a.fit.best) << ", confidence " << v.confidence
                << "): " << v.reason << std::endl;
    }
    return 0;
  }

 private:
  PhotometricInputs inputs_;
  std::string roi_, model_;
  bool json_ = false;
  bool objectClass_ = false;
};

std::unique_ptr<Command> makeClassifyCommand() { return std::make_unique<ClassifyCommand>(); }
const CommandRegistration kRegistered(makeClassifyCommand);

}  // namespace
}  // namespace vigil::cli
