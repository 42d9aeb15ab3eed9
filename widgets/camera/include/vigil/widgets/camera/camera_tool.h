#pragma once
// A tool of the camera view (like a QGIS map tool): a QObject, not a widget. The view
// forwards its mouse and key events to the tool it has, translated into CameraToolEvents
// that carry both the widget position and the image position; tests call the handlers
// directly with hand-built events. A tool speaks through messageEmitted(), never a dialog,
// and draws its overlay in paint(), in widget coordinates.

#include <QObject>
#include <QPointF>
#include <QString>

class QKeyEvent;
class QPainter;

namespace vigil::widgets {

class CameraView;

// A mouse event seen by a tool. imagePos is in image pixels (continuous: pixel (i, j)
// covers [i, i + 1) × [j, j + 1), x right, y down as in the image).
struct CameraToolEvent {
  QPointF widgetPos;
  QPointF imagePos;
  Qt::MouseButton button = Qt::NoButton;     // the button that changed (press/release)
  Qt::MouseButtons buttons = Qt::NoButton;   // the buttons held after the event
  Qt::KeyboardModifiers modifiers = Qt::NoModifier;
};

class CameraTool : public QObject {
  Q_OBJECT

 public:
  explicit CameraTool(QObject* parent = nullptr) : QObject(parent) {}

  virtual void mousePress(const CameraToolEvent& event) { (void)event; }
  virtual void mouseMove(const CameraToolEvent& event) { (void)event; }
  virtual void mouseRelease(const CameraToolEvent& event) { (void)event; }
  // Returns true when the tool used the key (the view then ignores it).
  virtual bool keyPress(QKeyEvent* event) {
    (void)event;
    return false;
  }
  // The image shown by the view changed size (empty: no image).
  virtual void setImageSize(const QSize& size) { (void)size; }
  // Draws the tool's overlay over the picture; `view` gives the image↔widget transform.
  virtual void paint(QPainter& painter, const CameraView& view) const {
    (void)painter, (void)view;
  }

 signals:
  // A short, translated message for the status bar.
  void messageEmitted(const QString& message);
  // The overlay must be drawn again.
  void overlayChanged();
};

}  // namespace vigil::widgets
