#include "vigil/widgets/overlays/needle_overlay.h"

#include "vigil/widgets/camera/camera_view.h"

#include <QPainter>
#include <QPen>

#include <cmath>

namespace vigil::widgets {

void NeedleOverlay::setNormalMap(const vigil::NormalMap& map, const QPoint& origin) {
  map_ = map;
  origin_ = origin;
  emit changed();
}

void NeedleOverlay::clear() {
  if (map_.mask.empty()) return;
  map_ = {};
  emit changed();
}

QRect NeedleOverlay::imageRect() const {
  if (map_.mask.empty()) return {};
  return {origin_, QSize(map_.mask.cols, map_.mask.rows)};
}

void NeedleOverlay::paint(QPainter& painter, const CameraView& view) const {
  if (map_.mask.empty() || map_.nx.empty()) return;
  const QRectF area = view.imageToWidget(QRectF(imageRect()));
  if (area.width() < 2 || area.height() < 2) return;
  painter.setRenderHint(QPainter::Antialiasing, true);
  QPen pen(colour());
  pen.setWidthF(1.6);
  pen.setCapStyle(Qt::RoundCap);
  painter.setPen(pen);
  const double half = 0.45 * kSpacing;
  const bool withY = map_.full3d();
  // Grid centred in the region so that small regions still get a needle in the middle.
  const int cols = std::max(1, static_cast<int>(area.width() / kSpacing));
  const int rows = std::max(1, static_cast<int>(area.height() / kSpacing));
  const double stepX = area.width() / cols, stepY = area.height() / rows;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const QPointF centre(area.left() + (c + 0.5) * stepX, area.top() + (r + 0.5) * stepY);
      const QPointF image = view.widgetToImage(centre);
      const int x = static_cast<int>(std::floor(image.x())) - origin_.x();
      const int y = static_cast<int>(std::floor(image.y())) - origin_.y();
      if (x < 0 || y < 0 || x >= map_.mask.cols || y >= map_.mask.rows) continue;
      if (!map_.mask.at<uchar>(y, x)) continue;
      const double nx = map_.nx.at<float>(y, x);
      const double ny = withY ? map_.ny.at<float>(y, x) : 0.0;
      // Image y runs down, the normal's y up.
      const QPointF tip(centre.x() + 2 * half * nx, centre.y() - 2 * half * ny);
      painter.drawLine(centre, tip);
      painter.drawPoint(centre);
    }
  }
}

}  // namespace vigil::widgets
