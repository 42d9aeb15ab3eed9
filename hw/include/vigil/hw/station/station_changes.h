#pragma once
// What changed between two versions of a station configuration, field by field and in
// words, for the audit trail of a technician's save ("cam platform 1: light 2 position:
// (0.8, 0.1, 0) -> (0.9, 0.1, 0)"). Qt-free, so the CLI and the GUI word a change alike.

#include <string>
#include <vector>

#include "vigil/hw/station/station_config.h"

namespace vigil::hw {

struct StationChange {
  std::string what;    // "cam platform 1: light 2 position"
  std::string before;  // "(0.8, 0.1, 0)"; "none" for what did not exist
  std::string after;
};

// Every field that differs, cameras matched by position (a renamed camera is one change of
// its name); a camera added or removed is one change. Empty when nothing differs.
std::vector<StationChange> stationChanges(const StationConfig& before, const StationConfig& after);
// The changes of one camera entry, each `what` starting with "cam <name>: ".
std::vector<StationChange> cameraChanges(const CameraConfig& before, const CameraConfig& after);

// "(0.8, 0.1, 0)": the shortest decimal form of each coordinate (up to 6 significant digits).
std::string vectorText(const Eigen::Vector3d& v);
// "f 612.3 px, principal point (319.5, 239.5), height 3.1 m, 2 VPs, by tech" or "none".
std::string calibrationText(const std::optional<CameraCalibration>& calibration);

}  // namespace vigil::hw
