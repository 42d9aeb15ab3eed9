#pragma once
// Station configurations of simulated cameras for the GUI tests: a lab scene (board, knife,
// umbrella: distant lights, no floor) stays uncalibrated, as a technician would leave it; the
// station scene is commissioned from its own pictures unless `calibrate` is false.

#include <string>

#include "vigil/hw/station/simulated_station.h"

namespace vigil::test {

inline hw::StationConfig simStation(const std::string& scene, unsigned seed, int width = 640, int height = 480,
                                    double fps = 15.0, int cameras = 1, bool calibrate = false) {
  hw::SimulatedStationRequest r;
  r.scene = scene;
  r.seed = seed;
  r.width = width;
  r.height = height;
  r.fps = fps;
  r.cameras = cameras;
  r.calibrate = calibrate;
  return hw::simulatedStation(r);
}

}  // namespace vigil::test
