#pragma once
// The simulated station's scenes with their exact ground truth (Vigil's `synthetic.h`):
//  - board:    a textured board facing the camera with a raised half-cylinder, prism and
//              cuboid (the thesis's shape templates);
//  - knife, umbrella: a clothed torso in front of a tiled wall holding a knife blade or a
//              folded umbrella at a given angle;
//  - station:  a platform in perspective with the yellow safety band, the track bed with
//              rails and sleepers, poles, benches, walking people and a person holding an
//              item.
// Deterministic for a given seed (and time, for the walking people).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vigil/core/vanishing_point.h"
#include "vigil/geometry/pinhole_camera.h"
#include "vigil/hw/sim/renderer.h"
#include "vigil/hw/sim/scene.h"

namespace vigil::sim {

enum class SceneKind { Board, Knife, Umbrella, Station };

const char* toString(SceneKind kind);
// Throws InputError naming the known scenes when name is not one of them.
SceneKind sceneKindFromString(const std::string& name);

struct SceneOptions {
  SceneKind kind = SceneKind::Station;
  std::uint32_t seed = 1;
  // Angle of the held item's (or the board shapes') axis in the image, degrees
  // counter-clockwise from the vertical. Unset: 0 for board/knife/umbrella, drawn from the
  // seed for the station.
  std::optional<double> angleDeg;
  int width = 1280;
  int height = 960;
  int lightCount = 2;               // 2..8
  std::optional<bool> nearLights;   // unset: near for the station, distant otherwise
  double ambient = 0.2;             // fraction of full scale
  double noiseSigma = 2.0;          // grey levels
  double timeSeconds = 0.0;         // station: where the walking people are
  std::string item;                 // station: "knife" or "umbrella"; empty: from the seed

  // Throws InputError with the offending value.
  void check() const;
};

// An item whose shape the product analyses, in the ground truth.
struct ItemTruth {
  int objectId = 0;
  std::string label;         // knife, umbrella, half-cylinder, prism, cuboid
  double angleDeg = 0.0;     // axis in the image, counter-clockwise from vertical
  Eigen::Vector3d centre;    // Vigil camera frame, m
  Eigen::Vector3d axis;      // Vigil camera frame, unit
};

// A person in the scene (station), for zone and tracking ground truth.
struct PersonTruth {
  int objectId = 0;
  Eigen::Vector3d foot;  // world, m
  bool walking = false;
};

struct SimScene {
  SceneOptions options;
  Scene scene;    // everything that stands still
  Scene walkers;  // station: the walking people at options.timeSeconds (else empty)
  PinholeCamera camera;
  LightRig rig;
  SensorModel sensor;
  std::vector<ItemTruth> items;
  std::vector<PersonTruth> people;
  std::vector<VanishingPoint> vps;
  // Station only: the yellow band's outline on the platform (world, m), near to far.
  std::vector<Eigen::Vector3d> bandOutline;
};

// Builds a scene. Throws InputError on invalid options.
SimScene buildScene(const SceneOptions& options);

// Station: the walking people of a scene built with `options`, at time t (s), and their
// ground truth. Cheap: the live stream calls it for every frame.
Scene buildWalkers(const SceneOptions& options, double t, std::vector<PersonTruth>* people);

}  // namespace vigil::sim
