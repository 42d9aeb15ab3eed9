#include "vigil/widgets/camera/camera_view.h"

#include "vigil/widgets/camera/camera_tool.h"

#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace vigil::widgets {
namespace {

// Control rooms are dark: the letterbox around the picture stays near black whatever the
// palette, so the picture's own contrast is what the eye sees.
const QColor kBackground(0x10, 0x12, 0x14);
const QColor kNoSignalText(0xa0, 0xa4, 0xa8);

}  // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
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
  if (zoom_ == 1.0 && pan_.isNull()) return fitRect(image_.size(), rect());
  return displayRect().toAlignedRect();
}

QRectF CameraView::displayRect() const {
  if (image_.isNull()) return {};
  const QRectF fitted(fitRect(image_.size(), rect()));
  if (zoom_ == 1.0 && pan_.isNull()) return fitted;
  QRectF zoomed(0, 0, fitted.width() * zoom_, fitted.height() * zoom_);
  zoomed.moveCenter(fitted.center() + pan_);
  return zoomed;
}

QPointF CameraView::widgetToImage(const QPointF& widgetPos) const {
  const QRectF d = displayRect();
  if (d.isEmpty()) return widgetPos;
  return {(widgetPos.x() - d.x()) * image_.width() / d.width(),
          (widgetPos.y() - d.y()) * image_.height() / d.height()};
}

QPointF CameraView::imageToWidget(const QPointF& imagePos) const {
  const QRectF d = displayRect();
  if (d.isEmpty()) return imagePos;
  return {d.x() + imagePos.x() * d.width() / image_.width(),
          d.y() + imagePos.y() * d.height() / image_.height()};
}

QRectF CameraView::imageToWidget(const QRectF& imageRect) const {
  return QRectF(imageToWidget(imageRect.topLeft()), imageToWidget(imageRect.bottomRight()));
}

void CameraView::setZoom(double zoom) { zoomAt(zoom, QRectF(rect()).center()); }

void CameraView::zoomAt(double zoom, const QPointF& anchor) {
  zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
  if (zoom == zoom_) return;
  if (image_.isNull()) {
    zoom_ = zoom;
  } else {
    // Keep the image point under the anchor in place.
    const QPointF imagePoint = widgetToImage(anchor);
    zoom_ = zoom;
    pan_ += anchor - imageToWidget(imagePoint);
  }
  update();
  emit viewChanged();
}

void CameraView::setPan(const QPointF& pan) {
  if (pan == pan_) return;
  pan_ = pan;
  update();
  emit viewChanged();
}

void CameraView::resetView() {
  if (zoom_ == 1.0 && pan_.isNull()) return;
  zoom_ = 1.0;
  pan_ = QPointF();
  update();
  emit viewChanged();
}

void CameraView::setTool(CameraTool* tool) {
  if (tool_) disconnect(tool_, nullptr, this, nullptr);
  tool_ = tool;
  if (tool_) {
    connect(tool_, &CameraTool::overlayChanged, this, qOverload<>(&QWidget::update));
    tool_->setImageSize(image_.size());
  }
  update();
}

void CameraView::addOverlay(CameraOverlay* overlay) {
  if (!overlay || overlays().contains(overlay)) return;
  overlays_.push_back(overlay);
  connect(overlay, &CameraOverlay::changed, this, qOverload<>(&QWidget::update));
  connect(overlay, &QObject::destroyed, this, [this](QObject* gone) {
    overlays_.removeIf([gone](const QPointer<CameraOverlay>& o) {
      return o.isNull() || static_cast<QObject*>(o.data()) == gone;
    });
    update();
  });
  update();
}

QVector<CameraOverlay*> CameraView::overlays() const {
  QVector<CameraOverlay*> list;
  for (const QPointer<CameraOverlay>& o : overlays_)
    if (o) list.push_back(o.data());
  return list;
}

void CameraView::setImage(const QImage& image) {
  if (image.isNull()) {
    clear();
    return;
  }
  const QSize before = image_.size();
  image_ = image;
  ++imageSerial_;
  imageSizeMaybeChanged(before);
  update();
}

void CameraView::clear() {
  if (image_.isNull()) return;
  const QSize before = image_.size();
  image_ = QImage();
  ++imageSerial_;
  imageSizeMaybeChanged(before);
  update();
}

void CameraView::imageSizeMaybeChanged(const QSize& before) {
  if (image_.size() == before) return;
  if (tool_) tool_->setImageSize(image_.size());
  emit imageSizeChanged(image_.size());
}

namespace {

CameraToolEvent toolEvent(const CameraView& view, const QMouseEvent& event) {
  CameraToolEvent e;
  e.widgetPos = event.position();
  e.imagePos = view.widgetToImage(event.position());
  e.button = event.button();
  e.buttons = event.buttons();
  e.modifiers = event.modifiers();
  return e;
}

}  // namespace

void CameraView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton) {
    panning_ = true;
    panStart_ = event->position();
    panAtStart_ = pan_;
    setCursor(Qt::ClosedHandCursor);
    event->accept();
    return;
  }
  if (tool_) tool_->mousePress(toolEvent(*this, *event));
  event->accept();
}

void CameraView::mouseMoveEvent(QMouseEvent* event) {
  if (panning_) {
    setPan(panAtStart_ + (event->position() - panStart_));
    event->accept();
    return;
  }
  if (tool_) tool_->mouseMove(toolEvent(*this, *event));
  event->accept();
}

void CameraView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton && panning_) {
    panning_ = false;
    unsetCursor();
    event->accept();
    return;
  }
  if (tool_) tool_->mouseRelease(toolEvent(*this, *event));
  event->accept();
}

void CameraView::wheelEvent(QWheelEvent* event) {
  const int steps = event->angleDelta().y() / 120;
  if (steps == 0) {
    event->ignore();
    return;
  }
  zoomAt(zoom_ * std::pow(1.25, steps), event->position());
  event->accept();
}

void CameraView::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      setZoom(zoom_ * 1.25);
      return;
    case Qt::Key_Minus:
      setZoom(zoom_ / 1.25);
      return;
    case Qt::Key_0:
      if (event->modifiers() == Qt::NoModifier) {
        resetView();
        return;
      }
      break;
    default:
      break;
  }
  if (tool_ && tool_->keyPress(event)) {
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

void CameraView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    noSignalText_ = tr("No signal");
    setAccessibleName(tr("Camera view"));
    update();
  }
  QWidget::changeEvent(event);
}

void CameraView::drawImageBanded(QPainter& painter, const QRectF& target, const QImage& image) {
  if (image.isNull() || target.isEmpty()) return;
  // Only the part of the target that is on the device (zoomed pictures reach far outside).
  QRectF visible = target;
  if (painter.device())
    visible &= painter.worldTransform().inverted().mapRect(
        QRectF(0, 0, painter.device()->width(), painter.device()->height()));
  if (visible.isEmpty()) return;
  const double sy = image.height() / target.height();
  const double sx = image.width() / target.width();
  for (double y = std::floor(visible.top()); y < visible.bottom(); y += kBandRows) {
    const double top = std::max(y, visible.top());
    const double bottom = std::min(y + kBandRows, visible.bottom());
    const QRectF band(visible.left(), top, visible.width(), bottom - top);
    const QRectF source((band.left() - target.left()) * sx, (band.top() - target.top()) * sy,
                        band.width() * sx, band.height() * sy);
    painter.drawImage(band, image, source);
  }
}

void CameraView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);

  if (image_.isNull()) {
    QFont font = painter.font();
    if (font.pointSizeF() > 0)
      font.setPointSizeF(font.pointSizeF() * 1.6);
    else
      font.setPixelSize(qRound(font.pixelSize() * 1.6));
    font.setBold(true);
    painter.setFont(font);
    painter.setPen(kNoSignalText);
    painter.drawText(rect(), Qt::AlignCenter, noSignalText_);
    return;
  }

  painter.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ <= 1.0);
  drawImageBanded(painter, displayRect(), image_);
  for (const QPointer<CameraOverlay>& overlay : overlays_) {
    if (!overlay || !overlay->isVisible() || !overlay->hasContent()) continue;
    painter.save();
    overlay->paint(painter, *this);
    painter.restore();
  }
  if (tool_) {
    painter.save();
    tool_->paint(painter, *this);
    painter.restore();
  }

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
