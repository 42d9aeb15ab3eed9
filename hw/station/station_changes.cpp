#include "vigil/hw/station/station_changes.h"

#include <algorithm>
#include <sstream>

namespace vigil::hw {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << (v == 0 ? 0.0 : v);  // never "-0"
  return s.str();
}

std::string lightsText(const LightsConfig& l) {
  std::string text = toString(l.kind);
  if (l.kind == LightsKind::Dcttech) text += l.serial.empty() ? " (the only board)" : " serial " + l.serial;
  return text;
}

std::string sourceText(const CameraSourceConfig& s) {
  std::string text = std::string(toString(s.kind)) + " " + s.describe();
  if (s.kind == SourceKind::Sim) {
    text += ", " + std::to_string(s.sim.width) + "x" + std::to_string(s.sim.height);
    if (s.sim.deliveryDelayFrames > 0) text += ", " + std::to_string(s.sim.deliveryDelayFrames) + " frames late";
  }
  return text;
}

std::string vpsText(const std::vector<VanishingPoint>& vps) {
  std::string text;
  for (const VanishingPoint& v : vps) {
    if (!text.empty()) text += ", ";
    text += std::string(toString(v.label)) + " (" + number(v.x) + ", " + number(v.y) + (v.atInfinity() ? ", at infinity)" : ")");
  }
  return text.empty() ? "none" : text;
}

std::string rotationText(const Eigen::Matrix3d& r) {
  std::string text = "[";
  for (int k = 0; k < 3; ++k) text += (k ? ", " : "") + vectorText(r.col(k));
  return text + "]";
}

}  // namespace

std::string vectorText(const Eigen::Vector3d& v) {
  return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
}

std::string calibrationText(const std::optional<CameraCalibration>& c) {
  if (!c) return "none";
  std::string text = "f " + number(c->focalPx) + " px, principal point (" + number(c->cx) + ", " + number(c->cy) +
                     "), " + std::to_string(c->width) + "x" + std::to_string(c->height) + ", height " +
                     (c->heightM ? number(*c->heightM) + " m" : std::string("unknown")) + ", " +
                     std::to_string(c->acceptedVps.size()) + " VPs";
  if (!c->acceptedBy.empty()) text += ", by " + c->acceptedBy;
  return text;
}

std::vector<StationChange> cameraChanges(const CameraConfig& a, const CameraConfig& b) {
  std::vector<StationChange> out;
  const std::string cam = "cam " + b.name + ": ";
  auto add = [&](const std::string& what, const std::string& before, const std::string& after) {
    if (before != after) out.push_back({cam + what, before, after});
  };
  add("name", a.name, b.name);
  add("source", sourceText(a.source), sourceText(b.source));
  add("frame rate", number(a.source.fps) + " fps", number(b.source.fps) + " fps");
  add("lights", lightsText(a.lights), lightsText(b.lights));
  const std::size_t relays = std::max(a.lights.relays.size(), b.lights.relays.size());
  for (std::size_t k = 0; k < relays; ++k) {
    auto relay = [k](const LightsConfig& l) {
      return k < l.relays.size() ? "relay " + std::to_string(l.relays[k]) : std::string("none");
    };
    add("light " + std::to_string(k + 1) + " relay", relay(a.lights), relay(b.lights));
  }
  const std::size_t lights = std::max(a.placements.size(), b.placements.size());
  for (std::size_t k = 0; k < lights; ++k) {
    const std::string light = "light " + std::to_string(k + 1) + " ";
    const bool inA = k < a.placements.size(), inB = k < b.placements.size();
    auto text = [](bool in, const auto& f) { return in ? f() : std::string("none"); };
    add(light + "position", text(inA, [&] { return vectorText(a.placements[k].position); }),
        text(inB, [&] { return vectorText(b.placements[k].position); }));
    add(light + "aim", text(inA, [&] { return vectorText(a.placements[k].aim); }),
        text(inB, [&] { return vectorText(b.placements[k].aim); }));
    add(light + "intensity", text(inA, [&] { return number(a.placements[k].intensity); }),
        text(inB, [&] { return number(b.placements[k].intensity); }));
  }
  add("settle time", std::to_string(a.settleMs) + " ms", std::to_string(b.settleMs) + " ms");
  add("watchdog", std::to_string(a.watchdogMs) + " ms", std::to_string(b.watchdogMs) + " ms");
  add("aim distance", number(a.aimDistanceM) + " m", number(b.aimDistanceM) + " m");
  add("calibration", calibrationText(a.calibration), calibrationText(b.calibration));
  if (a.calibration && b.calibration) {
    add("calibration VPs", vpsText(a.calibration->acceptedVps), vpsText(b.calibration->acceptedVps));
    add("calibration rotation", rotationText(a.calibration->rotation), rotationText(b.calibration->rotation));
  }
  add("zones file", a.zonesFile.empty() ? "none" : a.zonesFile, b.zonesFile.empty() ? "none" : b.zonesFile);
  return out;
}

std::vector<StationChange> stationChanges(const StationConfig& a, const StationConfig& b) {
  std::vector<StationChange> out;
  if (a.name != b.name) out.push_back({"station name", a.name, b.name});
  const std::size_t n = std::max(a.cameras.size(), b.cameras.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (k >= a.cameras.size()) {
      out.push_back({"cam " + b.cameras[k].name, "none", "added (" + b.cameras[k].source.describe() + ")"});
    } else if (k >= b.cameras.size()) {
      out.push_back({"cam " + a.cameras[k].name, a.cameras[k].source.describe(), "removed"});
    } else {
      for (StationChange& c : cameraChanges(a.cameras[k], b.cameras[k])) out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace vigil::hw
