// vigil-cli classify: knife / umbrella / uncertain for the item inside a rectangle.


#include "command.h"
#include "option_parsers.h"
#include "photometric_inputs.h"
#include "vigil/classify/object_classifier.h"
#include "vigil/classify/verdict.h"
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
    app.add_flag("--json", json_, "Print the verdict as JSON");
  }

  int run() override {
    const long long start = nowNanoseconds();
    const cv::Rect roi = parseRoi(roi_);
    const PhotometricOptions options = inputs_.options();
    options.check();
    // The model is read before the images: a bad file fails at once.
    const ObjectClassifier tree = model_.empty() ? ObjectClassifier() : ObjectClassifier::load(model_);
    const PhotometricSet set = inputs_.load();
    const PhotometricStereo ps(set.lights, options);
    const Verdict v = classifyRoi(ps, set.images, set.ambient, roi);
    nlohmann::json distances = nlohmann::json::object();
    for (const auto& [name, d] : v.distances) distances[name] = d;
    nlohmann::json out = {
        {"shape", toString(v.shape)}, {"verdict", v.verdict}, {"confidence", v.confidence},
        {"distances", distances}, {"valid_fraction", v.validFraction}, {"reason", v.reason},
        {"axis_deg", v.item.axisAngleDeg}, {"curvature", v.fit.curvature},
        {"ms", millisecondsSince(start)}};
    out["profile"] = profileJson(v.fit.profile);
    if (!model_.empty()) {
      // Calibrated size only when the focal length is given: pixel size = distance / focal.
      const double mpp = inputs_.focal > 0.0 ? inputs_.distance / inputs_.focal : 0.0;
      const ObjectPrediction p = tree.predict(describeObject(v, set.images, set.ambient, mpp));
      out["object"] = {{"class", toString(p.objectClass)}, {"confidence", p.confidence},
                       {"function", p.functionality->function},
                       {"normal_behaviour", p.functionality->normal},
                       {"abnormal_behaviour", p.functionality->abnormal},
                       {"functionality_source", p.functionality->source}};
    }
    if (json_) {
      printJson(out);
    } else {
      std::cout << v.verdict << " (" << toString(v.shape) << ", confidence " << v.confidence
                << "): " << v.reason << std::endl;
    }
    return 0;
  }

 private:
  PhotometricInputs inputs_;
  std::string roi_, model_;
  bool json_ = false;
};

std::unique_ptr<Command> makeClassifyCommand() { return std::make_unique<ClassifyCommand>(); }
const CommandRegistration kRegistered(makeClassifyCommand);

}  // namespace
}  // namespace vigil::cli
