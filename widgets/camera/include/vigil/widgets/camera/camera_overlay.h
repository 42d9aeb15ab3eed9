#pragma once
// A decoration of the camera view (MeshLab's "decorations"): it draws engine results over
// the picture (needles of the live normals, VPs and their lines, FCM clusters, danger
// zones) and never takes input. Each can be shown or hidden; the view draws the visible
// ones in the order they were added, under the active tool's overlay.

#include <QObject>
#include <QString>

class QPainter;

namespace vigil::widgets {

class CameraView;

class CameraOverlay : public QObject {
  Q_OBJECT

 public:
  explicit CameraOverlay(QObject* parent = nullptr) : QObject(parent) {}

  bool isVisible() const { return visible_; }
  void setVisible(bool visible) {
    if (visible == visible_) return;
    visible_ = visible;
    emit changed();
  }
  // Whether there is anything to draw (a result was given).
  virtual bool hasContent() const = 0;
  // Draws over the picture in widget coordinates; `view` gives the image↔widget transform.
  virtual void paint(QPainter& painter, const CameraView& view) const = 0;

 signals:
  // The overlay must be drawn again.
  void changed();

 private:
  bool visible_ = true;
};

}  // namespace vigil::widgets
