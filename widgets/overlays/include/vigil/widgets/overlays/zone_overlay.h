#pragma once
// Danger zones over the camera picture: each zone's outline and a light fill in amber while
// it is clear, in red while someone stands in it, with its name; the moving people the
// zone watch tracks as boxes with their foot points. Zones and occupancy come from the
// engine (engine/zones) through the application; this only draws them.

#include "vigil/widgets/camera/camera_overlay.h"

#include <QPolygonF>
#include <QRect>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVector>

namespace vigil::widgets {

// What to draw, in image pixels of frames of `frameSize`.
struct ZoneDrawing {
  QSize frameSize;
  QVector<QPolygonF> polygons;  // one per zone (may be empty for a zone with no outline)
  QStringList names;            // shown names, one per zone
  QVector<bool> occupied;       // one per zone
  QVector<QRect> people;        // moving people's boxes
  QVector<QPointF> feet;        // their foot points
};

class ZoneOverlay : public CameraOverlay {
  Q_OBJECT

 public:
  explicit ZoneOverlay(QObject* parent = nullptr) : CameraOverlay(parent) {}

  void setDrawing(const ZoneDrawing& drawing);
  void clear();
  const ZoneDrawing& drawing() const { return drawing_; }
  bool hasContent() const override { return !drawing_.polygons.isEmpty(); }
  void paint(QPainter& painter, const CameraView& view) const override;

  // The outline colours: a clear zone, an occupied one.
  static QColor clearColour();
  static QColor alarmColour();
  // Where name boxes go: each where it wants to be, or moved down just below the boxes
  // already placed that it would overlap (zones meeting at one vertex list their names).
  static QList<QRectF> stackLabels(const QList<QRectF>& wanted);

 private:
  ZoneDrawing drawing_;
};

}  // namespace vigil::widgets
