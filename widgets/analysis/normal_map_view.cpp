#include "vigil/widgets/analysis/normal_map_view.h"

#include "vigil/widgets/camera/camera_view.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QVBoxLayout>

#include <algorithm>

namespace vigil::widgets {

// One map: its title, the picture (aspect kept, nearest pixels so small regions stay
// sharp), and a legend bar with its three labels.
class MapPanel : public QWidget {
 public:
  MapPanel(QString title, QImage image, ColourScale scale, QStringList labels, QWidget* parent)
      : QWidget(parent),
        title_(std::move(title)),
        image_(std::move(image)),
        scale_(scale),
        labels_(std::move(labels)) {
    setMinimumSize(64, 110);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setAccessibleName(title_);
    setToolTip(title_);
  }
  QString title() const { return title_; }
  QImage image() const { return image_; }
  // A new picture of the same kind (the live maps replace them many times a second).
  void update(QString title, QImage image, QStringList labels) {
    title_ = std::move(title);
    image_ = std::move(image);
    labels_ = std::move(labels);
    setAccessibleName(title_);
    setToolTip(title_);
    QWidget::update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    const QFontMetrics fm = fontMetrics();
    const int line = fm.height();
    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.setPen(palette().color(QPalette::WindowText));
    // A narrow dock: the title elided (the whole of it in the tooltip) rather than cut.
    p.drawText(QRect(0, 0, width(), line), Qt::AlignHCenter | Qt::AlignVCenter,
               QFontMetrics(bold).elidedText(title_, Qt::ElideRight, width()));
    p.setFont(font());

    const int legendH = 12;
    const QRect pictureBounds(4, line + 4, width() - 8, height() - line - 4 - legendH - line - 10);
    if (!image_.isNull() && !pictureBounds.isEmpty()) {
      const QSize fitted = image_.size().scaled(pictureBounds.size(), Qt::KeepAspectRatio);
      const QRect target(pictureBounds.x() + (pictureBounds.width() - fitted.width()) / 2,
                         pictureBounds.y() + (pictureBounds.height() - fitted.height()) / 2,
                         fitted.width(), fitted.height());
      p.setRenderHint(QPainter::SmoothPixmapTransform, false);
      vigil::widgets::CameraView::drawImageBanded(p, target, image_);  // no wait on Qt's pool
      p.setPen(QColor(0x60, 0x64, 0x68));
      p.drawRect(target.adjusted(0, 0, -1, -1));
    }
    const QRect bar(8, height() - legendH - line - 4, width() - 16, legendH);
    p.drawImage(bar, legendBar(scale_, std::max(1, bar.width()), legendH));
    p.setPen(palette().color(QPalette::WindowText));
    const QRect text(bar.x(), bar.bottom() + 2, bar.width(), line);
    if (labels_.size() == 3) {
      // Labels never overlap: the middle one only where it fits between the ends, the ends
      // elided when even they do not fit side by side.
      const int gap = fm.horizontalAdvance(QLatin1Char(' ')) * 2;
      const int mid = fm.horizontalAdvance(labels_[1]);
      const int half = (text.width() - gap) / 2;
      // An end label that does not fit keeps its number ("−1 left" → "−1").
      auto fitted = [&](const QString& label, int room) {
        if (fm.horizontalAdvance(label) <= room) return label;
        const QString number = label.section(QLatin1Char(' '), 0, 0);
        return fm.horizontalAdvance(number) <= room ? number : fm.elidedText(label, Qt::ElideRight, room);
      };
      const QString l = fitted(labels_[0], half), r = fitted(labels_[2], half);
      p.drawText(text, Qt::AlignLeft | Qt::AlignTop, l);
      p.drawText(text, Qt::AlignRight | Qt::AlignTop, r);
      if (std::max(fm.horizontalAdvance(l), fm.horizontalAdvance(r)) + gap + mid / 2 <= text.width() / 2)
        p.drawText(text, Qt::AlignHCenter | Qt::AlignTop, labels_[1]);
    }
  }

 private:
  QString title_;
  QImage image_;
  ColourScale scale_;
  QStringList labels_;
};

NormalMapView::NormalMapView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 4, 6, 4);
  caption_ = new QLabel(this);
  caption_->setWordWrap(true);
  layout->addWidget(caption_);
  placeholderLabel_ = new QLabel(this);
  placeholderLabel_->setAlignment(Qt::AlignCenter);
  placeholderLabel_->setWordWrap(true);
  layout->addWidget(placeholderLabel_, 1);
  panelsBox_ = new QWidget(this);
  panelsLayout_ = new QHBoxLayout(panelsBox_);
  panelsLayout_->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(panelsBox_, 1);
  placeholder_ = tr("No analysis yet: draw a region on the camera, then Illuminate & analyse.");
  rebuild();
}

void NormalMapView::setNormalMap(const vigil::NormalMap& map) {
  map_ = map;
  hasMaps_ = !map.mask.empty();
  rebuild();
}

void NormalMapView::clear() {
  map_ = {};
  hasMaps_ = false;
  rebuild();
}

void NormalMapView::setCaption(const QString& text) {
  caption_->setText(text);
  caption_->setVisible(!text.isEmpty());
}
QString NormalMapView::caption() const { return caption_->text(); }

void NormalMapView::setPlaceholder(const QString& text) {
  placeholder_ = text;
  placeholderLabel_->setText(text);
}

int NormalMapView::panelCount() const { return static_cast<int>(panels_.size()); }
QString NormalMapView::panelTitle(int index) const {
  return index >= 0 && index < panels_.size() ? panels_[index]->title() : QString();
}
QImage NormalMapView::panelImage(int index) const {
  return index >= 0 && index < panels_.size() ? panels_[index]->image() : QImage();
}

void NormalMapView::rebuild() {
  placeholderLabel_->setText(placeholder_);
  placeholderLabel_->setVisible(!hasMaps_);
  panelsBox_->setVisible(hasMaps_);
  caption_->setVisible(!caption_->text().isEmpty());
  if (!hasMaps_) {
    qDeleteAll(panels_);
    panels_.clear();
    return;
  }

  struct Shown {
    QString title;
    QImage image;
    ColourScale scale;
    QStringList labels;
  };
  QVector<Shown> shown;
  const QLocale locale;
  auto add = [this, &shown](const QString& title, const cv::Mat& values, ColourScale scale,
                            double lo, double hi, const QStringList& labels) {
    shown.push_back({title, falseColour(values, map_.mask, scale, lo, hi), scale, labels});
  };
  add(tr("N_x (left – right)"), map_.nx, ColourScale::Diverging, -1.0, 1.0,
      {tr("−1 left"), QStringLiteral("0"), tr("+1 right")});
  if (map_.full3d())
    add(tr("N_y (down – up)"), map_.ny, ColourScale::Diverging, -1.0, 1.0,
        {tr("−1 down"), QStringLiteral("0"), tr("+1 up")});
  add(tr("N_z (towards the camera)"), map_.nz, ColourScale::Sequential, 0.0, 1.0,
      {tr("0 grazing"), locale.toString(0.5, 'f', 1), tr("1 facing")});
  // The albedo's scale runs to its largest valid value (a display choice).
  double maxAlbedo = 1.0;
  if (!map_.albedo.empty()) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(map_.albedo, &lo, &hi, nullptr, nullptr, map_.mask);
    if (hi > 0) maxAlbedo = hi;
  }
  add(tr("Albedo"), map_.albedo, ColourScale::Grey, 0.0, maxAlbedo,
      {QStringLiteral("0"), locale.toString(maxAlbedo / 2, 'f', 2),
       locale.toString(maxAlbedo, 'f', 2)});

  if (panels_.size() != shown.size()) {
    qDeleteAll(panels_);
    panels_.clear();
    for (const Shown& s : shown) {
      auto* panel = new MapPanel(s.title, s.image, s.scale, s.labels, panelsBox_);
      panelsLayout_->addWidget(panel);
      panels_.push_back(panel);
    }
    return;
  }
  for (int i = 0; i < shown.size(); ++i)
    panels_[i]->update(shown[i].title, shown[i].image, shown[i].labels);
}

void NormalMapView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    placeholder_ = tr("No analysis yet: draw a region on the camera, then Illuminate & analyse.");
    rebuild();
  }
  QWidget::changeEvent(event);
}

}  // namespace vigil::widgets
