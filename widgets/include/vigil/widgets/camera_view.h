#pragma once
// The live camera picture: the latest frame, aspect-fitted and centred on a dark background,
// or "No signal" when there is none. It only shows what it is given; frames come from a
// capture worker through a queued signal.

#include <QImage>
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
  QRect imageRect() const;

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

 protected:
  void paintEvent(QPaintEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  QImage image_;
  quint64 imageSerial_ = 0;    // increases with every setImage()
  quint64 paintedSerial_ = 0;  // serial of the last frame painted
  quint64 framesShown_ = 0;
  QString noSignalText_;
};

}  // namespace vigil::widgets
