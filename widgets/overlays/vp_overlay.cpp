#include "vigil/widgets/overlays/vp_overlay.h"

#include "vigil/widgets/camera/camera_view.h"

#include <QPainter>
#include <QPainterPath>
#include <QPen>

#include <cmath>

namespace vigil::widgets {
namespace {

const QColor kHorizon(0xff, 0xee, 0x58);

// A long line through p along d (widget pixels): the painter clips it to the view.
QLineF throughWidget(const QPointF& p, const QPointF& d) {
  const double n = std::hypot(d.x(), d.y());
  if (n <= 0) return {};
  const QPointF u = d / n * 1e5;
  return {p - u, p + u};
}

}  // namespace

void VpOverlay::setResult(const vigil::VpResult& result) {
  result_ = result;
  hasResult_ = true;
  highlighted_ = -1;
  layerValid_ = false;
  emit changed();
}

void VpOverlay::clear() {
  if (!hasResult_) return;
  result_ = {};
  hasResult_ = false;
  highlighted_ = -1;
  layerValid_ = false;
  layer_ = QImage();
  emit changed();
}

void VpOverlay::setHighlighted(int index) {
  if (index < 0 || index >= static_cast<int>(result_.vps.size())) index = -1;
  if (index == highlighted_) return;
  highlighted_ = index;
  layerValid_ = false;
  emit changed();
}

QColor VpOverlay::colourFor(int index) {
  static const QColor colours[] = {{0xff, 0x52, 0x52}, {0x40, 0xc4, 0xff}, {0x69, 0xf0, 0xae},
                                   {0xe0, 0x40, 0xfb}, {0xff, 0xab, 0x40}, {0xee, 0xff, 0x41}};
  const int n = static_cast<int>(sizeof colours / sizeof colours[0]);
  return index < 0 ? QColor(0x9e, 0x9e, 0x9e) : colours[index % n];
}

std::optional<QLineF> VpOverlay::horizon() const {
  std::vector<const VanishingPoint*> horizontal;
  for (const VanishingPoint& vp : result_.vps)
    if (vp.label != VpLabel::Vertical) horizontal.push_back(&vp);
  if (horizontal.size() < 2) return std::nullopt;
  const VanishingPoint& a = *horizontal[0];
  const VanishingPoint& b = *horizontal[1];
  if (a.atInfinity() && b.atInfinity()) return std::nullopt;
  if (!a.atInfinity() && !b.atInfinity()) {
    if (std::hypot(a.x - b.x, a.y - b.y) < 1e-6) return std::nullopt;
    return QLineF(a.x, a.y, b.x, b.y);
  }
  const VanishingPoint& finite = a.atInfinity() ? b : a;
  const VanishingPoint& direction = a.atInfinity() ? a : b;
  return QLineF(finite.x, finite.y, finite.x + direction.x, finite.y + direction.y);
}

void VpOverlay::paint(QPainter& painter, const CameraView& view) const {
  const qreal dpr = view.devicePixelRatioF();
  const QSize size = (QSizeF(view.size()) * dpr).toSize();
  // The layer holds the horizon's label too: a new text size or language draws it again.
  if (!layerValid_ || layer_.size() != size || layerPicture_ != view.displayRect() ||
      layerFont_ != painter.font() || layerLabel_ != tr("horizon")) {
    layer_ = QImage(size, QImage::Format_ARGB32_Premultiplied);
    layer_.setDevicePixelRatio(dpr);
    layer_.fill(Qt::transparent);
    QPainter layerPainter(&layer_);
    layerPainter.setFont(painter.font());
    paintLines(layerPainter, view);
    layerPicture_ = view.displayRect();
    layerFont_ = painter.font();
    layerLabel_ = tr("horizon");
    layerValid_ = true;
  }
  painter.drawImage(QPointF(0, 0), layer_);
}

void VpOverlay::paintLines(QPainter& painter, const CameraView& view) const {
  painter.setRenderHint(QPainter::Antialiasing, true);
  // Image pixel centres (the engine's origin) to the continuous image frame of the view.
  auto toWidget = [&view](double x, double y) { return view.imageToWidget(QPointF(x + 0.5, y + 0.5)); };
  for (const VpLine& line : result_.lines) {
    QColor c = colourFor(line.vp);
    const bool picked = highlighted_ >= 0 && line.vp == highlighted_;
    const bool faint = highlighted_ >= 0 && !picked;
    c.setAlpha(faint ? 45 : picked ? 255 : line.vp < 0 ? 110 : 200);
    painter.setPen(QPen(c, picked ? 3.0 : 1.5));
    painter.drawLine(toWidget(line.x1, line.y1), toWidget(line.x2, line.y2));
  }
  if (const std::optional<QLineF> h = horizon()) {
    const QPointF p = toWidget(h->x1(), h->y1());
    const QPointF q = toWidget(h->x2(), h->y2());
    painter.setPen(QPen(kHorizon, 2.0, Qt::DashLine));
    painter.drawLine(throughWidget(p, q - p));
    painter.setPen(kHorizon);
    const QRectF area(view.rect());
    // The label where the horizon crosses the middle of the view (or near its left end).
    const QLineF line = throughWidget(p, q - p);
    QPointF at = line.pointAt(0.5);
    if (!area.contains(at)) at = QPointF(area.left() + 8, at.y());
    painter.drawText(at + QPointF(6, -6), tr("horizon"));
  }
  const QRectF area = QRectF(view.rect()).adjusted(12, 12, -12, -12);
  for (int i = 0; i < static_cast<int>(result_.vps.size()); ++i) {
    const VanishingPoint& vp = result_.vps[i];
    const QColor c = colourFor(i);
    painter.setPen(QPen(c, i == highlighted_ ? 4.0 : 2.5));
    painter.setBrush(Qt::NoBrush);
    if (!vp.atInfinity()) {
      const QPointF w = toWidget(vp.x, vp.y);
      if (area.contains(w)) {
        painter.drawEllipse(w, 9, 9);
        painter.drawLine(w - QPointF(4, 0), w + QPointF(4, 0));
        painter.drawLine(w - QPointF(0, 4), w + QPointF(0, 4));
        continue;
      }
    }
    // Outside the picture or at infinity: an arrow at the edge pointing towards it.
    const QPointF centre = area.center();
    QPointF d = vp.atInfinity() ? QPointF(vp.x, vp.y) : toWidget(vp.x, vp.y) - centre;
    const double n = std::hypot(d.x(), d.y());
    if (n <= 0) continue;
    d /= n;
    const double tx = std::abs(d.x()) > 1e-9 ? (area.width() / 2) / std::abs(d.x()) : 1e9;
    const double ty = std::abs(d.y()) > 1e-9 ? (area.height() / 2) / std::abs(d.y()) : 1e9;
    const QPointF tip = centre + d * std::min(tx, ty);
    const QPointF side(-d.y(), d.x());
    QPainterPath arrow;
    arrow.moveTo(tip);
    arrow.lineTo(tip - d * 16 + side * 7);
    arrow.lineTo(tip - d * 16 - side * 7);
    arrow.closeSubpath();
    painter.setBrush(c);
    painter.drawPath(arrow);
  }
}

}  // namespace vigil::widgets
