#pragma once
// The simulated station's scenes with their exact ground truth (Vigil's `synthetic.h`):
//  - board:    a textured board facing the camera with a raised half-cylinder, prism and
//              cuboid (the thesis's shape templates);
//  - knife, umbrella: a clothed torso in front of a tiled wall holding a knife blade or a
//              folded umbrella at a given angle;
//  - station:  a platform in perspective with the yellow safety band, the track bed with
//              rails and sleepers, poles, benches, walking people and a person holding an
//              item;
//  - furniture: a covered platform with a bus shelter (glass panels in a metal frame under a
//              roof), a dustbin and a bench at seeded distances (3-15 m; the shelter from
//              5 m, so that it fits the frame), turns, colours and rig intensity; the camera
//              and the long-range two-light rig aim at one of them, the target (the object
//              tree's training scenes for the station's furniture).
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

enum class SceneKind { Board, Knife, Umbrella, Station, Furniture };

const char* toString(SceneKind kind);
// Throws InputError naming the known scenes when name is not one of them.
SceneKind sceneKindFromString(const std::string& name);

struct SceneOptions {
  SceneKind kind = SceneKind::Station;
  std::uint32_t seed = 1;
  // Angle of the held item's (or the board shapes') axis in the image, degrees
  // counter-clockwise from the vertical. Unset: 0 for board/knife/umbrella, drawn from the
  // seed for the station. Furniture: the target's turn about the vertical (0: facing the
  // camera); unset: drawn from the seed.
  std::optional<double> angleDeg;
  int width = 1280;
  int height = 960;
  int lightCount = 2;               // 2..8
  std::optional<bool> nearLights;   // unset: near for the station, distant otherwise
  double ambient = 0.2;             // fraction of full scale
  double noiseSigma = 2.0;          // grey levels
  double timeSeconds = 0.0;         // station: where the walking people are
  // Station: "knife" or "umbrella"; furniture: the target, "bench", "shelter" or "dustbin".
  // Empty: from the seed.
  std::string item;

  // Throws InputError with the offending value.
  void check() const;
};

// An item whose shape the product analyses, in the ground truth.
struct ItemTruth {
  int objectId = 0;
  std::string label;         // knife, umbrella, half-cylinder, prism, cuboid, bench, shelter,
                             // dustbin (furniture: the target first)
  double angleDeg = 0.0;     // axis in the image, counter-clockwise from vertical
  Eigen::Vector3d centre;    // Vigil camera frame, m
  Eigen::Vector3d axis;      // Vigil camera frame, unit
};

// A person in the scene (station), for zone and tracking ground truth.
struct PersonTruth {
  int objectId = 0;
  Eigen::Vector3d foot;  // world, m
  bool walking = false;
  bool onBand = false;   // station: the foot point is on the yellow band
};

// Station: one stretch of consecutive frames during which a walking person's foot point is
// on the yellow band. lastFrame = -1 (leave = -1) when the person is still on it at the end.
struct BandVisit {
  int objectId = 0;
  long firstFrame = 0;
  double enter = 0.0;  // s, = firstFrame / fps
  long lastFrame = -1;
  double leave = -1.0;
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

// The height (world z, m) of the floor people stand on: the station's platform top; none
// for scenes without a floor of their own (board, knife, umbrella, furniture).
std::optional<double> floorLevel(SceneKind kind);

// Builds a scene. Throws InputError on invalid options.
SimScene buildScene(const SceneOptions& options);

// Station: the walking people of a scene built with `options`, at time t (s), and their
// ground truth. Cheap: the live stream calls it for every frame.
Scene buildWalkers(const SceneOptions& options, double t, std::vector<PersonTruth>* people);

// Station: whether a foot point (world, m) stands on the yellow band (world X from 0.1 to
// 0.7 m from the platform edge, on the platform).
bool onYellowBand(const Eigen::Vector3d& foot);

// Station: every visit of a walking person to the yellow band over frames k = 0 ..
// floor(seconds * fps) exposed at t = k / fps, in order of entry; empty for other scenes.
// Walkers 0 and 1 step onto the band near the camera every 24 s from t = 22 s and 34 s on
// (sim_people.cpp); the others never do.
// Station: the yellow band (widened by `margin` m on both long sides) as seen by the
// camera, from 1 m in front of it to its far end: four image points (pixels, convex, not
// clipped to the image). Empty for other scenes.
std::vector<Eigen::Vector2d> bandInImage(const SimScene& scene, double margin = 0.0);

std::vector<BandVisit> bandVisits(const SceneOptions& options, double seconds, double fps);

}  // namespace vigil::sim
