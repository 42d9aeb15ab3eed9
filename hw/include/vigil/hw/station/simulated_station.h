#pragma once
// The built-in simulated station as a station configuration, commissioned the way a
// technician commissions a real one:
//  - the lights' positions and aims as mounted on the simulated rig (a technician measures
//    them with a tape);
//  - the calibration from the camera's own picture: VPs detected, the best orthogonal pair
//    accepted (calibrateFromDetectedVps), the station pose from it;
//  - the camera height as a tape gives it (the simulated camera's, to the centimetre);
//  - the aim distance: where the lights point, along the optical axis.
// The analysis then reads only this configuration, never the simulator's truth.

#include <cstdint>
#include <string>

#include "vigil/hw/station/station_config.h"

namespace vigil::hw {

struct SimulatedStationRequest {
  std::string scene = "station";
  std::uint32_t seed = 1;
  int cameras = 3;  // 1..16: platform k is seed + k - 1
  int width = 640, height = 480;
  double fps = 15.0;
  bool calibrate = true;  // false: an uncommissioned station (no calibration)
};

// Throws InputError for an unknown scene or a count out of range.
StationConfig simulatedStation(const SimulatedStationRequest& request);

// Commissions one simulated camera entry (placements, calibration, height, aim) from its
// own scene; the entry's source must be Sim. Leaves the calibration unset when no
// orthogonal VP pair is found in the picture.
void commissionSimulatedCamera(CameraConfig& camera, bool calibrate = true);

}  // namespace vigil::hw
