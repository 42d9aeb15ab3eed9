#include "vigil/widgets/camera_view.h"

#include <QEvent>
#include <QPainter>

namespace vigil::widgets {
namespace {

// Control rooms are dark: the letterbox around the picture stays near black whatever the
// palette, so the picture's own contrast is what the eye sees.
const QColor kBackground(0x10, 0x12, 0x14);
const QColor kNoSignalText(0xa0, 0xa4, 0xa8);

}  // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  noSignalText_ = tr("No signal");
  setAccessibleName(tr("Camera view"));
}

QSize CameraView::sizeHint() const { return {640, 480}; }

QSize CameraView::minimumSizeHint() const { return {160, 120}; }

QRect CameraView::fitRect(const QSize& imageSize, const QRect& bounds) {
  if (imageSize.isEmpty() || bounds.isEmpty()) return {};
  const QSize fitted = imageSize.scaled(bounds.size(), Qt::KeepAspectRatio);
  const QPoint topLeft(bounds.x() + (bounds.width() - fitted.width()) / 2,
                       bounds.y() + (bounds.height() - fitted.height()) / 2);
  return {topLeft, fitted};
}

QRect CameraView::imageRect() const {
  if (image_.isNull()) return {};
  return fitRect(image_.size(), rect());
}

void CameraView::setImage(const QImage& image) {
  if (image.isNull()) {
    clear();
    return;
  }
  image_ = image;
  ++imageSerial_;
  update();
}

void CameraView::clear() {
  if (image_.isNull()) return;
  image_ = QImage();
  ++imageSerial_;
  update();
}

void CameraView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    noSignalText_ = tr("No signal");
    setAccessibleName(tr("Camera view"));
    update();
  }
  QWidget::changeEvent(event);
}

void CameraView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);

  if (image_.isNull()) {
    QFont font = painter.font();
    font.setPointSizeF(font.pointSizeF() * 1.6);
    font.setBold(true);
    painter.setFont(font);
    painter.setPen(kNoSignalText);
    painter.drawText(rect(), Qt::AlignCenter, noSignalText_);
    return;
  }

  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(imageRect(), image_);

  if (paintedSerial_ != imageSerial_) {
    paintedSerial_ = imageSerial_;
    ++framesShown_;
    // Queued so that receivers (a screenshot, for instance) never run inside a paint event.
    if (framesShown_ == 1)
      QMetaObject::invokeMethod(this, &CameraView::firstFrameShown, Qt::QueuedConnection);
    QMetaObject::invokeMethod(
        this, [this, count = framesShown_] { emit frameShown(count); }, Qt::QueuedConnection);
  }
}

}  // namespace vigil::widgets
