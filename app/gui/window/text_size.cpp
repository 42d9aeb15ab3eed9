#include "window/text_size.h"

#include <QAction>
#include <QApplication>
#include <QFont>

#include <algorithm>
#include <cmath>

namespace vigil::gui {

namespace {

// The font the application started with, before any scaling.
QFont& baseFont() {
  static QFont font = QApplication::font();
  return font;
}

double current = 1.0;

void applyToApplication(double scale) {
  QFont f = baseFont();
  if (f.pointSizeF() > 0) f.setPointSizeF(f.pointSizeF() * scale);
  else if (f.pixelSize() > 0) f.setPixelSize(static_cast<int>(std::lround(f.pixelSize() * scale)));
  QApplication::setFont(f);
  current = scale;
}

double clampScale(double s) {
  if (!std::isfinite(s)) return 1.0;
  return std::round(std::clamp(s, TextSize::kMin, TextSize::kMax) * 10.0) / 10.0;
}

}  // namespace

const widgets::SettingsEntry<double> TextSize::kScale(
    QStringLiteral("ui/textScale"), 1.0, QStringLiteral("Text size relative to the system's (0.8 to 2.0)"));

TextSize::TextSize(QObject* parent) : QObject(parent) {
  larger_ = new QAction(this);
  larger_->setObjectName(QStringLiteral("largerTextAction"));
  larger_->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Plus), QKeySequence(Qt::CTRL | Qt::Key_Equal)});
  smaller_ = new QAction(this);
  smaller_->setObjectName(QStringLiteral("smallerTextAction"));
  smaller_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Minus));
  normal_ = new QAction(this);
  normal_->setObjectName(QStringLiteral("normalTextAction"));
  auto scaleTo = [this](auto target) {
    return [this, target] {
      setScale(target());
      updateActions();
    };
  };
  connect(larger_, &QAction::triggered, this, scaleTo([] { return scale() + kStep; }));
  connect(smaller_, &QAction::triggered, this, scaleTo([] { return scale() - kStep; }));
  connect(normal_, &QAction::triggered, this, scaleTo([] { return 1.0; }));
  retranslate();
}

void TextSize::retranslate() {
  larger_->setText(tr("&Larger text"));
  smaller_->setText(tr("S&maller text"));
  normal_->setText(tr("Normal te&xt size"));
  updateActions();
}

void TextSize::updateActions() {
  larger_->setEnabled(scale() < kMax - 1e-9);
  smaller_->setEnabled(scale() > kMin + 1e-9);
  const QString now = tr("Text at %1 % of the normal size").arg(qRound(100.0 * scale()));
  for (QAction* a : {larger_, smaller_, normal_}) a->setStatusTip(now);
}

void TextSize::applySaved() {
  baseFont();  // remember the unscaled font first
  applyToApplication(clampScale(kScale.value()));
}

double TextSize::scale() { return current; }

void TextSize::setScale(double scale) {
  baseFont();
  const double s = clampScale(scale);
  applyToApplication(s);
  kScale.setValue(s);
}

}  // namespace vigil::gui
