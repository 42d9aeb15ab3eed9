// vigil-cli enhance: several frames of a fixed camera fused on a finer grid.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <filesystem>

#include "command.h"
#include "quiet_stderr.h"
#include "vigil/calib/radial_from_lines.h"
#include "vigil/core/error.h"
#include "vigil/core/output_folder.h"
#include "vigil/enhance/multi_frame.h"

namespace vigil::cli {
namespace {

class EnhanceCommand : public Command {
 public:
  const char* name() const override { return "enhance"; }
  const char* description() const override {
    return "Fuse 2..16 frames (5-7 best) on a finer grid: phase-correlation registration, "
           "shift-and-add, iterative back-projection, radial distortion removal (given or estimated)";
  }
  void define(CLI::App& app) override {
    app.add_option("frames", frames_, "The frames, the first is the reference")->required();
    app.add_option("--scale", options_.scale, "Grid scale (default 2)");
    CLI::Option* k1 =
        app.add_option("--k1", options_.k1, "Radial distortion to remove (r normalised by the half diagonal)");
    app.add_flag("--estimate-k1", estimateK1_,
                 "Estimate k1 from the straightness of the long edges of the first frame and remove it")
        ->excludes(k1);
    app.add_option("--iterations", options_.iterations, "Back-projection passes (default 4)");
    app.add_option("--out", out_, "Output image (.png)")->required();
    app.add_flag("--json", json_, "Print JSON");
  }
  int run() override {
    const long long start = nowNanoseconds();
    std::vector<cv::Mat> images;
    for (const std::string& f : frames_) {
      cv::Mat m;
      {
        QuietStderr quiet;
        m = cv::imread(f, cv::IMREAD_UNCHANGED);
      }
      checkInput(!m.empty(), "cannot read " + f + ": missing, not an image or corrupt");
      if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
      images.push_back(m);
    }
    nlohmann::json k1Fit;
    if (estimateK1_) {
      // One lens for all frames of a fixed camera: estimated on the reference frame.
      const RadialEstimate e = estimateRadialK1(images.front());
      options_.k1 = e.k1;
      k1Fit = {{"chains", e.chains}, {"points", e.points}, {"rms_before", e.rmsBefore}, {"rms_after", e.rmsAfter}};
    }
    const EnhanceResult r = enhanceFrames(images, options_);
    const std::filesystem::path out(out_);
    checkInput(out.extension() == ".png", "--out must name a .png file");
    OutputFolder folder(out.has_parent_path() ? out.parent_path().string() : std::string("."));
    folder.writeImage(out.filename().string(), r.image);
    folder.commit();
    nlohmann::json shifts = nlohmann::json::array();
    for (size_t k = 0; k < r.shifts.size(); ++k)
      shifts.push_back({{"dx", r.shifts[k].x}, {"dy", r.shifts[k].y}, {"response", r.responses[k]}});
    if (json_) {
      nlohmann::json summary = {{"shifts", shifts}, {"width", r.image.cols}, {"height", r.image.rows},
                            {"k1", options_.k1}, {"ms", millisecondsSince(start)}};
      if (estimateK1_) summary["k1_fit"] = k1Fit;
      printJson(summary);
    } else {
      std::cout << "enhanced " << images.size() << " frames into " << out_ << std::endl;
    }
    return 0;
  }

 private:
  std::vector<std::string> frames_;
  EnhanceOptions options_;
  std::string out_;
  bool json_ = false, estimateK1_ = false;
};

std::unique_ptr<Command> makeEnhanceCommand() { return std::make_unique<EnhanceCommand>(); }
const CommandRegistration kRegistered(makeEnhanceCommand);

}  // namespace
}  // namespace vigil::cli
