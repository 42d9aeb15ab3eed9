#include "depth_scene.h"

#include <array>

namespace vigil::gui {

QColor planeColour(int plane) {
  static const std::array<QColor, 10> kColours = {
      QColor(230, 25, 75), QColor(60, 180, 75),  QColor(255, 225, 25), QColor(0, 130, 200),  QColor(245, 130, 48),
      QColor(145, 30, 180), QColor(70, 240, 240), QColor(240, 50, 230), QColor(210, 245, 60), QColor(250, 190, 212)};
  return plane < 0 ? QColor(128, 128, 128) : kColours[static_cast<std::size_t>(plane) % kColours.size()];
}

widgets::CloudScene depthScene(const std::vector<Eigen::Vector3f>& points, const planes::PlaneResult& result,
                               const FrustumIntrinsics& camera) {
  widgets::CloudScene scene;
  scene.points.reserve(points.size());
  scene.colours.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    scene.points.push_back({points[i].x(), points[i].y(), points[i].z()});
    const QColor c = planeColour(i < result.labels.size() ? result.labels[i] : -1);
    scene.colours.push_back({static_cast<std::uint8_t>(c.red()), static_cast<std::uint8_t>(c.green()),
                             static_cast<std::uint8_t>(c.blue())});
  }
  for (const planes::RegionOutline& o : planes::regionOutlines(points, result)) {
    widgets::CloudScene::Polyline line;
    line.colour = planeColour(o.plane).lighter(140);
    for (const Eigen::Vector3d& c : o.corners)
      line.points.push_back({static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())});
    scene.outlines.push_back(std::move(line));
  }
  for (std::size_t p = 0; p < result.planes.size(); ++p) {
    const planes::Plane& plane = result.planes[p];
    if (plane.regions.empty()) continue;
    const Eigen::Vector3d& c = plane.regions.front().centre;
    scene.arrows.push_back({{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())},
                            {static_cast<float>(plane.a), static_cast<float>(plane.b), static_cast<float>(plane.c)},
                            0.5f,
                            planeColour(static_cast<int>(p))});
  }
  if (camera.width > 0 && camera.fx > 0 && camera.fy > 0) {
    // The image's corners at 0.5 m in front of the camera (Vigil frame: z towards the viewer).
    const float z = 0.5f;
    auto corner = [&](double u, double v) {
      return widgets::CloudScene::Point{static_cast<float>((u - camera.cx) * z / camera.fx),
                                        static_cast<float>(-(v - camera.cy) * z / camera.fy), -z};
    };
    const double w = camera.width - 1, h = camera.height - 1;
    scene.frustum = {{0, 0, 0}, corner(0, 0), corner(w, 0), corner(w, h), corner(0, h)};
  }
  return scene;
}

}  // namespace vigil::gui
