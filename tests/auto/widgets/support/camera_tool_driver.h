#pragma once
// Drives a CameraView's tool as an operator would, in image coordinates (like QGIS's
// testqgsmaptoolutils.h): each point is turned into widget pixels through the view's
// transform and sent with QTest in Qt's real event order (press, moves, release).

#include "vigil/widgets/camera/camera_view.h"

#include <QPoint>
#include <QPointF>
#include <QTest>

namespace vigil::test {

class CameraToolDriver {
 public:
  explicit CameraToolDriver(widgets::CameraView* view) : view_(view) {}

  QPoint widgetPoint(const QPointF& imagePos) const {
    return view_->imageToWidget(imagePos).toPoint();
  }
  void press(const QPointF& image, Qt::KeyboardModifiers mods = Qt::NoModifier) {
    QTest::mousePress(view_, Qt::LeftButton, mods, widgetPoint(image));
  }
  void move(const QPointF& image) { QTest::mouseMove(view_, widgetPoint(image)); }
  void release(const QPointF& image, Qt::KeyboardModifiers mods = Qt::NoModifier) {
    QTest::mouseRelease(view_, Qt::LeftButton, mods, widgetPoint(image));
  }
  // Press at `from`, a few moves on the way, release at `to`.
  void drag(const QPointF& from, const QPointF& to) {
    press(from);
    for (int k = 1; k <= 4; ++k) move(from + (to - from) * (k / 4.0));
    release(to);
  }
  void click(const QPointF& image) {
    press(image);
    release(image);
  }

 private:
  widgets::CameraView* view_;
};

}  // namespace vigil::test
