// vigil-cli vp: vanishing points of one image (DESIGN.md contract).
#include <cmath>
#include <optional>

#include "command.h"
#include "quiet_stderr.h"
#include "vigil/core/error.h"
#include "vigil/vp/vp_detector.h"

namespace vigil::cli {
namespace {

cv::Mat readQuietly(const std::string& path) {
  QuietStderr quiet;
  return readVpImage(path);
}

nlohmann::json horizonJson(const VpResult& r) {
  if (!r.horizon) return nullptr;
  const Eigen::Vector3d& l = r.horizon->line;
  nlohmann::json h = {{"a", l.x()}, {"b", l.y()}, {"c", l.z()}, {"source", toString(r.horizon->source)}};
  // Its height at the left and right borders (x = 0 and x = W), as the ground truths give it;
  // null for a horizon steeper than 45° in the image.
  const bool level = std::abs(l.y()) >= std::abs(l.x());
  h["y0"] = level ? nlohmann::json(-l.z() / l.y()) : nlohmann::json(nullptr);
  h["yW"] = level ? nlohmann::json(-(l.x() * r.width + l.z()) / l.y()) : nlohmann::json(nullptr);
  return h;
}

nlohmann::json toJson(const VpResult& r, double ms) {
  nlohmann::json vps = nlohmann::json::array();
  for (size_t i = 0; i < r.vps.size(); ++i) {
    const VanishingPoint& v = r.vps[i];
    vps.push_back({{"x", v.x}, {"y", v.y}, {"w", v.w}, {"label", toString(v.label)}, {"vote", v.vote},
                   {"rank", i + 1}, {"support", i < r.support.size() ? r.support[i] : 0}});
  }
  nlohmann::json lines = nlohmann::json::array();
  for (const VpLine& l : r.lines)
    lines.push_back({{"x1", l.x1}, {"y1", l.y1}, {"x2", l.x2}, {"y2", l.y2}, {"vp", l.vp}});
  nlohmann::json out = {{"width", r.width}, {"height", r.height}, {"method", toString(r.method)},
                        {"ms", ms}, {"order", "best first"}, {"vps", vps}, {"lines", lines},
                        {"horizon", horizonJson(r)}};
  out["focal"] = r.focal ? nlohmann::json(*r.focal) : nlohmann::json(nullptr);
  return out;
}

class VpCommand : public Command {
 public:
  const char* name() const override { return "vp"; }
  const char* description() const override {
    return "Vanishing points of an image (methods: manhattan, station, station-thesis)";
  }
  void define(CLI::App& app) override {
    app.add_option("image", image_, "Image file (8 or 16 bit, grey or colour)")->required();
    app.add_option("--method", method_, "manhattan (default), station, or station-thesis (as written)");
    app.add_option("--focal", focal_, "Focal length in pixels (principal point at the centre)");
    app.add_flag("--json", json_, "Print JSON");
  }
  int run() override {
    const VpMethod method = vpMethodFromString(method_);
    if (focal_) checkInput(std::isfinite(*focal_) && *focal_ > 0, "--focal must be a positive number of pixels");
    const cv::Mat image = readQuietly(image_);
    const long long start = nowNanoseconds();
    const VpResult r = detectVanishingPoints(image, {method, focal_});
    const double ms = millisecondsSince(start);
    if (json_) {
      printJson(toJson(r, ms));
    } else {
      std::cout << r.vps.size() << " vanishing points (" << toString(method) << ", " << ms << " ms)\n";
      for (size_t i = 0; i < r.vps.size(); ++i) {
        const VanishingPoint& v = r.vps[i];
        std::cout << "  " << i + 1 << ". " << toString(v.label) << ": (" << v.x << ", " << v.y << ", " << v.w
                  << ") vote " << v.vote << ", " << (i < r.support.size() ? r.support[i] : 0) << " lines\n";
      }
      if (r.horizon)
        std::cout << "  horizon (" << toString(r.horizon->source) << "): " << r.horizon->line.x() << " x + "
                  << r.horizon->line.y() << " y + " << r.horizon->line.z() << " = 0\n";
    }
    return 0;
  }

 private:
  std::string image_, method_ = "manhattan";
  std::optional<double> focal_;
  bool json_ = false;
};

std::unique_ptr<Command> makeVpCommand() { return std::make_unique<VpCommand>(); }
const CommandRegistration kRegistered(makeVpCommand);

}  // namespace
}  // namespace vigil::cli
