#pragma once
// The Depth tab's 3D scene from the engine's results (wiring, nothing computed here): the
// cloud coloured by plane (grey: no plane), each region's outline, each plane's normal as an
// arrow from its largest region's centre, and the depth camera's frustum from its intrinsics.

#include <Eigen/Core>
#include <vector>

#include "vigil/planes/plane_extraction.h"
#include "vigil/widgets/depth/cloud_scene.h"

namespace vigil::gui {

struct FrustumIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;  // 0: no frustum
};

widgets::CloudScene depthScene(const std::vector<Eigen::Vector3f>& points, const planes::PlaneResult& planes,
                               const FrustumIntrinsics& camera);

// The plane's colour in the scene (the same as `vigil-cli planes --out`).
QColor planeColour(int plane);

}  // namespace vigil::gui
