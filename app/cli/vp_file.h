#pragma once
// The VPs for `planes --vps`: a JSON file with a "vps" array (x, y, w, label as `vigil-cli vp
// --json` prints or a render's truth.json holds) and the colour camera's intrinsics from its
// "K" (3 × 3, truth.json), or its "focal" with "width"/"height" (vp --json, principal point
// at the centre). Every problem is an InputError naming the file.
#include <Eigen/Core>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vigil/core/error.h"
#include "vigil/core/vanishing_point.h"

namespace vigil::cli {

struct VpFile {
  std::vector<VanishingPoint> vps;
  std::optional<Eigen::Matrix3d> K;
};

inline VpLabel vpLabelFromString(const std::string& text, const std::string& file) {
  for (VpLabel l : {VpLabel::Tracks, VpLabel::Horizontal, VpLabel::Vertical, VpLabel::Other})
    if (text == toString(l)) return l;
  throw InputError(file + ": unknown VP label \"" + text.substr(0, 20) + "\" (tracks, horizontal, vertical, other)");
}

inline VpFile readVpFile(const std::string& path) {
  std::ifstream in(path);
  checkInput(static_cast<bool>(in), "cannot read the VP file " + path);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception&) {
    throw InputError("VP file " + path + " is not JSON");
  }
  checkInput(j.is_object() && j.contains("vps") && j["vps"].is_array(), "VP file " + path + " has no \"vps\" array");
  VpFile out;
  auto number = [&](const nlohmann::json& v, const char* what) {
    checkInput(v.is_number() && std::isfinite(v.get<double>()), "VP file " + path + ": " + what + " is not a number");
    return v.get<double>();
  };
  for (const nlohmann::json& v : j["vps"]) {
    checkInput(v.is_object() && v.contains("x") && v.contains("y") && v.contains("label") && v["label"].is_string(),
               "VP file " + path + ": each VP needs x, y and a label");
    VanishingPoint p;
    p.x = number(v["x"], "a VP's x"), p.y = number(v["y"], "a VP's y");
    p.w = v.contains("w") ? number(v["w"], "a VP's w") : 1.0;
    checkInput(p.w == 0.0 || p.w == 1.0, "VP file " + path + ": w must be 1 (finite) or 0 (at infinity)");
    checkInput(p.w == 1.0 || p.x != 0.0 || p.y != 0.0, "VP file " + path + ": a VP at infinity needs a direction");
    p.label = vpLabelFromString(v["label"].get<std::string>(), path);
    out.vps.push_back(p);
  }
  if (j.contains("K") && j["K"].is_array()) {
    Eigen::Matrix3d K;
    checkInput(j["K"].size() == 3, "VP file " + path + ": K is not 3 × 3");
    for (int r = 0; r < 3; ++r) {
      checkInput(j["K"][r].is_array() && j["K"][r].size() == 3, "VP file " + path + ": K is not 3 × 3");
      for (int c = 0; c < 3; ++c) K(r, c) = number(j["K"][r][c], "K");
    }
    out.K = K;
  } else if (j.contains("focal") && j["focal"].is_number() && j.contains("width") && j.contains("height")) {
    const double f = number(j["focal"], "focal"), w = number(j["width"], "width"), h = number(j["height"], "height");
    Eigen::Matrix3d K;
    K << f, 0, (w - 1) / 2, 0, f, (h - 1) / 2, 0, 0, 1;
    out.K = K;
  }
  return out;
}

}  // namespace vigil::cli
