#pragma once
// Realistic demo incidents rendered by the simulated station, for `vigil-cli incidents demo`
// and `vigil --view review --demo`: the station's views in turn (a person holding a knife,
// one holding an umbrella, the platform camera), normals from photometric stereo and the
// verdict of the classifier on the operator's rectangle (the held item with a 20 % margin).
// The scene's ground-truth label goes into the notes, never into the verdict. Plain C++.

#include <cstdint>
#include <string>

#include "vigil/classify/object_classifier.h"
#include "vigil/incidents/incident.h"

namespace vigil::app {

struct DemoIncidentOptions {
  std::uint32_t firstSeed = 1;
  int width = 320, height = 240;
  std::string camera = "sim-station-1";
  // The object tree for the object class (not owned; null: the incidents have none).
  const ObjectClassifier* classifier = nullptr;
};

// The `index`-th demo incident (scene kind index % 3, seed firstSeed + index). Throws
// InputError for a frame size outside 64×48 .. 4096×4096.
incidents::NewIncident makeDemoIncident(int index, const DemoIncidentOptions& options);

}  // namespace vigil::app
