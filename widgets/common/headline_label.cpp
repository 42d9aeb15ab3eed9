#include "vigil/widgets/common/headline_label.h"

#include <QApplication>

namespace vigil::widgets {

HeadlineLabel::HeadlineLabel(double factor, QWidget* parent) : QLabel(parent), factor_(factor) {
  followApplicationFont();
  // The label's own font is explicit, so Qt's propagation of a new application font would
  // leave its size where it was: follow the application's signal instead.
  connect(qApp, &QGuiApplication::fontChanged, this, &HeadlineLabel::followApplicationFont);
}

void HeadlineLabel::followApplicationFont() {
  QFont big = QApplication::font(this);
  if (big.pointSizeF() > 0)
    big.setPointSizeF(big.pointSizeF() * factor_);
  else if (big.pixelSize() > 0)
    big.setPixelSize(qRound(big.pixelSize() * factor_));
  big.setBold(true);
  setFont(big);
}

}  // namespace vigil::widgets
