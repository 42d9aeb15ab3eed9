#pragma once
// The polygon tool of the camera view (a QGIS-style digitising tool), for the technician
// who outlines a danger zone:
//   - each left click adds a vertex (image pixels, clamped to the image); the edge to the
//     pointer follows the mouse;
//   - Enter, a double click, or a click on the first vertex closes the polygon (at least
//     3 vertices) and emits polygonFinished();
//   - Backspace removes the last vertex; Esc abandons the polygon.
// The tool only collects points: whether the polygon is a valid zone (simple, non-zero area)
// is the engine's decision (zones::CameraZones::check), reported by the app.

#include "vigil/widgets/camera/camera_tool.h"

#include <QPolygonF>
#include <QSize>

namespace vigil::widgets {

class PolygonTool : public CameraTool {
  Q_OBJECT

 public:
  // A click closer than this to the first vertex (widget pixels) closes the polygon.
  static constexpr double kCloseDistance = 8.0;

  explicit PolygonTool(QObject* parent = nullptr);

  // The vertices placed so far (image pixels).
  QPolygonF vertices() const { return vertices_; }
  bool drawing() const { return !vertices_.isEmpty(); }

  void setImageSize(const QSize& size) override;
  void mousePress(const CameraToolEvent& event) override;
  void mouseMove(const CameraToolEvent& event) override;
  bool keyPress(QKeyEvent* event) override;
  void paint(QPainter& painter, const CameraView& view) const override;

  // Closes the polygon as Enter does (ignored with fewer than 3 vertices).
  void finish();
  // Abandons the polygon as Esc does.
  void cancel();

 signals:
  // A closed polygon of >= 3 vertices, image pixels.
  void polygonFinished(const QPolygonF& polygon);
  // The vertex list changed (a vertex added or removed, the polygon finished or abandoned).
  void verticesChanged(int count);

 private:
  QPointF clampedToImage(const QPointF& p) const;

  QSize imageSize_;
  QPolygonF vertices_;
  QPointF pointer_;       // image pixels
  QPointF firstWidget_;   // the first vertex where it was clicked, widget pixels
  bool pointerKnown_ = false;
};

}  // namespace vigil::widgets
