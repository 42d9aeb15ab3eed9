// vigil-cli render: the simulated station's frames and exact ground truth.

#include <optional>

#include "command.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"

namespace vigil::cli {
namespace {

class RenderCommand : public Command {
 public:
  const char* name() const override { return "render"; }
  const char* description() const override {
    return "Render a simulated scene (ambient and per-light frames, ground-truth normals, "
           "mask, truth.json)";
  }

  void define(CLI::App& app) override {
    app.add_option("--scene", scene_, "board, knife, umbrella, station or furniture")->required();
    app.add_option("--seed", seed_, "Random seed, 0..4294967295 (default 1)");
    app.add_option("--angle", angle_,
                   "Axis of the held item (or board shapes), degrees counter-clockwise from "
                   "the image vertical; furniture: the target's turn about the vertical");
    app.add_option("--out", out_, "Output folder (created if needed)")->required();
    app.add_option("--width", width_, "Image width (default 1280)");
    app.add_option("--height", height_, "Image height (default 960)");
    app.add_option("--lights", lights_, "Number of lights, 2..8 (default 2)");
    app.add_option("--light-model", lightModel_, "near or distant (default: near for station)");
    app.add_option("--ambient", ambient_, "Ambient level, fraction of full scale (default 0.2)");
    app.add_option("--noise", noise_, "Sensor noise sigma, grey levels (default 2)");
    app.add_option("--time", time_, "Station: time in seconds (where people walk)");
    app.add_option("--item", item_, "Station: knife or umbrella; furniture: the target, bench, shelter or dustbin (default from the seed)");
    app.add_flag("--json", json_, "Print a JSON summary");
  }

  int run() override {
    const long long start = nowNanoseconds();
    sim::SceneOptions options;
    options.kind = sim::sceneKindFromString(scene_);
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL,
               "seed must lie in 0..4294967295, got " + std::to_string(seed_));
    options.seed = static_cast<std::uint32_t>(seed_);
    options.angleDeg = angle_;
    options.width = width_;
    options.height = height_;
    options.lightCount = lights_;
    if (!lightModel_.empty()) {
      checkInput(lightModel_ == "near" || lightModel_ == "distant",
                 "unknown light model \"" + lightModel_ + "\" (known: near, distant)");
      options.nearLights = lightModel_ == "near";
    }
    options.ambient = ambient_;
    options.noiseSigma = noise_;
    options.timeSeconds = time_;
    options.item = item_;
    options.check();

    const sim::RenderedSet set = sim::renderSet(options);
    sim::writeRenderSet(set, out_);
    if (json_) {
      nlohmann::json files = {"ambient.png"};
      for (size_t k = 0; k < set.lit.size(); ++k)
        files.push_back("light" + std::to_string(k + 1) + ".png");
      for (const char* f : {"gt_normals.tiff", "gt_mask.png", "truth.json"}) files.push_back(f);
      printJson({{"scene", scene_}, {"seed", seed_}, {"out", out_}, {"files", files},
                 {"roi", set.truth["roi"]}, {"ms", millisecondsSince(start)}});
    } else {
      std::cout << "rendered " << scene_ << " (seed " << seed_ << ") into " << out_ << std::endl;
    }
    return 0;
  }

 private:
  std::string scene_, out_, lightModel_, item_;
  long long seed_ = 1;
  std::optional<double> angle_;
  int width_ = 1280, height_ = 960, lights_ = 2;
  double ambient_ = 0.2, noise_ = 2.0, time_ = 0.0;
  bool json_ = false;
};

std::unique_ptr<Command> makeRenderCommand() { return std::make_unique<RenderCommand>(); }
const CommandRegistration kRegistered(makeRenderCommand);

}  // namespace

}  // namespace vigil::cli
