#include "vigil/widgets/overlays/cluster_overlay.h"

#include "vigil/widgets/camera/camera_view.h"

#include <QLocale>
#include <QPainter>

namespace vigil::widgets {

QColor ClusterOverlay::colourFor(int index) {
  // Hues spread by the golden angle: neighbours in the list never look alike.
  const int hue = static_cast<int>(std::lround(index * 137.508)) % 360;
  return QColor::fromHsv(hue, 200, 255);
}

void ClusterOverlay::setResult(const vigil::segment::FcmResult& result) {
  centres_.clear();
  share_.clear();
  tint_ = QImage();
  if (result.labels.empty() || result.labels.type() != CV_8UC1) {
    emit changed();
    return;
  }
  const int n = static_cast<int>(result.centres.size());
  QVector<QRgb> palette(256, qRgba(0, 0, 0, 0));
  for (int i = 0; i < n && i < 256; ++i) {
    const QColor c = colourFor(i);
    palette[i] = qPremultiply(qRgba(c.red(), c.green(), c.blue(), 110));
    const cv::Vec3d& bgr = result.centres[i];
    centres_.push_back(QColor(qBound(0, int(bgr[2]), 255), qBound(0, int(bgr[1]), 255),
                              qBound(0, int(bgr[0]), 255)));
    share_.push_back(i < static_cast<int>(result.share.size()) ? result.share[i] : 0.0);
  }
  const cv::Mat& labels = result.labels;
  // Premultiplied: the format the painter blends without converting the image first.
  tint_ = QImage(labels.cols, labels.rows, QImage::Format_ARGB32_Premultiplied);
  for (int y = 0; y < labels.rows; ++y) {
    const uchar* in = labels.ptr<uchar>(y);
    auto* out = reinterpret_cast<QRgb*>(tint_.scanLine(y));
    for (int x = 0; x < labels.cols; ++x) out[x] = palette[in[x]];
  }
  emit changed();
}

void ClusterOverlay::clear() {
  if (tint_.isNull()) return;
  tint_ = QImage();
  centres_.clear();
  share_.clear();
  emit changed();
}

void ClusterOverlay::paint(QPainter& painter, const CameraView& view) const {
  const QRectF picture = view.displayRect();
  if (picture.isEmpty()) return;
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  CameraView::drawImageBanded(painter, picture, tint_);

  // Legend in the top-left corner of the view.
  const QFontMetrics fm = painter.fontMetrics();
  const int line = fm.height() + 4;
  const QLocale locale;
  int width = 0;
  QStringList texts;
  for (int i = 0; i < centres_.size(); ++i) {
    texts << tr("%1: %2 %").arg(i + 1).arg(locale.toString(100.0 * share_[i], 'f', 0));
    width = std::max(width, fm.horizontalAdvance(texts.back()));
  }
  const QRect box(8, 8, width + 2 * line + 16, line * static_cast<int>(texts.size()) + 8);
  painter.fillRect(box, QColor(0, 0, 0, 160));
  for (int i = 0; i < texts.size(); ++i) {
    const QRect swatch(box.x() + 6, box.y() + 4 + i * line + 2, line - 4, line - 4);
    painter.fillRect(swatch, colourFor(i));
    painter.fillRect(swatch.adjusted(line / 2 + 2, 0, line / 2 + 2, 0), centres_[i]);
    painter.setPen(Qt::white);
    painter.drawText(QRect(swatch.right() + line / 2 + 8, swatch.y() - 2, width + 4, line),
                     Qt::AlignLeft | Qt::AlignVCenter, texts[i]);
  }
}

}  // namespace vigil::widgets
