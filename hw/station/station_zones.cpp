#include "vigil/hw/station/station_zones.h"

#include <filesystem>
#include <system_error>

#include "vigil/core/error.h"
#include "vigil/zones/zone.h"

namespace vigil::hw {

namespace fs = std::filesystem;

std::string resolvedZonesFile(const StationConfig& station, const CameraConfig& camera) {
  if (camera.zonesFile.empty()) return {};
  const fs::path named(camera.zonesFile);
  if (named.is_absolute() || station.path.empty()) return named.lexically_normal().string();
  std::error_code ec;
  const fs::path folder = fs::absolute(fs::path(station.path), ec).parent_path();
  return (folder / named).lexically_normal().string();
}

namespace {

// The picture size the station knows for a camera: its simulated source's, else its
// calibration's; empty when it knows none (a real camera not yet calibrated).
cv::Size knownPictureSize(const CameraConfig& c) {
  if (c.source.kind == SourceKind::Sim) return {c.source.sim.width, c.source.sim.height};
  if (c.calibration && c.calibration->width > 0) return {c.calibration->width, c.calibration->height};
  return {};
}

}  // namespace

std::string zonesFileProblem(const StationConfig& station, std::size_t index) {
  if (index >= station.cameras.size()) return {};
  const CameraConfig& c = station.cameras[index];
  const std::string file = resolvedZonesFile(station, c);
  if (file.empty()) return {};
  const std::string who = "camera \"" + c.name + "\": zones file \"" + c.zonesFile + "\" ";
  std::error_code ec;
  if (!fs::exists(file, ec)) return who + "does not exist (looked for " + file + ")";
  if (fs::is_directory(file, ec)) return who + "is a folder, not a zones file";
  zones::CameraZones loaded;
  try {
    loaded = zones::loadZones(file);
  } catch (const std::exception& e) {
    return who + "is not a valid zones file: " + e.what();
  }
  const cv::Size size = knownPictureSize(c);
  if (!size.empty() && loaded.imageSize != size) {
    try {
      loaded.scaledTo(size);
    } catch (const InputError& e) {
      return who + "was drawn on a picture of another shape than the camera's " + std::to_string(size.width) + "x" +
             std::to_string(size.height) + ": " + e.what();
    }
  }
  return {};
}

std::vector<std::string> zonesFileProblems(const StationConfig& station) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < station.cameras.size(); ++k) {
    std::string p = zonesFileProblem(station, k);
    if (!p.empty()) out.push_back(std::move(p));
  }
  return out;
}

}  // namespace vigil::hw
