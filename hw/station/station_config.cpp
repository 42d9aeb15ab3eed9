#include "vigil/hw/station/station_config.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "vigil/core/atomic_file.h"
#include "vigil/core/error.h"

namespace vigil::hw {
namespace {

using nlohmann::json;

// A JSON object read strictly: every key must be known, every value of its type; errors name
// the file and the key path.
class Node {
 public:
  Node(const json& value, std::string origin, std::string path)
      : value_(value), origin_(std::move(origin)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(origin_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
  }
  void requireObject(std::initializer_list<const char*> keys) const {
    if (!value_.is_object()) fail("must be an object");
    std::set<std::string> known(keys.begin(), keys.end());
    for (const auto& item : value_.items())
      if (!known.count(item.key()))
        Node(value_, origin_, path_).fail("unknown key \"" + item.key() + "\" (written by a newer Vigil, or a typo)");
  }
  bool has(const char* key) const { return value_.contains(key); }
  Node operator[](const char* key) const {
    if (!value_.contains(key)) fail(std::string("missing key \"") + key + "\"");
    return Node(value_.at(key), origin_, join(key));
  }
  std::vector<Node> array() const {
    if (!value_.is_array()) fail("must be an array");
    std::vector<Node> out;
    for (std::size_t k = 0; k < value_.size(); ++k)
      out.emplace_back(value_[k], origin_, path_ + "[" + std::to_string(k) + "]");
    return out;
  }
  bool isBool() const { return value_.is_boolean(); }
  bool boolean() const { return value_.get<bool>(); }
  std::string text() const {
    if (!value_.is_string()) fail("must be a string");
    return value_.get<std::string>();
  }
  double number(double lo, double hi) const {
    if (!value_.is_number()) fail("must be a number");
    const double v = value_.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) fail("must lie in " + show(lo) + " .. " + show(hi));
    return v;
  }
  long long integer(long long lo, long long hi) const {
    if (!value_.is_number_integer() && !value_.is_number_unsigned()) fail("must be a whole number");
    const long long v = value_.get<long long>();
    if (v < lo || v > hi) fail("must lie in " + std::to_string(lo) + " .. " + std::to_string(hi));
    return v;
  }
  Eigen::Vector3d vector3(double limit) const {
    const std::vector<Node> items = array();
    if (items.size() != 3) fail("must be [x, y, z]");
    return {items[0].number(-limit, limit), items[1].number(-limit, limit), items[2].number(-limit, limit)};
  }

 private:
  static std::string show(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  std::string join(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  const json& value_;
  std::string origin_, path_;
};

SourceKind sourceKindFrom(const Node& n) {
  const std::string s = n.text();
  if (s == "sim") return SourceKind::Sim;
  if (s == "usb") return SourceKind::Usb;
  if (s == "url") return SourceKind::Url;
  if (s == "file") return SourceKind::VideoFile;
  if (s == "folder") return SourceKind::Folder;
  n.fail("\"" + s + "\" is not a source kind (sim, usb, url, file, folder)");
}

LightsKind lightsKindFrom(const Node& n) {
  const std::string s = n.text();
  if (s == "sim") return LightsKind::Sim;
  if (s == "dcttech") return LightsKind::Dcttech;
  if (s == "none") return LightsKind::None;
  n.fail("\"" + s + "\" is not a lights kind (sim, dcttech, none)");
}

VpLabel vpLabelFrom(const Node& n) {
  const std::string s = n.text();
  for (VpLabel l : {VpLabel::Tracks, VpLabel::Horizontal, VpLabel::Vertical, VpLabel::Other})
    if (s == toString(l)) return l;
  n.fail("\"" + s + "\" is not a VP label (tracks, horizontal, vertical, other)");
}

CameraSourceConfig parseSource(const Node& n) {
  n.requireObject({"kind", "scene", "seed", "width", "height", "delivery_delay_frames", "stream_buffer_frames",
                   "depth_mount", "usb_index", "location", "fps"});
  CameraSourceConfig s;
  s.kind = sourceKindFrom(n["kind"]);
  if (n.has("fps")) s.fps = n["fps"].number(0.1, 240);
  if (s.kind == SourceKind::Sim) {
    if (n.has("scene")) s.sim.scene = n["scene"].text();
    if (n.has("seed")) s.sim.seed = static_cast<std::uint32_t>(n["seed"].integer(0, 4294967295LL));
    if (n.has("width")) s.sim.width = static_cast<int>(n["width"].integer(64, 4096));
    if (n.has("height")) s.sim.height = static_cast<int>(n["height"].integer(48, 4096));
    if (n.has("delivery_delay_frames"))
      s.sim.deliveryDelayFrames = static_cast<int>(n["delivery_delay_frames"].integer(0, 60));
    if (n.has("depth_mount")) {
      if (!n["depth_mount"].isBool()) n["depth_mount"].fail("must be true or false");
      s.sim.depthMount = n["depth_mount"].boolean();
    }
    if (n.has("stream_buffer_frames"))
      s.sim.streamBufferFrames = static_cast<int>(n["stream_buffer_frames"].integer(0, 600));
  } else if (s.kind == SourceKind::Usb) {
    s.usbIndex = static_cast<int>(n["usb_index"].integer(0, 63));
  } else {
    s.location = n["location"].text();
    if (s.location.empty()) n["location"].fail("is empty");
    if (s.kind == SourceKind::Url && s.location.rfind("rtsp://", 0) != 0 &&
        s.location.rfind("http://", 0) != 0 && s.location.rfind("https://", 0) != 0)
      n["location"].fail("\"" + s.location + "\" is not an rtsp://, http:// or https:// URL");
  }
  return s;
}

LightsConfig parseLights(const Node& n) {
  n.requireObject({"kind", "serial", "relays"});
  LightsConfig l;
  l.kind = lightsKindFrom(n["kind"]);
  if (l.kind == LightsKind::Dcttech) {
    if (n.has("serial")) l.serial = n["serial"].text();
    for (const Node& r : n["relays"].array()) l.relays.push_back(static_cast<int>(r.integer(1, 8)));
  }
  return l;
}

CameraCalibration parseCalibration(const Node& n) {
  n.requireObject({"vps", "focal_px", "principal_point", "rotation", "image_size", "camera_height_m",
                   "accepted_by", "accepted_at"});
  CameraCalibration c;
  for (const Node& v : n["vps"].array()) {
    v.requireObject({"x", "y", "w", "label", "vote"});
    VanishingPoint vp;
    vp.x = v["x"].number(-1e9, 1e9);
    vp.y = v["y"].number(-1e9, 1e9);
    vp.w = v.has("w") ? static_cast<double>(v["w"].integer(0, 1)) : 1.0;
    vp.label = vpLabelFrom(v["label"]);
    if (v.has("vote")) vp.vote = v["vote"].number(0, 1e12);
    c.acceptedVps.push_back(vp);
  }
  c.focalPx = n["focal_px"].number(1, 1e6);
  const std::vector<Node> pp = n["principal_point"].array();
  if (pp.size() != 2) n["principal_point"].fail("must be [x, y]");
  c.cx = pp[0].number(-1e5, 1e5);
  c.cy = pp[1].number(-1e5, 1e5);
  const std::vector<Node> size = n["image_size"].array();
  if (size.size() != 2) n["image_size"].fail("must be [width, height]");
  c.width = static_cast<int>(size[0].integer(1, 100000));
  c.height = static_cast<int>(size[1].integer(1, 100000));
  const std::vector<Node> rows = n["rotation"].array();
  if (rows.size() != 3) n["rotation"].fail("must be three rows of three numbers");
  for (int r = 0; r < 3; ++r) c.rotation.row(r) = rows[r].vector3(1.000001).transpose();
  if ((c.rotation.transpose() * c.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4 ||
      c.rotation.determinant() < 0)
    n["rotation"].fail("is not a rotation (orthonormal, determinant +1)");
  if (n.has("camera_height_m")) c.heightM = n["camera_height_m"].number(0.05, 100);
  if (n.has("accepted_by")) c.acceptedBy = n["accepted_by"].text();
  if (n.has("accepted_at")) c.acceptedAt = n["accepted_at"].text();
  return c;
}

DepthConfig parseDepth(const Node& n) {
  n.requireObject({"kind", "path", "fps", "loop", "intrinsics", "rotation", "translation_m"});
  DepthConfig d;
  d.kind = n["kind"].text();
  if (d.kind != "sim" && d.kind != "folder") n["kind"].fail("\"" + d.kind + "\" is not a depth sensor kind (sim, folder)");
  if (d.kind == "folder") {
    d.path = n["path"].text();
    if (d.path.empty()) n["path"].fail("is empty");
  }
  if (n.has("fps")) d.fps = n["fps"].number(0.1, 120);
  if (n.has("loop")) {
    if (!n["loop"].isBool()) n["loop"].fail("must be true or false");
    d.loop = n["loop"].boolean();
  }
  if (n.has("intrinsics")) {
    const Node k = n["intrinsics"];
    k.requireObject({"fx", "fy", "cx", "cy", "width", "height"});
    d.intrinsics = std::array<double, 6>{k["fx"].number(1, 1e5), k["fy"].number(1, 1e5), k["cx"].number(-1e5, 1e5),
                                         k["cy"].number(-1e5, 1e5), static_cast<double>(k["width"].integer(1, 16384)),
                                         static_cast<double>(k["height"].integer(1, 16384))};
  }
  if (n.has("rotation")) {
    const std::vector<Node> rows = n["rotation"].array();
    if (rows.size() != 3) n["rotation"].fail("must be three rows of three numbers");
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i) r.row(i) = rows[static_cast<std::size_t>(i)].vector3(1.000001).transpose();
    if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4 || r.determinant() < 0)
      n["rotation"].fail("is not a rotation (orthonormal, determinant +1)");
    d.rotation = r;
  }
  if (n.has("translation_m")) d.translation = n["translation_m"].vector3(10);
  return d;
}

CameraConfig parseCamera(const Node& n) {
  n.requireObject({"name", "source", "lights", "placements", "settle_ms", "watchdog_ms", "min_rise",
                   "aim_distance_m", "calibration", "zones_file", "depth"});
  CameraConfig c;
  c.name = n["name"].text();
  if (c.name.empty() || c.name.size() > 80) n["name"].fail("must have 1 to 80 characters");
  for (unsigned char ch : c.name)
    if (ch < 0x20 || ch == 0x7f) n["name"].fail("must not hold control characters");
  c.source = parseSource(n["source"]);
  c.lights = parseLights(n["lights"]);
  if (n.has("placements"))
    for (const Node& p : n["placements"].array()) {
      p.requireObject({"position_m", "aim_m", "intensity", "distant"});
      LightPlacement l;
      l.position = p["position_m"].vector3(50);
      l.aim = p["aim_m"].vector3(500);
      if (p.has("intensity")) l.intensity = p["intensity"].number(0.01, 100);
      if (p.has("distant")) {
        if (!p["distant"].isBool()) p["distant"].fail("must be true or false");
        l.distant = p["distant"].boolean();
      }
      if ((l.aim - l.position).norm() < 0.05) p["aim_m"].fail("is where the light is: aim it at a point at least 5 cm away");
      c.placements.push_back(l);
    }
  if (n.has("settle_ms")) c.settleMs = static_cast<int>(n["settle_ms"].integer(0, 5000));
  if (n.has("watchdog_ms")) c.watchdogMs = static_cast<int>(n["watchdog_ms"].integer(200, 60000));
  if (n.has("min_rise")) c.minRise = n["min_rise"].number(0, 255);
  if (n.has("aim_distance_m")) c.aimDistanceM = n["aim_distance_m"].number(0, 500);
  if (n.has("calibration")) c.calibration = parseCalibration(n["calibration"]);
  if (n.has("zones_file")) c.zonesFile = n["zones_file"].text();
  if (n.has("depth")) c.depth = parseDepth(n["depth"]);
  return c;
}

json vpJson(const VanishingPoint& vp) {
  return {{"x", vp.x}, {"y", vp.y}, {"w", static_cast<int>(vp.w)}, {"label", toString(vp.label)}, {"vote", vp.vote}};
}

json vectorJson(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json cameraJson(const CameraConfig& c) {
  json source = {{"kind", toString(c.source.kind)}, {"fps", c.source.fps}};
  switch (c.source.kind) {
    case SourceKind::Sim:
      source["scene"] = c.source.sim.scene;
      source["seed"] = c.source.sim.seed;
      source["width"] = c.source.sim.width;
      source["height"] = c.source.sim.height;
      if (c.source.sim.deliveryDelayFrames) source["delivery_delay_frames"] = c.source.sim.deliveryDelayFrames;
      if (c.source.sim.streamBufferFrames) source["stream_buffer_frames"] = c.source.sim.streamBufferFrames;
      if (c.source.sim.depthMount) source["depth_mount"] = true;
      break;
    case SourceKind::Usb: source["usb_index"] = c.source.usbIndex; break;
    default: source["location"] = c.source.location;
  }
  json lights = {{"kind", toString(c.lights.kind)}};
  if (c.lights.kind == LightsKind::Dcttech) {
    if (!c.lights.serial.empty()) lights["serial"] = c.lights.serial;
    lights["relays"] = c.lights.relays;
  }
  json out = {{"name", c.name}, {"source", source}, {"lights", lights}, {"settle_ms", c.settleMs},
              {"watchdog_ms", c.watchdogMs}, {"min_rise", c.minRise}};
  json placements = json::array();
  for (const auto& p : c.placements)
  {
    json one = {{"position_m", vectorJson(p.position)}, {"aim_m", vectorJson(p.aim)}, {"intensity", p.intensity}};
    if (p.distant) one["distant"] = true;
    placements.push_back(one);
  }
  out["placements"] = placements;
  if (c.aimDistanceM > 0) out["aim_distance_m"] = c.aimDistanceM;
  if (c.calibration) {
    const CameraCalibration& k = *c.calibration;
    json vps = json::array();
    for (const auto& vp : k.acceptedVps) vps.push_back(vpJson(vp));
    json rows = json::array();
    for (int r = 0; r < 3; ++r) rows.push_back(vectorJson(k.rotation.row(r).transpose()));
    json cal = {{"vps", vps}, {"focal_px", k.focalPx}, {"principal_point", {k.cx, k.cy}},
                {"image_size", {k.width, k.height}}, {"rotation", rows}};
    if (k.heightM) cal["camera_height_m"] = *k.heightM;
    if (!k.acceptedBy.empty()) cal["accepted_by"] = k.acceptedBy;
    if (!k.acceptedAt.empty()) cal["accepted_at"] = k.acceptedAt;
    out["calibration"] = cal;
  }
  if (!c.zonesFile.empty()) out["zones_file"] = c.zonesFile;
  if (c.depth) {
    const DepthConfig& d = *c.depth;
    json depth = {{"kind", d.kind}, {"fps", d.fps}, {"loop", d.loop}};
    if (!d.path.empty()) depth["path"] = d.path;
    if (d.intrinsics) {
      const auto& k = *d.intrinsics;
      depth["intrinsics"] = {{"fx", k[0]}, {"fy", k[1]}, {"cx", k[2]}, {"cy", k[3]},
                             {"width", static_cast<int>(k[4])}, {"height", static_cast<int>(k[5])}};
    }
    if (d.rotation) {
      json rows = json::array();
      for (int r = 0; r < 3; ++r) rows.push_back(vectorJson(d.rotation->row(r).transpose()));
      depth["rotation"] = rows;
    }
    if (d.translation) depth["translation_m"] = vectorJson(*d.translation);
    out["depth"] = depth;
  }
  return out;
}

}  // namespace

const char* toString(SourceKind kind) {
  switch (kind) {
    case SourceKind::Sim: return "sim";
    case SourceKind::Usb: return "usb";
    case SourceKind::Url: return "url";
    case SourceKind::VideoFile: return "file";
    case SourceKind::Folder: return "folder";
  }
  return "sim";
}

const char* toString(LightsKind kind) {
  switch (kind) {
    case LightsKind::Sim: return "sim";
    case LightsKind::Dcttech: return "dcttech";
    case LightsKind::None: return "none";
  }
  return "none";
}

std::string CameraSourceConfig::describe() const {
  switch (kind) {
    case SourceKind::Sim: return "sim " + sim.scene + " seed " + std::to_string(sim.seed);
    case SourceKind::Usb: return "usb " + std::to_string(usbIndex);
    default: return location;
  }
}

CameraCalibration CameraCalibration::scaledTo(int w, int h) const {
  checkInput(width > 0 && height > 0 && w > 0 && h > 0, "a calibration needs an image size");
  const double sx = static_cast<double>(w) / width, sy = static_cast<double>(h) / height;
  checkInput(std::abs(sx / sy - 1.0) <= 0.01, "the calibration is for " + std::to_string(width) + "x" +
                                                  std::to_string(height) + " pictures, not " + std::to_string(w) +
                                                  "x" + std::to_string(h) + " (another aspect ratio)");
  CameraCalibration c = *this;
  // Pixel centres: x' + 0.5 = s (x + 0.5).
  c.focalPx = focalPx * sx;
  c.cx = (cx + 0.5) * sx - 0.5;
  c.cy = (cy + 0.5) * sy - 0.5;
  for (auto& vp : c.acceptedVps)
    if (!vp.atInfinity()) {
      vp.x = (vp.x + 0.5) * sx - 0.5;
      vp.y = (vp.y + 0.5) * sy - 0.5;
    }
  c.width = w;
  c.height = h;
  return c;
}

int CameraConfig::lightCount() const {
  switch (lights.kind) {
    case LightsKind::Sim: return static_cast<int>(std::max<std::size_t>(2, placements.size()));
    case LightsKind::Dcttech: return static_cast<int>(lights.relays.size());
    case LightsKind::None: return 0;
  }
  return 0;
}

std::vector<std::string> StationConfig::cameraProblems(std::size_t index) const {
  std::vector<std::string> out;
  if (index >= cameras.size()) return out;
  const CameraConfig& c = cameras[index];
  const std::string who = "camera \"" + c.name + "\": ";
  if (c.lights.kind == LightsKind::Dcttech) {
    if (c.lights.relays.size() < 2)
      out.push_back(who + "the relay board needs a relay for each of at least two lights");
    std::set<int> seen;
    for (std::size_t k = 0; k < c.lights.relays.size(); ++k)
      if (!seen.insert(c.lights.relays[k]).second)
        out.push_back(who + "relay " + std::to_string(c.lights.relays[k]) + " is given to two lights (light " +
                      std::to_string(k + 1) + " and an earlier one)");
  }
  if (c.depth && c.depth->kind == "sim" && (c.source.kind != SourceKind::Sim || !c.source.sim.depthMount))
    out.push_back(who + "a simulated depth sensor needs a simulated camera hung for it (source depth_mount)");
  const int lights = c.lightCount();
  if (lights > 0 && static_cast<int>(c.placements.size()) < lights)
    for (int k = static_cast<int>(c.placements.size()); k < lights; ++k)
      out.push_back(who + "light " + std::to_string(k + 1) + " has no position (enter where it hangs, in metres)");
  if (lights > 0 && static_cast<int>(c.placements.size()) > lights)
    out.push_back(who + std::to_string(c.placements.size()) + " light positions for " + std::to_string(lights) +
                  " lights");
  if (c.calibration && c.source.kind == SourceKind::Sim) {
    try {
      c.calibration->scaledTo(c.source.sim.width, c.source.sim.height);
    } catch (const InputError& e) {
      out.push_back(who + e.what());
    }
  }
  return out;
}

std::vector<std::string> StationConfig::problems() const {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < cameras.size(); ++k)
    for (auto& p : cameraProblems(k)) out.push_back(std::move(p));
  return out;
}

const CameraConfig* StationConfig::camera(const std::string& name) const {
  for (const auto& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

StationConfig parseStationConfig(const std::string& text, const std::string& origin) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(origin + ": not a station file (JSON error at byte " + std::to_string(e.byte) + ")");
  } catch (const json::exception& e) {
    // out_of_range for a number too large for a double (the station file fuzz target found it).
    throw InputError(origin + ": not a station file (" + e.what() + ")");
  }
  const Node root(doc, origin, "");
  if (!doc.is_object()) root.fail("not a station file (the top level must be an object)");
  const long long version = root["version"].integer(1, 1000000);
  if (version > StationConfig::kVersion)
    root.fail("written by a newer Vigil (station file version " + std::to_string(version) + ", this Vigil reads " +
              std::to_string(StationConfig::kVersion) + "); nothing was changed");
  root.requireObject({"version", "name", "cameras"});
  StationConfig config;
  if (root.has("name")) config.name = root["name"].text();
  std::set<std::string> names;
  for (const Node& c : root["cameras"].array()) {
    config.cameras.push_back(parseCamera(c));
    if (!names.insert(config.cameras.back().name).second)
      c["name"].fail("two cameras are called \"" + config.cameras.back().name + "\"");
  }
  if (config.cameras.empty()) root["cameras"].fail("a station needs at least one camera");
  return config;
}

StationConfig loadStationConfig(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read station file \"" + path + "\": no such file or not readable");
  std::ostringstream text;
  text << in.rdbuf();
  StationConfig config = parseStationConfig(text.str(), "station file \"" + path + "\"");
  config.path = path;
  return config;
}

std::string stationConfigJson(const StationConfig& config) {
  json cameras = json::array();
  for (const auto& c : config.cameras) cameras.push_back(cameraJson(c));
  json doc = {{"version", StationConfig::kVersion}, {"name", config.name}, {"cameras", cameras}};
  return doc.dump(2) + "\n";
}

void saveStationConfig(const StationConfig& config, const std::string& path) {
  writeFileAtomically(path, stationConfigJson(config));
}

}  // namespace vigil::hw
