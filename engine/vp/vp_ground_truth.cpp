#include "vigil/vp/vp_ground_truth.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "vigil/core/error.h"
#include "vigil/vp/vp_detector.h"

namespace vigil {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream in(line);
  while (std::getline(in, cell, ',')) {
    if (!cell.empty() && cell.back() == '\r') cell.pop_back();
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::vector<GtImage> readVpGroundTruth(const std::string& path) {
  std::ifstream in(path);
  checkInput(in.good(), "cannot read the ground-truth CSV \"" + path + "\"");
  std::string header;
  checkInput(static_cast<bool>(std::getline(in, header)), "the ground-truth CSV \"" + path + "\" is empty");
  const std::vector<std::string> names = splitCsv(header);
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < names.size(); ++i) col[names[i]] = i;
  std::string missing;
  for (const char* need : {"image", "width", "height", "kind", "vp_hx", "vp_hy", "vp_hw", "hor_y0", "hor_yW"})
    if (!col.count(need)) missing += std::string(missing.empty() ? "" : ", ") + need;
  checkInput(missing.empty(), "the ground-truth CSV \"" + path + "\" lacks the columns " + missing);

  std::vector<GtImage> images;
  std::map<std::string, size_t> index;
  std::string line;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = splitCsv(line);
    auto cell = [&](const char* name) -> std::string {
      const auto it = col.find(name);
      return it == col.end() || it->second >= cells.size() ? std::string() : cells[it->second];
    };
    auto number = [&](const char* name) {
      const std::string t = cell(name);
      try {
        size_t used = 0;
        const double v = std::stod(t, &used);
        if (used == t.size() && std::isfinite(v)) return v;
      } catch (const std::exception&) {
      }
      throw InputError(path + " row " + std::to_string(row) + ": " + name + " \"" + t + "\" is not a number");
    };
    auto optionalNumber = [&](const char* name) -> std::optional<double> {
      if (cell(name).empty()) return std::nullopt;
      return number(name);
    };
    const std::string name = cell("image");
    checkInput(!name.empty(), path + " row " + std::to_string(row) + ": no image name");
    auto it = index.find(name);
    if (it == index.end()) {
      GtImage g;
      g.image = name;
      g.width = int(number("width"));
      g.height = int(number("height"));
      checkInput(g.width > 0 && g.height > 0, path + " row " + std::to_string(row) + ": bad image size");
      g.horizonY0 = number("hor_y0");
      g.horizonYW = number("hor_yW");
      g.focal = optionalNumber("focal_px");
      g.ppX = optionalNumber("pp_x");
      g.ppY = optionalNumber("pp_y");
      it = index.emplace(name, images.size()).first;
      images.push_back(g);
    }
    GtImage& g = images[it->second];
    const std::string kind = cell("kind");
    checkInput(kind == "vertical" || kind == "horizontal",
               path + " row " + std::to_string(row) + ": kind \"" + kind + "\" is not vertical or horizontal");
    const Eigen::Vector3d hvec(number("vp_hx"), number("vp_hy"), number("vp_hw"));
    const std::optional<VanishingPoint> vp =
        imageVp(hvec, g.width, g.height, kind == "vertical" ? VpLabel::Vertical : VpLabel::Horizontal, 0.0);
    checkInput(vp.has_value(), path + " row " + std::to_string(row) + ": the VP is a zero vector");
    g.vps.push_back(*vp);
  }
  return images;
}

}  // namespace vigil
