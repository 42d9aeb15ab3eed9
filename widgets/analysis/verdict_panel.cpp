#include "vigil/widgets/verdict_panel.h"

#include <QEvent>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>

namespace vigil::widgets {

VerdictPanel::VerdictPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 6, 8, 6);
  title_ = new QLabel(this);
  title_->setAlignment(Qt::AlignCenter);
  title_->setWordWrap(true);
  QFont big = title_->font();
  if (big.pointSizeF() > 0)
    big.setPointSizeF(big.pointSizeF() * 2.2);
  else
    big.setPixelSize(qRound(big.pixelSize() * 2.2));
  big.setBold(true);
  title_->setFont(big);
  layout->addWidget(title_);
  detail_ = new QLabel(this);
  detail_->setAlignment(Qt::AlignHCenter | Qt::AlignTop);
  detail_->setWordWrap(true);
  layout->addWidget(detail_, 1);
  refresh();
}

QColor VerdictPanel::colourFor(const QString& verdict) {
  if (verdict == QLatin1String("knife")) return {0xe5, 0x39, 0x35};
  if (verdict == QLatin1String("umbrella")) return {0x43, 0xa0, 0x47};
  return {0xff, 0xb3, 0x00};
}

void VerdictPanel::showVerdict(const QString& verdict, double confidence, const QString& reason,
                               const QMap<QString, double>& distances) {
  state_ = State::Shown;
  verdict_ = verdict;
  confidence_ = confidence;
  reason_ = reason;
  distances_ = distances;
  refresh();
}

void VerdictPanel::showUnavailable() {
  state_ = State::Unavailable;
  refresh();
}

void VerdictPanel::showPending() {
  state_ = State::Pending;
  refresh();
}

void VerdictPanel::showFailure(const QString& message) {
  state_ = State::Failed;
  failure_ = message;
  refresh();
}

void VerdictPanel::clear() {
  state_ = State::Empty;
  refresh();
}

QString VerdictPanel::verdictText() const { return title_->text(); }
QString VerdictPanel::detailText() const { return detail_->text(); }

QColor VerdictPanel::verdictColour() const {
  return title_->palette().color(QPalette::WindowText);
}

void VerdictPanel::refresh() {
  QColor colour = palette().color(QPalette::WindowText);
  QString title, detail;
  switch (state_) {
    case State::Empty:
      title = tr("—");
      detail = tr("No verdict yet.");
      break;
    case State::Unavailable:
      colour = QColor(0x9e, 0x9e, 0x9e);
      title = tr("No verdict");
      detail = tr("Classification not available in this build: only the normal maps are shown.");
      break;
    case State::Pending:
      title = tr("…");
      detail = tr("Analysing…");
      break;
    case State::Failed:
      colour = QColor(0x9e, 0x9e, 0x9e);
      title = tr("No verdict");
      detail = failure_;
      break;
    case State::Shown: {
      colour = colourFor(verdict_);
      if (verdict_ == QLatin1String("knife"))
        title = tr("KNIFE");
      else if (verdict_ == QLatin1String("umbrella"))
        title = tr("UMBRELLA");
      else
        title = tr("UNCERTAIN");
      const QLocale locale;
      QStringList lines;
      lines << tr("Confidence: %1 %").arg(locale.toString(confidence_ * 100.0, 'f', 0));
      if (!reason_.isEmpty()) lines << reason_;
      if (!distances_.isEmpty()) {
        QStringList parts;
        for (auto it = distances_.cbegin(); it != distances_.cend(); ++it)
          parts << tr("%1 %2").arg(it.key(), locale.toString(it.value(), 'f', 3));
        lines << tr("Template distances: %1").arg(parts.join(QStringLiteral(", ")));
      }
      detail = lines.join(QLatin1Char('\n'));
      break;
    }
  }
  QPalette p = title_->palette();
  p.setColor(QPalette::WindowText, colour);
  title_->setPalette(p);
  title_->setText(title);
  detail_->setText(detail);
}

void VerdictPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && title_) refresh();
  QWidget::changeEvent(event);
}

}  // namespace vigil::widgets
