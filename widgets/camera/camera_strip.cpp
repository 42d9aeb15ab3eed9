#include "vigil/widgets/camera/camera_strip.h"

#include <QHBoxLayout>
#include <QPixmap>
#include <QToolButton>

#include "vigil/widgets/common/shown_text.h"

namespace vigil::widgets {

CameraStrip::CameraStrip(QWidget* parent) : QWidget(parent) {
  layout_ = new QHBoxLayout(this);
  layout_->setContentsMargins(4, 2, 4, 2);
  layout_->setSpacing(6);
  layout_->addStretch(1);
}

int CameraStrip::addCamera(const QString& name) {
  Tile tile;
  tile.name = name;
  tile.button = new QToolButton(this);
  tile.button->setToolButtonStyle(Qt::ToolButtonTextUnderIcon);
  tile.button->setCheckable(true);
  tile.button->setAutoRaise(true);
  tile.button->setIconSize(QSize(kThumbWidth, kThumbWidth * 3 / 4));
  tile.button->setFocusPolicy(Qt::StrongFocus);
  const int index = static_cast<int>(tiles_.size());
  tile.button->setObjectName(QStringLiteral("cameraTile%1").arg(index));
  connect(tile.button, &QToolButton::clicked, this, [this, index] {
    setCurrent(index);
    emit cameraRequested(index);
  });
  layout_->insertWidget(index, tile.button);
  tiles_.push_back(tile);
  refresh(index);
  if (current_ < 0) setCurrent(index);
  return index;
}

void CameraStrip::setCameraName(int index, const QString& name) {
  if (index < 0 || index >= tiles_.size()) return;
  tiles_[index].name = name;
  refresh(index);
}

void CameraStrip::setThumbnail(int index, const QImage& image) {
  if (index < 0 || index >= tiles_.size()) return;
  Tile& tile = tiles_[index];
  tile.hasPicture = !image.isNull();
  const QSize size = tile.button->iconSize();
  tile.button->setIcon(image.isNull() ? QIcon()
                                      : QIcon(QPixmap::fromImage(image.scaled(
                                            size, Qt::KeepAspectRatio, Qt::SmoothTransformation))));
}

void CameraStrip::setHealth(int index, const QString& text, bool healthy) {
  if (index < 0 || index >= tiles_.size()) return;
  // The live tile's health comes 4 times a second: restyle only on a change.
  if (tiles_[index].health == text && tiles_[index].healthy == healthy) return;
  tiles_[index].health = text;
  tiles_[index].healthy = healthy;
  refresh(index);
}

void CameraStrip::setOrientation(Qt::Orientation orientation) {
  layout_->setDirection(orientation == Qt::Vertical ? QBoxLayout::TopToBottom : QBoxLayout::LeftToRight);
}

Qt::Orientation CameraStrip::orientation() const {
  return layout_->direction() == QBoxLayout::TopToBottom ? Qt::Vertical : Qt::Horizontal;
}

void CameraStrip::setCurrent(int index) {
  current_ = index;
  for (int i = 0; i < tiles_.size(); ++i) tiles_[i].button->setChecked(i == index);
}

QString CameraStrip::tileText(int index) const {
  return index >= 0 && index < tiles_.size() ? tiles_[index].button->text() : QString();
}

bool CameraStrip::hasThumbnail(int index) const {
  return index >= 0 && index < tiles_.size() && tiles_[index].hasPicture;
}

void CameraStrip::refresh(int index) {
  Tile& tile = tiles_[index];
  // The camera's name comes from its source (a device, a folder, a configuration).
  const QString name = shownLine(tile.name, 60);
  tile.button->setText(tile.health.isEmpty() ? name : name + QLatin1Char('\n') + tile.health);
  tile.button->setStyleSheet(tile.healthy ? QString()
                                          : QStringLiteral("QToolButton { color: #ff5252; }"));
  tile.button->setToolTip(plainToolTip(tile.button->text()));
}

}  // namespace vigil::widgets
