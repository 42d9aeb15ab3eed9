#include "vigil/widgets/overlays/zone_overlay.h"

#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/common/shown_text.h"

#include <QPainter>
#include <QPainterPath>
#include <QPen>

#include <algorithm>

namespace vigil::widgets {

QColor ZoneOverlay::clearColour() { return {0xff, 0xc1, 0x07}; }
QColor ZoneOverlay::alarmColour() { return {0xff, 0x17, 0x44}; }

QList<QRectF> ZoneOverlay::stackLabels(const QList<QRectF>& wanted) {
  QList<QRectF> placed;
  for (QRectF box : wanted) {
    // Every move lands below one more placed box, so this ends within placed.size() moves.
    for (int moves = 0; moves <= placed.size(); ++moves) {
      auto hit = std::find_if(placed.begin(), placed.end(), [&](const QRectF& r) { return r.intersects(box); });
      if (hit == placed.end()) break;
      box.moveTop(hit->bottom() + 2);
    }
    placed.append(box);
  }
  return placed;
}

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
  QList<QPair<QPolygonF, QColor>> shownZones;  // on screen, with their line colour
  for (int i = 0; i < drawing_.polygons.size(); ++i) {
    const QPolygonF& polygon = drawing_.polygons[i];
    const bool occupied = i < drawing_.occupied.size() && drawing_.occupied[i];
    const QColor line = occupied ? alarmColour() : clearColour();
    QPolygonF onScreen;
    for (const QPointF& p : polygon) onScreen << toWidget(p);
    shownZones.append({onScreen, line});
    if (polygon.size() < 3) continue;
    QColor fill = line;
    fill.setAlpha(occupied ? 90 : 35);
    painter.setPen(QPen(line, occupied ? 3.0 : 2.0));
    painter.setBrush(fill);
    painter.drawPolygon(onScreen);
  }
  // Names after every outline, so no zone covers another's name. Each at its zone's top-most
  // vertex on a dark box (it reads on any picture); zones that meet there (two zones of one
  // band end at the same vanishing point) stack their names downwards instead of overlapping.
  const QFontMetrics fm = painter.fontMetrics();
  QList<QRectF> wanted;
  QList<int> named;  // the zone of each box
  for (int i = 0; i < shownZones.size() && i < drawing_.names.size(); ++i) {
    const QPolygonF& onScreen = shownZones[i].first;
    if (onScreen.size() < 3) continue;
    QPointF at = onScreen.front();
    for (const QPointF& p : onScreen)
      if (p.y() < at.y()) at = p;
    const QString text = shownLine(drawing_.names[i], 60);  // a zones file's name, bounded
    QRectF box(at + QPointF(4, -fm.height() - 4), QSizeF(fm.horizontalAdvance(text) + 8, fm.height() + 2));
    box.moveLeft(qBound(0.0, box.left(), view.width() - box.width()));
    box.moveTop(qBound(0.0, box.top(), view.height() - box.height()));
    wanted.append(box);
    named.append(i);
  }
  const QList<QRectF> boxes = stackLabels(wanted);
  for (int k = 0; k < boxes.size(); ++k) {
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0, 170));
    painter.drawRect(boxes[k]);
    painter.setPen(shownZones[named[k]].second);
    painter.drawText(boxes[k], Qt::AlignCenter, shownLine(drawing_.names[named[k]], 60));
  }
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(0xb3, 0xe5, 0xfc), 1.5));
  for (const QRect& box : drawing_.people)
    painter.drawRect(QRectF(toWidget(box.topLeft()), toWidget(box.bottomRight() + QPoint(1, 1))));
  painter.setBrush(QColor(0xb3, 0xe5, 0xfc));
  for (const QPointF& foot : drawing_.feet) painter.drawEllipse(toWidget(foot), 3.5, 3.5);
}

}  // namespace vigil::widgets
