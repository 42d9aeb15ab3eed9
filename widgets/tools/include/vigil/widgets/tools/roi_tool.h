#pragma once
// The region-of-interest tool of the camera view (a QGIS-style map tool).
//   - drag with the left button: draws a rectangle; its size is remembered for the camera
//     (settingsRoiSize) so that
//   - a single click places a rectangle of that size centred on the click;
//   - drag one of the eight handles: resizes; drag inside the rectangle: moves it;
//   - arrow keys nudge it by 1 image pixel (Shift: 10); Esc cancels the drag in progress;
//   - Ctrl+Z / Ctrl+Shift+Z undo and redo ROI changes (undoStack()).
// The rectangle is in image pixels, always inside the image and at least kMinSize × kMinSize
// (or the image, when that is smaller).

#include "vigil/widgets/camera/camera_tool.h"
#include "vigil/widgets/common/settings_entry.h"

#include <QRect>
#include <QSize>

class QUndoStack;

namespace vigil::widgets {

class RoiTool : public CameraTool {
  Q_OBJECT

 public:
  static constexpr int kMinSize = 8;
  // Handle grab radius, widget pixels.
  static constexpr int kHandleRadius = 6;
  // A press and release closer than this (widget pixels) is a click, not a drag.
  static constexpr int kClickDistance = 4;

  // The size of the last rectangle drawn, per camera ("%1" = the camera id).
  static const SettingsEntry<QSize> settingsRoiSize;

  // `view` may be null (handler tests); when set, the tool attaches itself to it and uses
  // its transform for the handles.
  explicit RoiTool(CameraView* view = nullptr, QObject* parent = nullptr);

  // The committed rectangle (image pixels); null when none is set.
  QRect roi() const { return roi_; }
  bool hasRoi() const { return !roi_.isNull(); }
  // The rectangle drawn now: the one being dragged, or roi().
  QRect shownRect() const { return dragging() ? preview_ : roi_; }
  bool dragging() const { return mode_ != Mode::Idle && mode_ != Mode::Pressed; }

  QUndoStack* undoStack() const { return undo_; }

  // The camera whose remembered size a click uses.
  void setCameraId(const QString& id) { cameraId_ = id; }
  QString cameraId() const { return cameraId_; }
  QSize rememberedSize() const;

  QSize imageSize() const { return imageSize_; }
  void setImageSize(const QSize& size) override;

  // Sets the rectangle (clamped) as one undoable change. A null rect clears it.
  void setRoi(const QRect& imageRect);
  void clearRoi() { setRoi(QRect()); }

  // The rectangle inside an image of `size`, at least kMinSize (or the image) in each
  // direction, moved (not shrunk) to fit when it sticks out.
  static QRect clamped(const QRect& rect, const QSize& size);

  void mousePress(const CameraToolEvent& event) override;
  void mouseMove(const CameraToolEvent& event) override;
  void mouseRelease(const CameraToolEvent& event) override;
  bool keyPress(QKeyEvent* event) override;
  void paint(QPainter& painter, const CameraView& view) const override;

 signals:
  // The committed rectangle changed (null: cleared).
  void roiChanged(const QRect& imageRect);

 private:
  friend class RoiCommand;
  enum class Mode { Idle, Pressed, Drawing, Moving, Resizing };
  // Bits of the edges a handle moves.
  enum Edge { Left = 1, Right = 2, Top = 4, Bottom = 8 };

  void apply(const QRect& rect);  // from the undo commands
  void commit(const QRect& rect, const QString& text, int mergeId = -1);
  int handleAt(const QPointF& widgetPos) const;  // Edge bits, 0 = none
  QRectF toWidget(const QRectF& imageRect) const;
  QRect rectFromCorners(const QPointF& a, const QPointF& b) const;
  QRect resized(const QPointF& imagePos) const;
  void cancelDrag();

  CameraView* view_ = nullptr;
  QUndoStack* undo_ = nullptr;
  QString cameraId_ = QStringLiteral("default");
  QSize imageSize_;
  QRect roi_;
  QRect preview_;
  QRect atPress_;  // roi_ when the drag started
  Mode mode_ = Mode::Idle;
  int handle_ = 0;
  bool movedFar_ = false;  // the pointer went kClickDistance or more from the press
  QPointF pressWidget_;
  QPointF pressImage_;
};

}  // namespace vigil::widgets
