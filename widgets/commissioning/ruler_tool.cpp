#include "vigil/widgets/commissioning/ruler_tool.h"

#include "vigil/widgets/camera/camera_view.h"

#include <QKeyEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace vigil::widgets {

namespace {

QColor colourOf(RulerTool::Mode mode) {
  switch (mode) {
    case RulerTool::Mode::FloorDistance: return {255, 214, 10};
    case RulerTool::Mode::Height: return {90, 230, 120};
    case RulerTool::Mode::KnownLength: return {255, 140, 60};
  }
  return Qt::white;
}

// Text on a dark plate, readable over any picture.
void drawLabel(QPainter& p, const QPointF& at, const QString& text, const QColor& colour) {
  const QFontMetricsF fm(p.font());
  QRectF box = fm.boundingRect(text).adjusted(-4, -2, 4, 2);
  box.moveCenter(at);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(0, 0, 0, 190));
  p.drawRoundedRect(box, 3, 3);
  p.setPen(colour);
  p.drawText(box, Qt::AlignCenter, text);
}

}  // namespace

RulerTool::RulerTool(QObject* parent) : CameraTool(parent) {}

void RulerTool::setMode(Mode mode) {
  mode_ = mode;
  first_.reset();
  emit overlayChanged();
}

void RulerTool::addMeasurement(const Measurement& m) {
  measurements_.append(m);
  emit measurementsChanged();
  emit overlayChanged();
}

void RulerTool::setKnownLength(const std::optional<Measurement>& m) {
  known_ = m;
  emit measurementsChanged();
  emit overlayChanged();
}

void RulerTool::clearMeasurements() {
  measurements_.clear();
  known_.reset();
  first_.reset();
  emit measurementsChanged();
  emit overlayChanged();
}

void RulerTool::setHorizon(const std::optional<QLineF>& horizon) {
  horizon_ = horizon;
  emit overlayChanged();
}

void RulerTool::setImageSize(const QSize& size) {
  if (size == imageSize_) return;
  imageSize_ = size;
  // Measurements of another picture mean nothing here.
  if (!measurements_.isEmpty() || known_) clearMeasurements();
  first_.reset();
}

void RulerTool::mousePress(const CameraToolEvent& event) {
  if (event.button != Qt::LeftButton || imageSize_.isEmpty()) return;
  const QPointF p(std::clamp(event.imagePos.x(), 0.0, double(imageSize_.width())),
                  std::clamp(event.imagePos.y(), 0.0, double(imageSize_.height())));
  if (!first_) {
    first_ = p;
    hover_ = p;
    emit messageEmitted(mode_ == Mode::Height ? tr("Now click the point straight above it")
                                              : tr("Now click the other end on the floor"));
    emit overlayChanged();
    return;
  }
  const QPointF a = *first_;
  first_.reset();
  emit overlayChanged();
  emit pointsPicked(mode_, a, p);
}

void RulerTool::mouseMove(const CameraToolEvent& event) {
  if (!first_) return;
  hover_ = event.imagePos;
  emit overlayChanged();
}

bool RulerTool::keyPress(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && first_) {
    first_.reset();
    emit overlayChanged();
    return true;
  }
  if (event->key() == Qt::Key_Backspace && !measurements_.isEmpty()) {
    measurements_.removeLast();
    emit measurementsChanged();
    emit overlayChanged();
    return true;
  }
  return false;
}

void RulerTool::drawMeasurement(QPainter& p, const CameraView& view, const Measurement& m) const {
  const QColor colour = colourOf(m.mode);
  const QPointF a = view.imageToWidget(m.a), b = view.imageToWidget(m.b);
  p.setPen(QPen(QColor(0, 0, 0, 160), 5, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(a, b);
  p.setPen(QPen(colour, 2, m.mode == Mode::KnownLength ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap));
  p.drawLine(a, b);
  p.setBrush(colour);
  p.drawEllipse(a, 3.5, 3.5);
  p.drawEllipse(b, 3.5, 3.5);
  if (!m.label.isEmpty()) drawLabel(p, (a + b) / 2 + QPointF(0, -14), m.label, colour);
}

void RulerTool::paint(QPainter& p, const CameraView& view) const {
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  if (horizon_) {
    const QPointF a = view.imageToWidget(horizon_->p1()), b = view.imageToWidget(horizon_->p2());
    p.setPen(QPen(QColor(80, 220, 255), 2, Qt::DashDotLine));
    p.drawLine(a, b);
    drawLabel(p, a + (b - a) * 0.12 + QPointF(0, -12), tr("horizon"), QColor(80, 220, 255));
  }
  for (const Measurement& m : measurements_) drawMeasurement(p, view, m);
  if (known_) drawMeasurement(p, view, *known_);
  if (first_) {
    const QColor colour = colourOf(mode_);
    p.setPen(QPen(colour, 1.5, Qt::DashLine));
    p.drawLine(view.imageToWidget(*first_), view.imageToWidget(hover_));
    p.setBrush(colour);
    p.drawEllipse(view.imageToWidget(*first_), 3.5, 3.5);
  }
  p.restore();
}

}  // namespace vigil::widgets
