// vigil-cli calibrate: focal length, principal point and rotation from two or three VPs,
// given (--vp) or detected on an image (--image).
#include <cmath>

#include "command.h"
#include "option_parsers.h"
#include "quiet_stderr.h"
#include "vigil/calib/radial_from_lines.h"
#include "vigil/calib/vp_calibration.h"
#include "vigil/core/error.h"
#include "vigil/enhance/multi_frame.h"
#include "vigil/vp/vp_detector.h"

namespace vigil::cli {
namespace {

class CalibrateCommand : public Command {
 public:
  const char* name() const override { return "calibrate"; }
  const char* description() const override {
    return "Focal length, principal point and rotation from two or three orthogonal VPs";
  }
  void define(CLI::App& app) override {
    app.add_option("--vp", vps_, "A vanishing point x,y (or x,y,w; w = 0 at infinity), 2 or 3 times");
    app.add_option("--width", width_, "Image width (px), with --vp");
    app.add_option("--height", height_, "Image height (px), with --vp");
    app.add_option("--image", image_, "Detect the VPs on this image instead of --vp");
    app.add_option("--method", method_, "VP method with --image: manhattan (default), station");
    app.add_flag("--estimate-k1", estimateK1_,
                 "With --image: estimate radial distortion k1 from line straightness and remove it "
                 "before detecting the VPs");
    app.add_option("--camera-height", cameraHeight_,
                   "Camera height above the floor (m), to measure --floor-point's distance");
    app.add_option("--floor-point", floorPoint_, "Pixel x,y of a floor point");
    app.add_flag("--json", json_, "Print JSON");
  }
  int run() override {
    const long long start = nowNanoseconds();
    checkInput(vps_.empty() != image_.empty(), "give two or three --vp, or --image (not both)");
    std::vector<VanishingPoint> vps;
    VpCalibration k;
    nlohmann::json detected, lens;
    checkInput(!estimateK1_ || !image_.empty(), "--estimate-k1 needs --image");
    if (!image_.empty()) {
      checkInput(width_ == 0 && height_ == 0, "--width and --height come from --image");
      cv::Mat image;
      {
        QuietStderr quiet;
        image = readVpImage(image_);
      }
      if (estimateK1_) {
        const RadialEstimate e = estimateRadialK1(image);
        lens = {{"k1", e.k1}, {"chains", e.chains}, {"points", e.points},
                {"rms_before", e.rmsBefore}, {"rms_after", e.rmsAfter}};
        if (e.k1 != 0.0) image = undistortRadial(image, e.k1);  // VPs of the undistorted view
      }
      const VpResult r = detectVanishingPoints(image, {vpMethodFromString(method_), std::nullopt});
      width_ = image.cols, height_ = image.rows;
      k = calibrateFromDetectedVps(r.vps, width_, height_, &vps);
      detected = nlohmann::json::array();
      for (const VanishingPoint& v : vps)
        detected.push_back({{"x", v.x}, {"y", v.y}, {"w", v.w}, {"label", toString(v.label)}});
    } else {
      checkInput(width_ > 0 && height_ > 0, "--vp needs --width and --height (positive)");
      for (const auto& t : vps_) vps.push_back(parseVp(t));
      k = calibrateFromVps(vps, width_, height_);
    }
    nlohmann::json rotation = nlohmann::json::array();
    for (int r = 0; r < 3; ++r)
      rotation.push_back({k.rotation(r, 0), k.rotation(r, 1), k.rotation(r, 2)});
    nlohmann::json out = {{"focal", k.focal}, {"cx", k.cx}, {"cy", k.cy}, {"rotation", rotation},
                          {"vps_used", k.vpsUsed}, {"focal_spread", k.focalSpread}};
    if (!detected.is_null()) out["vps"] = detected;
    if (!lens.is_null()) out["k1"] = lens["k1"], out["k1_fit"] = lens;
    if (!floorPoint_.empty() || cameraHeight_) {
      checkInput(!floorPoint_.empty() && cameraHeight_.has_value(),
                 "--floor-point and --camera-height go together");
      const VanishingPoint p = parseVp(floorPoint_);
      // The vertical VP's column: the third of three given VPs, or the detected vertical.
      int vertical = vps.size() == 3 ? 2 : -1;
      if (!image_.empty())
        for (size_t i = 0; i < vps.size(); ++i)
          if (vps[i].label == VpLabel::Vertical) vertical = int(i);
      checkInput(vertical >= 0, "the floor distance needs three VPs (the third vertical), or "
                                "--image with a detected vertical VP");
      // Up is against the image's down.
      Eigen::Vector3d up = k.rotation.col(vertical);
      if (up.y() > 0) up = -up;
      out["floor_distance"] = floorDistance(k, up, *cameraHeight_, p.x, p.y);
    }
    out["ms"] = millisecondsSince(start);
    if (json_) {
      printJson(out);
    } else {
      std::cout << "focal " << k.focal << " px, principal point (" << k.cx << ", " << k.cy << ")\n";
    }
    return 0;
  }

 private:
  std::vector<std::string> vps_;
  int width_ = 0, height_ = 0;
  std::optional<double> cameraHeight_;
  std::string floorPoint_, image_, method_ = "manhattan";
  bool json_ = false, estimateK1_ = false;
};

std::unique_ptr<Command> makeCalibrateCommand() { return std::make_unique<CalibrateCommand>(); }
const CommandRegistration kRegistered(makeCalibrateCommand);

}  // namespace
}  // namespace vigil::cli
