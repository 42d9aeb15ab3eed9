#pragma once
// Shared by the scene builders (sim_scene.cpp, sim_furniture.cpp); not part of the API.

#include "vigil/hw/sim/sim_scene.h"

namespace vigil::sim {

// The rig of every scene: lights around the camera (the first two left and right of it, as
// the thesis's rig), near lights aimed at aimVigil (Vigil camera frame) or distant ones.
LightRig cameraLightRig(const SceneOptions& o, double halfBaseline, const Eigen::Vector3d& aimVigil,
                        bool nearLights, double intensity);

// The vanishing points of the world's axes: Y (labelled `alongY`: the tracks at the station),
// X (horizontal) and Z (vertical), in that order.
void addWorldAxisVps(SimScene& s, VpLabel alongY);

// The furniture scene (sim_scene.h).
SimScene buildFurniture(const SceneOptions& o);

}  // namespace vigil::sim
