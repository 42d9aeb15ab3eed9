// vigil-cli normals: photometric stereo from one image per light (and an ambient frame).

#include <opencv2/imgproc.hpp>

#include "command.h"
#include "photometric_inputs.h"
#include "vigil/core/error.h"
#include "vigil/core/output_folder.h"
#include "vigil/photometric/photometric_files.h"
#include "vigil/photometric/photometric_stereo.h"

namespace vigil::cli {
namespace {

class NormalsCommand : public Command {
 public:
  const char* name() const override { return "normals"; }
  const char* description() const override {
    return "Surface normals by photometric stereo (2 lights: N_x, N_z; 3+: 3D least squares)";
  }

  void define(CLI::App& app) override {
    inputs_.define(app);
    app.add_option("--out", out_, "Output folder (created if needed)")->required();
    app.add_option("--dark", dark_, "Dark/shadow threshold, fraction of full scale (default 0.02)");
    app.add_option("--smooth", smooth_, "Edge-preserving smoothing sigma in px before the solve (default 1.5, 0 = none)");
    app.add_flag("!--no-completion", complete_,
                 "Two lights: do not complete attached-shadow pixels (128 in mask.png)");
    app.add_flag("--json", json_, "Print a JSON summary");
  }

  int run() override {
    const long long start = nowNanoseconds();
    PhotometricOptions options = inputs_.options();
    options.darkThreshold = dark_;
    options.smoothSigma = smooth_;
    options.completeShadows = complete_;
    options.check();
    const PhotometricSet set = inputs_.load();
    const PhotometricStereo ps(set.lights, options);
    const NormalMap map = ps.solveImages(set.images, set.ambient);

    OutputFolder out(out_);
    out.writeImage("nx.tiff", map.nx);
    if (map.full3d()) out.writeImage("ny.tiff", map.ny);
    out.writeImage("nz.tiff", map.nz);
    out.writeImage("albedo.tiff", map.albedo);
    // mask.png: 255 measured, 128 completed in one light's attached shadow, 0 no normal.
    cv::Mat mask = map.mask.clone();
    if (!map.completed.empty()) mask.setTo(128, map.completed);
    out.writeImage("mask.png", mask);
    const double completed = map.completedFraction();
    out.writeImage("normals.png", map.toColour());
    out.commit();
    if (json_) {
      printJson({{"valid_fraction", map.validFraction()}, {"ms", millisecondsSince(start)},
                 {"width", map.width()}, {"height", map.height()},
                 {"lights", set.lights.size()}, {"full3d", map.full3d()},
                 {"shadow_completion", !map.completed.empty()}, {"completed_fraction", completed},
                 {"covered_fraction", map.validFraction() + completed}});
    } else {
      std::cout << "normals written to " << out_ << " (" << 100.0 * map.validFraction()
                << " % valid";
      if (!map.completed.empty())
        std::cout << ", " << 100.0 * completed << " % completed in attached shadows";
      std::cout << ")" << std::endl;
    }
    return 0;
  }

 private:
  PhotometricInputs inputs_;
  std::string out_;
  double dark_ = 0.02, smooth_ = 1.5;
  bool json_ = false, complete_ = true;
};

std::unique_ptr<Command> makeNormalsCommand() { return std::make_unique<NormalsCommand>(); }
const CommandRegistration kRegistered(makeNormalsCommand);

}  // namespace
}  // namespace vigil::cli
