#pragma once
// What the 3D view draws (CloudView3D, cloud_view_3d.h): points with their colours,
// outlines, arrows and the camera's frustum. Plain data, apart from VTK, so that the app
// builds its scenes (and says why it cannot draw them) in a build without the 3D view.

#include <QColor>
#include <array>
#include <cstdint>
#include <vector>

namespace vigil::widgets {

struct CloudScene {
  using Point = std::array<float, 3>;
  // Points in the depth camera's Vigil frame (x right, y up, z towards the viewer), metres,
  // with one RGB colour each.
  std::vector<Point> points;
  std::vector<std::array<std::uint8_t, 3>> colours;
  struct Polyline {
    std::vector<Point> points;
    bool closed = true;
    QColor colour = Qt::white;
  };
  std::vector<Polyline> outlines;  // e.g. the planes' regions
  struct Arrow {
    Point origin{}, direction{};  // direction: unit
    float length = 0.3f;
    QColor colour = Qt::white;
  };
  std::vector<Arrow> arrows;  // e.g. the planes' normals, or needles
  // The camera's frustum: its centre, then the four corners of the far rectangle in image
  // order (top left, top right, bottom right, bottom left). Empty: none.
  std::vector<Point> frustum;
};

}  // namespace vigil::widgets
