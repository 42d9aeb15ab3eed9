#include "vigil/widgets/zone_overlay.h"

#include "vigil/widgets/camera_view.h"

#include <QPainter>
#include <QPainterPath>
#include <QPen>

namespace vigil::widgets {

QColor ZoneOverlay::clearColour() { return {0xff, 0xc1, 0x07}; }
QColor ZoneOverlay::alarmColour() { return {0xff, 0x17, 0x44}; }

void ZoneOverlay::setDrawing(const ZoneDrawing& drawing) {
  drawing_ = drawing;
  emit changed();
}

void ZoneOverlay::clear() {
  if (drawing_.polygons.isEmpty() && drawing_.people.isEmpty()) return;
  drawing_ = {};
  emit changed();
}

void ZoneOverlay::paint(QPainter& painter, const CameraView& view) const {
  const QImage shown = view.image();
  if (shown.isNull()) return;
  // The zones may come from frames of another size than the one shown (scaled stream).
  const double sx = drawing_.frameSize.width() > 0
                        ? double(shown.width()) / drawing_.frameSize.width() : 1.0;
  const double sy = drawing_.frameSize.height() > 0
                        ? double(shown.height()) / drawing_.frameSize.height() : 1.0;
  auto toWidget = [&](const QPointF& p) { return view.imageToWidget(QPointF(p.x() * sx, p.y() * sy)); };
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (int i = 0; i < drawing_.polygons.size(); ++i) {
    const QPolygonF& polygon = drawing_.polygons[i];
    if (polygon.size() < 3) continue;
    const bool occupied = i < drawing_.occupied.size() && drawing_.occupied[i];
    const QColor line = occupied ? alarmColour() : clearColour();
    QColor fill = line;
    fill.setAlpha(occupied ? 90 : 35);
    QPolygonF onScreen;
    for (const QPointF& p : polygon) onScreen << toWidget(p);
    painter.setPen(QPen(line, occupied ? 3.0 : 2.0));
    painter.setBrush(fill);
    painter.drawPolygon(onScreen);
    if (i < drawing_.names.size()) {
      // The name at the zone's top-most vertex, on a dark box so it reads on any picture.
      QPointF at = onScreen.front();
      for (const QPointF& p : onScreen)
        if (p.y() < at.y()) at = p;
      const QString text = drawing_.names[i];
      const QFontMetrics fm = painter.fontMetrics();
      QRectF box(at + QPointF(4, -fm.height() - 4), QSizeF(fm.horizontalAdvance(text) + 8, fm.height() + 2));
      box.moveLeft(qBound(0.0, box.left(), view.width() - box.width()));
      box.moveTop(qBound(0.0, box.top(), view.height() - box.height()));
      painter.setPen(Qt::NoPen);
      painter.setBrush(QColor(0, 0, 0, 170));
      painter.drawRect(box);
      painter.setPen(line);
      painter.drawText(box, Qt::AlignCenter, text);
    }
  }
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(0xb3, 0xe5, 0xfc), 1.5));
  for (const QRect& box : drawing_.people)
    painter.drawRect(QRectF(toWidget(box.topLeft()), toWidget(box.bottomRight() + QPoint(1, 1))));
  painter.setBrush(QColor(0xb3, 0xe5, 0xfc));
  for (const QPointF& foot : drawing_.feet) painter.drawEllipse(toWidget(foot), 3.5, 3.5);
}

}  // namespace vigil::widgets
