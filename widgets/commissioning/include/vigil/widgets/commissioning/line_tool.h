#pragma once
// The line tool of the camera view, for the technician checking a vanishing point by hand:
// drag along an edge that runs to the VP (a rail, the platform edge) to draw a line; draw
// as many as wanted. Backspace removes the last line, Esc abandons the line being dragged.
// The lines are in image pixels (continuous: pixel (i, j) covers [i, i + 1)); what they
// mean is the engine's business (vp/manual_vp.h).

#include "vigil/widgets/camera/camera_tool.h"

#include <QLineF>
#include <QSize>
#include <QVector>

namespace vigil::widgets {

class LineTool : public CameraTool {
  Q_OBJECT

 public:
  // A drag shorter than this (widget pixels) is a click and draws nothing.
  static constexpr double kMinDrag = 4.0;

  explicit LineTool(QObject* parent = nullptr);

  QVector<QLineF> lines() const { return lines_; }
  void clear();
  bool dragging() const { return dragging_; }

  void setImageSize(const QSize& size) override;
  void mousePress(const CameraToolEvent& event) override;
  void mouseMove(const CameraToolEvent& event) override;
  void mouseRelease(const CameraToolEvent& event) override;
  bool keyPress(QKeyEvent* event) override;
  void paint(QPainter& painter, const CameraView& view) const override;

 signals:
  void linesChanged(const QVector<QLineF>& lines);

 private:
  QPointF clampedToImage(const QPointF& p) const;

  QSize imageSize_;
  QVector<QLineF> lines_;
  bool dragging_ = false;
  QPointF start_, end_;        // image pixels
  QPointF startWidget_;
};

}  // namespace vigil::widgets
