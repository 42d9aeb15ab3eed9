#pragma once
// Shared by the scene builders (sim_scene.cpp, sim_furniture.cpp, sim_people.cpp); not part
// of the API.

#include <memory>
#include <random>
#include <vector>

#include "vigil/hw/sim/sim_scene.h"

namespace vigil::sim {

// The station's world: X across the track towards the platform's back wall, Y along the
// track away from the camera, Z up; the platform edge is the plane X = 0.
inline constexpr double kPlatformHeight = 1.1;
inline constexpr double kBandInner = 0.1, kBandOuter = 0.7;  // yellow band, metres from the edge
inline constexpr double kLength = 95.0;
// Object id of the station's first walking person; the others follow it.
inline constexpr int kFirstWalker = 30;

template <typename P>
int addSolid(Scene& scene, std::unique_ptr<P> prim, int id, const Material& material) {
  prim->objectId = id;
  prim->material = material;
  return scene.add(std::move(prim));
}

// The rig of every scene: lights around the camera (the first two left and right of it, as
// the thesis's rig), near lights aimed at aimVigil (Vigil camera frame) or distant ones.
LightRig cameraLightRig(const SceneOptions& o, double halfBaseline, const Eigen::Vector3d& aimVigil,
                        bool nearLights, double intensity);

// The vanishing points of the world's axes: Y (labelled `alongY`: the tracks at the station),
// X (horizontal) and Z (vertical), in that order.
void addWorldAxisVps(SimScene& s, VpLabel alongY);

// A random plain colour with a plaid, striped or noisy texture (people's clothes).
Material clothing(std::mt19937& rng);

// A standing person (legs, arms, torso, head) of `height` m on the foot point, turned by yaw
// (rad) about the world's Z axis.
void addPerson(Scene& scene, const Eigen::Vector3d& foot, double yaw, int id,
               const Material& clothes, double height);

// The names of the station's walking people, by object id.
std::vector<ObjectInfo> walkerNames(std::uint32_t seed);

// The furniture scene (sim_scene.h).
SimScene buildFurniture(const SceneOptions& o);

}  // namespace vigil::sim
