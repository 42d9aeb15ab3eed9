// vigil-cli threshold: one of ImageJ's 16 automatic thresholds (engine/segment) on the grey
// level or one channel of an 8-bit image. Pixels > threshold are the bright class.

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "command.h"
#include "vigil/core/error.h"
#include "vigil/segment/auto_threshold.h"

namespace vigil::cli {
namespace {

class ThresholdCommand : public Command {
 public:
  const char* name() const override { return "threshold"; }
  const char* description() const override {
    return "Automatic threshold (ImageJ Auto_Threshold methods) of an 8-bit image";
  }

  void define(CLI::App& app) override {
    app.add_option("image", image_, "8-bit grey or colour image")->required();
    app.add_option("--method", method_,
                   "default, huang, intermodes, isodata, li, maxentropy, mean, minerror, minimum, "
                   "moments, otsu, percentile, renyientropy, shanbhag, triangle, yen")
        ->required();
    app.add_option("--channel", channel_, "grey (default; BGR to grey by luma), b, g or r");
    app.add_flag("--json", json_, "Print a JSON summary");
  }

  int run() override {
    const segment::ThresholdMethod method = segment::thresholdMethodFromString(method_);
    int channel = -1;
    if (channel_ == "b") channel = 0;
    else if (channel_ == "g") channel = 1;
    else if (channel_ == "r") channel = 2;
    else checkInput(channel_ == "grey" || channel_ == "gray",
                    "unknown channel \"" + channel_ + "\" (known: grey, b, g, r)");
    checkInput(std::filesystem::is_regular_file(image_), "cannot read image \"" + image_ + "\": no such file");
    const cv::Mat image = cv::imread(image_, cv::IMREAD_UNCHANGED);
    checkInput(!image.empty(), "cannot read image \"" + image_ + "\": not an image OpenCV can decode");
    const segment::Histogram256 h = segment::channelHistogram(image, channel);
    const int t = segment::autoThreshold(h, method);
    std::int64_t above = 0, total = 0;
    for (int i = 0; i < 256; ++i) {
      total += h[static_cast<std::size_t>(i)];
      if (i > t) above += h[static_cast<std::size_t>(i)];
    }
    if (json_) {
      printJson({{"method", segment::toString(method)}, {"threshold", t}, {"channel", channel_},
                 {"above_fraction", total ? static_cast<double>(above) / static_cast<double>(total) : 0.0}});
    } else {
      std::cout << segment::toString(method) << " threshold " << t << std::endl;
    }
    return 0;
  }

 private:
  std::string image_, method_, channel_ = "grey";
  bool json_ = false;
};

std::unique_ptr<Command> makeThresholdCommand() { return std::make_unique<ThresholdCommand>(); }
const CommandRegistration kRegistered(makeThresholdCommand);

}  // namespace
}  // namespace vigil::cli
