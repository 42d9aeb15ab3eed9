#include "vigil/widgets/commissioning/line_tool.h"

#include "vigil/widgets/camera/camera_view.h"

#include <QKeyEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace vigil::widgets {

LineTool::LineTool(QObject* parent) : CameraTool(parent) {}

void LineTool::setImageSize(const QSize& size) {
  if (size == imageSize_) return;
  imageSize_ = size;
  dragging_ = false;
  if (!lines_.isEmpty()) clear();  // lines of another picture mean nothing here
}

void LineTool::clear() {
  lines_.clear();
  dragging_ = false;
  emit linesChanged(lines_);
  emit overlayChanged();
}

QPointF LineTool::clampedToImage(const QPointF& p) const {
  if (imageSize_.isEmpty()) return p;
  return {std::clamp(p.x(), 0.0, static_cast<double>(imageSize_.width())),
          std::clamp(p.y(), 0.0, static_cast<double>(imageSize_.height()))};
}

void LineTool::mousePress(const CameraToolEvent& event) {
  if (event.button != Qt::LeftButton) return;
  dragging_ = true;
  start_ = end_ = clampedToImage(event.imagePos);
  startWidget_ = event.widgetPos;
  emit overlayChanged();
}

void LineTool::mouseMove(const CameraToolEvent& event) {
  if (!dragging_) return;
  end_ = clampedToImage(event.imagePos);
  emit overlayChanged();
}

void LineTool::mouseRelease(const CameraToolEvent& event) {
  if (!dragging_ || event.button != Qt::LeftButton) return;
  dragging_ = false;
  end_ = clampedToImage(event.imagePos);
  const QPointF d = event.widgetPos - startWidget_;
  if (std::hypot(d.x(), d.y()) >= kMinDrag) {
    lines_.append(QLineF(start_, end_));
    emit linesChanged(lines_);
  } else {
    emit messageEmitted(tr("Drag along an edge to draw a line"));
  }
  emit overlayChanged();
}

bool LineTool::keyPress(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && dragging_) {
    dragging_ = false;
    emit overlayChanged();
    return true;
  }
  if (event->key() == Qt::Key_Backspace && !lines_.isEmpty()) {
    lines_.removeLast();
    emit linesChanged(lines_);
    emit overlayChanged();
    return true;
  }
  return false;
}

void LineTool::paint(QPainter& painter, const CameraView& view) const {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(80, 220, 255), 2));
  for (const QLineF& l : lines_) painter.drawLine(view.imageToWidget(l.p1()), view.imageToWidget(l.p2()));
  if (dragging_) {
    painter.setPen(QPen(QColor(80, 220, 255, 180), 2, Qt::DashLine));
    painter.drawLine(view.imageToWidget(start_), view.imageToWidget(end_));
  }
  painter.restore();
}

}  // namespace vigil::widgets
