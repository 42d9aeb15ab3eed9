// vigil-cli ps-eval: mean angular error of Vigil's photometric stereo on DiLiGenT objects.

#include <algorithm>
#include <filesystem>

#include "command.h"
#include "option_parsers.h"
#include "vigil/core/error.h"
#include "vigil/photometric/diligent_dataset.h"

namespace vigil::cli {
namespace {

class PsEvalCommand : public Command {
 public:
  const char* name() const override { return "ps-eval"; }
  const char* description() const override {
    return "Mean angular error on DiLiGenT objects (one object folder or a folder of them)";
  }

  void define(CLI::App& app) override {
    app.add_option("dataset", dataset_, "A DiLiGenT object folder, or a folder of them")->required();
    app.add_option("--lights", lights_, "1-based light numbers (e.g. 44,92) or all (default)");
    app.add_option("--dark", options_.darkThreshold, "Dark/shadow threshold (fraction of full scale)");
    app.add_option("--specular", options_.specularRejection,
                   "3+ lights: reject lights brighter than the Lambertian fit by this fraction");
    app.add_flag("!--no-completion", options_.completeShadows,
                 "Two lights: do not complete attached-shadow pixels");
    app.add_flag("--json", json_, "Print a JSON summary");
  }

  int run() override {
    namespace fs = std::filesystem;
    const long long start = nowNanoseconds();
    std::vector<std::string> folders;
    if (isDiligentObject(dataset_)) {
      folders.push_back(dataset_);
    } else {
      std::error_code ec;
      checkInput(fs::is_directory(dataset_, ec), "dataset folder \"" + dataset_ + "\" does not exist");
      for (const auto& entry : fs::directory_iterator(dataset_))
        if (entry.is_directory() && isDiligentObject(entry.path().string()))
          folders.push_back(entry.path().string());
      std::sort(folders.begin(), folders.end());
      checkInput(!folders.empty(), "no DiLiGenT object folder (with light_directions.txt) in \"" +
                                       dataset_ + "\"");
    }
    nlohmann::json objects = nlohmann::json::array();
    for (const std::string& folder : folders) {
      const DiligentObject object = loadDiligentObject(folder);
      const std::vector<int> lights =
          parseLightNumbers(lights_, static_cast<int>(object.directions.size()));
      const PsEvaluation e = evaluateDiligent(object, lights, options_);
      objects.push_back({{"name", e.name}, {"lights", e.lights.size()},
                         {"plane", e.full3d ? "3d" : "x-z"},
                         {"mean_error_deg", e.meanErrorDeg}, {"median_error_deg", e.medianErrorDeg},
                         {"mean_error_measured_deg", e.meanErrorMeasuredDeg},
                         {"mean_error_mask_deg", e.meanErrorMaskDeg},
                         {"valid_fraction", e.validFraction},
                         {"covered_fraction", e.coveredFraction}, {"mask_pixels", e.maskPixels},
                         {"solve_ms", e.ms}});
      if (!json_)
        std::cout << e.name << " (" << e.lights.size() << " lights): mean " << e.meanErrorDeg
                  << " deg (median " << e.medianErrorDeg << ") over the "
                  << 100.0 * e.coveredFraction << " % of the mask with a normal; "
                  << e.meanErrorMeasuredDeg << " deg over the " << 100.0 * e.validFraction
                  << " % measured; " << e.meanErrorMaskDeg
                  << " deg over the whole mask with (0,0,1) where there is none" << std::endl;
    }
    if (json_)
      printJson({{"objects", objects}, {"shadow_completion", options_.completeShadows},
                 {"ms", millisecondsSince(start)}});
    return 0;
  }

 private:
  std::string dataset_, lights_ = "all";
  PhotometricOptions options_ = defaults();
  static PhotometricOptions defaults() {
    PhotometricOptions o = PhotometricOptions::policy();
    // DiLiGenT frames have no ambient and no noise floor beyond 8-bit quantisation: any
    // positive value is a measurement (frames are also dim once divided by the intensities).
    o.darkThreshold = 0.0;
    return o;
  }
  bool json_ = false;
};

std::unique_ptr<Command> makePsEvalCommand() { return std::make_unique<PsEvalCommand>(); }
const CommandRegistration kRegistered(makePsEvalCommand);

}  // namespace
}  // namespace vigil::cli
