#pragma once
// A camera's zones file as its station entry names it (zones_file): a path relative to the
// station file's folder, or absolute. Qt-free, so `vigil-cli station check` and the
// workstation find the same file.

#include <string>
#include <vector>

#include "vigil/hw/station/station_config.h"

namespace vigil::hw {

// The file camera `camera` of `station` names, resolved against the station file's folder
// (the working folder when the station was not read from a file); empty when it names none.
std::string resolvedZonesFile(const StationConfig& station, const CameraConfig& camera);

// Why the zones file camera `index` names cannot be used, one line naming the camera and
// the file: it does not exist, is not a valid zones file (the engine's reason), or was drawn
// on a picture of another shape than the camera's (when the station knows its size). Empty
// when the camera names no file or its file is good.
std::string zonesFileProblem(const StationConfig& station, std::size_t index);
// zonesFileProblem of every camera, the empty ones left out.
std::vector<std::string> zonesFileProblems(const StationConfig& station);

}  // namespace vigil::hw
