// vigil-cli segment: the thesis's threshold segmentation (engine/segment histogram_peaks.h):
// pre-filter, threshold (fixed, one of ImageJ's 16 methods, or every histogram valley),
// erode/dilate, every connected region of one class in its own colour (--out, PNG).

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "command.h"
#include "vigil/core/error.h"
#include "vigil/core/output_folder.h"
#include "vigil/segment/histogram_peaks.h"

namespace vigil::cli {
namespace {

std::vector<int> parseLevels(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    checkInput(used == item.size() && !item.empty(), "--fixed takes levels like 75 or 110,80,80 (r,g,b), got \"" + text + "\"");
    out.push_back(v);
  }
  return out;
}

class SegmentCommand : public Command {
 public:
  const char* name() const override { return "segment"; }
  const char* description() const override {
    return "Threshold segmentation: fixed, ImageJ method or histogram valleys; erode/dilate; coloured regions";
  }

  void define(CLI::App& app) override {
    app.add_option("image", image_, "8-bit grey or colour image")->required();
    app.add_option("--channels", channels_, "grey (default) or rgb (each channel its own thresholds)");
    app.add_option("--threshold", threshold_,
                   "fixed (default; thesis 75 grey, r 110 g 80 b 80), valleys, or an ImageJ method name");
    app.add_option("--fixed", fixed_, "fixed: one level (grey) or r,g,b");
    app.add_option("--filter", filter_, "median (default), gaussian or none");
    app.add_option("--aperture", aperture_, "pre-filter aperture 3 (default) or 5");
    app.add_option("--iterations", iterations_, "erode + dilate rounds with a 3x3 rectangle (default 2)");
    app.add_option("--neighbours", neighbours_, "valleys: monotone levels each side of a peak (default 5)");
    app.add_option("--out", out_, "Write the coloured regions as a PNG");
    app.add_flag("--json", json_, "Print a JSON summary");
  }

  int run() override {
    const long long start = nowNanoseconds();
    segment::RegionOptions o;
    checkInput(channels_ == "grey" || channels_ == "gray" || channels_ == "rgb",
               "unknown --channels \"" + channels_ + "\" (known: grey, rgb)");
    o.channels = channels_ == "rgb" ? segment::ChannelMode::PerChannel : segment::ChannelMode::Grey;
    if (threshold_ == "fixed") {
      o.source = segment::ThresholdSource::Fixed;
      if (!fixed_.empty()) {
        o.fixed = parseLevels(fixed_);
        if (o.fixed.size() == 3) std::swap(o.fixed[0], o.fixed[2]);  // r,g,b -> b,g,r
      }
    } else if (threshold_ == "valleys") {
      o.source = segment::ThresholdSource::Valleys;
    } else {
      o.source = segment::ThresholdSource::Method;
      o.method = segment::thresholdMethodFromString(threshold_);
    }
    checkInput(fixed_.empty() || threshold_ == "fixed", "--fixed goes with --threshold fixed");
    checkInput(filter_ == "median" || filter_ == "gaussian" || filter_ == "none",
               "unknown --filter \"" + filter_ + "\" (known: median, gaussian, none)");
    checkInput(aperture_ == 3 || aperture_ == 5, "--aperture must be 3 or 5");
    o.preFilter = filter_ == "none" ? 1 : aperture_;
    o.gaussian = filter_ == "gaussian";
    o.iterations = iterations_;
    o.peaks.neighbours = neighbours_;
    o.check();
    checkInput(out_.empty() || !std::filesystem::is_directory(out_), "--out \"" + out_ + "\" is a folder; give a PNG file name");
    checkInput(std::filesystem::is_regular_file(image_), "cannot read image \"" + image_ + "\": no such file");
    const cv::Mat image = cv::imread(image_, cv::IMREAD_UNCHANGED);
    checkInput(!image.empty(), "cannot read image \"" + image_ + "\": not an image OpenCV can decode");
    const segment::RegionResult r = segment::segmentByThresholds(image, o);
    if (!out_.empty()) {
      const std::filesystem::path p(out_);
      OutputFolder folder(p.has_parent_path() ? p.parent_path().string() : ".");
      folder.writeImage(p.filename().string(), r.coloured);
      folder.commit();
    }
    if (json_) {
      nlohmann::json thresholds, peaks, valleys;
      for (std::size_t c = 0; c < r.channelNames.size(); ++c) {
        thresholds[r.channelNames[c]] = r.thresholds[c];
        if (c < r.peaks.size()) {
          peaks[r.channelNames[c]] = r.peaks[c].peaks;
          valleys[r.channelNames[c]] = r.peaks[c].valleys;
        }
      }
      nlohmann::json out = {{"channels", o.channels == segment::ChannelMode::Grey ? "grey" : "rgb"},
                            {"threshold", threshold_}, {"thresholds", thresholds}, {"regions", r.regionCount},
                            {"width", image.cols}, {"height", image.rows}, {"ms", millisecondsSince(start)}};
      if (o.source == segment::ThresholdSource::Valleys) out["peaks"] = peaks, out["valleys"] = valleys;
      printJson(out);
    } else {
      std::cout << r.regionCount << " regions" << std::endl;
    }
    return 0;
  }

 private:
  std::string image_, channels_ = "grey", threshold_ = "fixed", fixed_, filter_ = "median", out_;
  int aperture_ = 3, iterations_ = 2, neighbours_ = 5;
  bool json_ = false;
};

std::unique_ptr<Command> makeSegmentCommand() { return std::make_unique<SegmentCommand>(); }
const CommandRegistration kRegistered(makeSegmentCommand);

}  // namespace
}  // namespace vigil::cli
