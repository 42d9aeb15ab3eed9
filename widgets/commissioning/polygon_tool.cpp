#include "vigil/widgets/commissioning/polygon_tool.h"

#include "vigil/widgets/camera/camera_view.h"

#include <QKeyEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace vigil::widgets {

PolygonTool::PolygonTool(QObject* parent) : CameraTool(parent) {}

void PolygonTool::setImageSize(const QSize& size) {
  if (size == imageSize_) return;
  imageSize_ = size;
  if (drawing()) cancel();  // vertices of another picture size mean nothing here
}

QPointF PolygonTool::clampedToImage(const QPointF& p) const {
  if (imageSize_.isEmpty()) return p;
  return {std::clamp(p.x(), 0.0, static_cast<double>(imageSize_.width())),
          std::clamp(p.y(), 0.0, static_cast<double>(imageSize_.height()))};
}

void PolygonTool::mousePress(const CameraToolEvent& event) {
  if (event.button != Qt::LeftButton) return;
  if (vertices_.size() >= 3) {
    const QPointF d = event.widgetPos - firstWidget_;
    if (std::hypot(d.x(), d.y()) <= kCloseDistance) {
      finish();
      return;
    }
  }
  const QPointF p = clampedToImage(event.imagePos);
  // A double click arrives as a second press on the same spot: it closes the polygon.
  if (!vertices_.isEmpty() && std::hypot(p.x() - vertices_.last().x(), p.y() - vertices_.last().y()) < 0.5) {
    finish();
    return;
  }
  if (vertices_.isEmpty()) {
    firstWidget_ = event.widgetPos;
    emit messageEmitted(tr("Click the next corner; Enter or a click on the first corner closes the zone, "
                           "Backspace removes a corner, Esc abandons it"));
  }
  vertices_.append(p);
  pointer_ = p;
  pointerKnown_ = true;
  emit verticesChanged(static_cast<int>(vertices_.size()));
  emit overlayChanged();
}

void PolygonTool::mouseMove(const CameraToolEvent& event) {
  pointer_ = clampedToImage(event.imagePos);
  pointerKnown_ = true;
  if (drawing()) emit overlayChanged();
}

bool PolygonTool::keyPress(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
      if (!drawing()) return false;
      finish();
      return true;
    case Qt::Key_Backspace:
      if (!drawing()) return false;
      vertices_.removeLast();
      emit verticesChanged(static_cast<int>(vertices_.size()));
      emit overlayChanged();
      return true;
    case Qt::Key_Escape:
      if (!drawing()) return false;
      cancel();
      return true;
    default:
      return false;
  }
}

void PolygonTool::finish() {
  if (vertices_.size() < 3) {
    emit messageEmitted(tr("A zone needs at least 3 corners"));
    return;
  }
  const QPolygonF done = vertices_;
  vertices_.clear();
  emit verticesChanged(0);
  emit overlayChanged();
  emit polygonFinished(done);
}

void PolygonTool::cancel() {
  if (!drawing()) return;
  vertices_.clear();
  emit verticesChanged(0);
  emit overlayChanged();
  emit messageEmitted(tr("Zone abandoned"));
}

void PolygonTool::paint(QPainter& painter, const CameraView& view) const {
  if (!drawing()) return;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  QPolygonF shown;
  for (const QPointF& p : vertices_) shown << view.imageToWidget(p);
  QPen outline(QColor(255, 214, 0), 2);
  painter.setPen(outline);
  painter.drawPolyline(shown);
  if (pointerKnown_) {
    QPen rubber(QColor(255, 214, 0, 180), 1, Qt::DashLine);
    painter.setPen(rubber);
    painter.drawLine(shown.last(), view.imageToWidget(pointer_));
    if (vertices_.size() >= 2) painter.drawLine(view.imageToWidget(pointer_), shown.first());
  }
  painter.setPen(QPen(Qt::black, 1));
  painter.setBrush(QColor(255, 214, 0));
  for (const QPointF& p : shown) painter.drawEllipse(p, 3.5, 3.5);
  painter.restore();
}

}  // namespace vigil::widgets
