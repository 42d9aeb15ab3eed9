#pragma once
// The live camera picture: the latest frame, aspect-fitted and centred on a dark background,
// or "No signal" when there is none. It only shows what it is given; frames come from a
// capture worker through a queued signal.
// Zoom (wheel, + / - / 0 keys) and pan (middle-button drag) change how the frame is
// placed; widgetToImage()/imageToWidget() convert between the two frames. A CameraTool
// (the ROI tool, for instance) gets the mouse and key events and draws its overlay.

#include "vigil/widgets/camera/camera_overlay.h"
#include "vigil/widgets/camera/camera_tool.h"

#include <QImage>
#include <QPointF>
#include <QPointer>
#include <QRectF>
#include <QVector>
#include <QWidget>

namespace vigil::widgets {

class CameraView : public QWidget {
  Q_OBJECT

 public:
  explicit CameraView(QWidget* parent = nullptr);

  // The frame currently shown (null in the "No signal" state).
  QImage image() const { return image_; }
  bool hasSignal() const { return !image_.isNull(); }
  // How many distinct frames have been painted (a frame replaced before it was painted
  // does not count).
  quint64 framesShown() const { return framesShown_; }

  // Where a frame of `imageSize` is drawn inside `bounds`: the largest rectangle of the
  // frame's aspect ratio that fits, centred. Empty when either size is empty.
  static QRect fitRect(const QSize& imageSize, const QRect& bounds);
  // The rectangle the current frame occupies in widget pixels (empty without signal).
  // At zoom 1 without pan it is fitRect(image size, rect()).
  QRect imageRect() const;
  // The same, exact (zoomed frames may start between pixels).
  QRectF displayRect() const;

  // Image pixels ↔ widget pixels (continuous; image pixel (i, j) covers [i, i + 1)). Both
  // return the point unchanged without an image.
  QPointF widgetToImage(const QPointF& widgetPos) const;
  QPointF imageToWidget(const QPointF& imagePos) const;
  QRectF imageToWidget(const QRectF& imageRect) const;

  // Zoom factor relative to the fitted picture (1 = whole frame fits), in [kMinZoom,
  // kMaxZoom], and the pan offset in widget pixels.
  static constexpr double kMinZoom = 0.25;
  static constexpr double kMaxZoom = 16.0;
  double zoom() const { return zoom_; }
  QPointF pan() const { return pan_; }
  // Zooms keeping the image point under `anchor` (widget pixels) where it is; without an
  // anchor, about the widget's centre.
  void setZoom(double zoom);
  void zoomAt(double zoom, const QPointF& anchor);
  void setPan(const QPointF& pan);
  // Back to the whole frame fitted (zoom 1, no pan).
  void resetView();

  // The tool that receives the mouse and key events (not owned; null: none).
  void setTool(CameraTool* tool);
  CameraTool* tool() const { return tool_; }
  // Decorations drawn over the picture, in this order (not owned; removed when destroyed).
  void addOverlay(CameraOverlay* overlay);
  QVector<CameraOverlay*> overlays() const;

  // Draws `image` scaled into `target` in bands of at most kBandRows rows: Qt's raster
  // engine hands a larger scaled blit to its thread pool and the GUI thread waits for it,
  // which on a loaded machine (every core busy) stalls the GUI thread for tens of ms. A
  // band is drawn by the calling thread alone.
  static constexpr int kBandRows = 80;
  static void drawImageBanded(QPainter& painter, const QRectF& target, const QImage& image);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 public slots:
  // Shows `image` (repaints soon). A null image means no signal.
  void setImage(const QImage& image);
  // Back to "No signal" (the camera stopped or was lost).
  void clear();

 signals:
  // Once, when the first frame has been painted.
  void firstFrameShown();
  // After each new frame has been painted; `count` is framesShown().
  void frameShown(quint64 count);
  // The size of the frames changed (empty: no signal).
  void imageSizeChanged(const QSize& size);
  // zoom() or pan() changed.
  void viewChanged();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void changeEvent(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void imageSizeMaybeChanged(const QSize& before);

  QImage image_;
  double zoom_ = 1.0;
  QPointF pan_;
  bool panning_ = false;
  QPointF panStart_;
  QPointF panAtStart_;
  QPointer<CameraTool> tool_;
  QVector<QPointer<CameraOverlay>> overlays_;
  quint64 imageSerial_ = 0;    // increases with every setImage()
  quint64 paintedSerial_ = 0;  // serial of the last frame painted
  quint64 framesShown_ = 0;
  QString noSignalText_;
};

}  // namespace vigil::widgets
