// The zones file: JSON in and out (nlohmann-json), all-or-nothing writes.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vigil/core/error.h"
#include "vigil/zones/zone.h"

namespace vigil::zones {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "vigil-zones";
constexpr int kVersion = 1;

json pointsJson(const std::vector<cv::Point2d>& points) {
  json out = json::array();
  for (const cv::Point2d& p : points) out.push_back({p.x, p.y});
  return out;
}

double number(const json& v, const std::string& what) {
  checkInput(v.is_number(), what + " must be a number");
  return v.get<double>();
}

std::vector<cv::Point2d> pointsFrom(const json& v, const std::string& what) {
  checkInput(v.is_array(), what + " must be a list of [x, y] points");
  std::vector<cv::Point2d> out;
  for (const json& p : v) {
    checkInput(p.is_array() && p.size() == 2, what + ": every point is [x, y]");
    out.emplace_back(number(p[0], what + " x"), number(p[1], what + " y"));
  }
  return out;
}

Zone zoneFrom(const json& z, std::size_t index) {
  const std::string where = "zone " + std::to_string(index + 1);
  checkInput(z.is_object(), where + " must be an object");
  Zone zone;
  checkInput(z.contains("name") && z["name"].is_string(), where + " needs a \"name\" (text)");
  zone.name = z["name"].get<std::string>();
  const std::string who = "zone \"" + zone.name + "\"";
  const std::string kind = z.value("kind", std::string("polygon"));
  if (kind == "polygon") {
    zone.kind = ZoneKind::Polygon;
    checkInput(z.contains("polygon"), who + " needs a \"polygon\"");
  } else if (kind == "colour_cluster" || kind == "color_cluster") {
    zone.kind = ZoneKind::ColourCluster;
    checkInput(z.contains("cluster") && z["cluster"].is_number_integer(), who + " needs a \"cluster\" index");
    zone.cluster = z["cluster"].get<int>();
    checkInput(z.contains("centres") && z["centres"].is_array(), who + " needs its \"centres\" [[b, g, r], ...]");
    for (const json& c : z["centres"]) {
      checkInput(c.is_array() && c.size() == 3, who + ": every centre is [b, g, r]");
      zone.centres.emplace_back(number(c[0], who + " centre"), number(c[1], who + " centre"),
                                number(c[2], who + " centre"));
    }
  } else {
    throw InputError(who + ": unknown kind \"" + kind + "\" (known: polygon, colour_cluster)");
  }
  if (z.contains("polygon") && !z["polygon"].is_null()) zone.polygon = pointsFrom(z["polygon"], who + " polygon");
  return zone;
}

}  // namespace

std::string zonesToJson(const CameraZones& zones) {
  zones.check();
  json out = {{"format", kFormat}, {"version", kVersion}, {"camera", zones.camera},
              {"image_size", {zones.imageSize.width, zones.imageSize.height}}};
  json list = json::array();
  for (const Zone& z : zones.zones) {
    json j = {{"name", z.name}, {"kind", toString(z.kind)}};
    if (z.kind == ZoneKind::ColourCluster) {
      j["cluster"] = z.cluster;
      json centres = json::array();
      for (const cv::Vec3d& c : z.centres) centres.push_back({c[0], c[1], c[2]});
      j["centres"] = centres;
    }
    if (!z.polygon.empty()) j["polygon"] = pointsJson(z.polygon);
    list.push_back(j);
  }
  out["zones"] = list;
  return out.dump(2) + "\n";
}

CameraZones parseZones(const std::string& text, const std::string& what) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double (fuzzing found it
    // escaping as an internal error).
    throw InputError(what + " is not valid JSON (" + std::string(e.what()).substr(0, 120) + ")");
  }
  try {
    checkInput(j.is_object() && j.value("format", std::string()) == kFormat,
               what + " is not a Vigil zones file (\"format\": \"vigil-zones\" missing)");
    checkInput(j.contains("version") && j["version"].is_number_integer() && j["version"].get<int>() == kVersion,
               what + ": unsupported version (this Vigil reads version " + std::to_string(kVersion) + ")");
    CameraZones zones;
    zones.camera = j.value("camera", std::string());
    checkInput(j.contains("image_size") && j["image_size"].is_array() && j["image_size"].size() == 2 &&
                   j["image_size"][0].is_number_integer() && j["image_size"][1].is_number_integer(),
               "\"image_size\" must be [width, height]");
    zones.imageSize = {j["image_size"][0].get<int>(), j["image_size"][1].get<int>()};
    checkInput(j.contains("zones") && j["zones"].is_array(), "\"zones\" must be a list");
    for (std::size_t i = 0; i < j["zones"].size(); ++i) zones.zones.push_back(zoneFrom(j["zones"][i], i));
    zones.check();
    return zones;
  } catch (const InputError& e) {
    const std::string m = e.what();
    if (m.rfind(what, 0) == 0) throw;
    throw InputError(what + ": " + m);
  } catch (const json::exception& e) {
    throw InputError(what + ": " + std::string(e.what()).substr(0, 160));
  }
}

CameraZones loadZones(const std::string& path) {
  checkInput(std::filesystem::is_regular_file(path), "cannot read zones file \"" + path + "\": no such file");
  std::ifstream in(path, std::ios::binary);
  checkInput(static_cast<bool>(in), "cannot read zones file \"" + path + "\"");
  std::ostringstream text;
  text << in.rdbuf();
  return parseZones(text.str(), "zones file \"" + path + "\"");
}

void saveZones(const CameraZones& zones, const std::string& path) {
  const std::string text = zonesToJson(zones);
  const std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot write \"" + path + "\" (check the folder exists and is writable)");
    // Owner-only before anything is written (a station's layout is not for other accounts);
    // the rename keeps the mode.
    std::error_code mode;
    std::filesystem::permissions(temp, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                                 std::filesystem::perm_options::replace, mode);
    if (mode) {
      out.close();
      std::filesystem::remove(temp);
      throw OutputError("cannot make \"" + path + "\" owner-only: " + mode.message());
    }
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temp);
      throw OutputError("cannot write \"" + path + "\" (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp);
    throw OutputError("cannot write \"" + path + "\": " + ec.message());
  }
}

}  // namespace vigil::zones
