#include "vigil/widgets/analysis/verdict_panel.h"
#include "vigil/widgets/common/headline_label.h"

#include "vigil/widgets/analysis/distance_chart.h"
#include "vigil/widgets/analysis/verdict_wording.h"

#include <QAction>
#include <QEvent>
#include <QLabel>
#include <QLocale>
#include <QToolButton>
#include <QVBoxLayout>

namespace vigil::widgets {

VerdictPanel::VerdictPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 6, 8, 6);
  // The verdict and its reason may come from a stored incident: plain text, never markup.
  title_ = new HeadlineLabel(2.2, this);
  title_->setTextFormat(Qt::PlainText);
  title_->setAlignment(Qt::AlignCenter);
  title_->setWordWrap(true);
  title_->setAutoFillBackground(true);
  title_->setMargin(6);
  layout->addWidget(title_);
  detail_ = new QLabel(this);
  detail_->setTextFormat(Qt::PlainText);
  detail_->setAlignment(Qt::AlignHCenter | Qt::AlignTop);
  detail_->setWordWrap(true);
  detail_->setTextFormat(Qt::PlainText);
  layout->addWidget(detail_);
  object_ = new QLabel(this);
  object_->setAlignment(Qt::AlignHCenter | Qt::AlignTop);
  object_->setWordWrap(true);
  object_->setTextFormat(Qt::PlainText);
  object_->hide();
  layout->addWidget(object_);
  distanceChart_ = new DistanceChart(this);
  layout->addWidget(distanceChart_, 2);
  profileChart_ = new ProfileChart(this);
  layout->addWidget(profileChart_, 3);
  auto* row = new QHBoxLayout;
  raiseButton_ = new QToolButton(this);
  raiseButton_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  raiseButton_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  raiseButton_->hide();
  row->addWidget(raiseButton_, 1);
  incident_ = new QLabel(this);
  incident_->setTextFormat(Qt::PlainText);
  incident_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  incident_->hide();
  row->addWidget(incident_, 1);
  layout->addLayout(row);
  refresh();
}

QColor VerdictPanel::colourFor(vigil::VerdictLabel label) {
  switch (label) {
    case vigil::VerdictLabel::Knife: return {0xe5, 0x39, 0x35};
    case vigil::VerdictLabel::Umbrella: return {0x43, 0xa0, 0x47};
    case vigil::VerdictLabel::Uncertain: break;
  }
  return {0xff, 0xb3, 0x00};
}

void VerdictPanel::showVerdict(const vigil::VerdictAccount& verdict, const QMap<QString, double>& distances,
                               const QString& objectProblem) {
  state_ = State::Shown;
  verdict_ = verdict;
  objectProblem_ = objectProblem;
  storedReason_.reset();
  distances_ = distances;
  refresh();
}

void VerdictPanel::showStoredVerdict(vigil::VerdictLabel label, double confidence, const QString& storedReason,
                                     const QMap<QString, double>& distances) {
  state_ = State::Shown;
  verdict_ = {};
  verdict_.label = label;
  verdict_.confidence = confidence;
  objectProblem_.clear();
  storedReason_ = storedReason;
  distances_ = distances;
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

void VerdictPanel::setProfiles(const ProfileSet& profiles) { profileChart_->setProfiles(profiles); }

void VerdictPanel::showNoProfile(const QString& why) { profileChart_->showNone(why); }

void VerdictPanel::setRaiseAction(QAction* action) {
  raiseButton_->setDefaultAction(action);
  raiseButton_->setVisible(action != nullptr);
}

void VerdictPanel::setIncidentText(const QString& text) {
  incident_->setText(text);
  incident_->setVisible(!text.isEmpty());
}

QString VerdictPanel::incidentText() const { return incident_->text(); }

QString VerdictPanel::verdictText() const { return title_->text(); }
QString VerdictPanel::detailText() const { return detail_->text(); }
QString VerdictPanel::objectText() const { return object_->text(); }

QColor VerdictPanel::verdictColour() const { return colour_; }

void VerdictPanel::refresh() {
  QColor colour = QColor(0x3a, 0x3e, 0x44);
  QString title, detail, object;
  switch (state_) {
    case State::Empty:
      title = tr("—");
      detail = tr("No verdict yet.");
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
      colour = colourFor(verdict_.label);
      title = verdictTitle(verdict_.label);
      const QLocale locale;
      QStringList lines;
      lines << tr("Confidence: %1 %").arg(locale.toString(verdict_.confidence * 100.0, 'f', 0));
      const QString reason = storedReason_ ? *storedReason_ : verdictReasonText(verdict_);
      if (!reason.isEmpty()) lines << reason;
      const QString geometry = geometryLine(verdict_);
      if (!geometry.isEmpty()) lines << geometry;
      detail = lines.join(QLatin1Char('\n'));
      object = objectLine(verdict_);
      if (object.isEmpty() && !objectProblem_.isEmpty())
        object = tr("Object class not available: %1").arg(objectProblem_);
      break;
    }
  }
  // A band of the verdict's colour with black or white text, whichever reads better.
  colour_ = colour;
  QPalette p = title_->palette();
  p.setColor(QPalette::Window, colour);
  p.setColor(QPalette::WindowText, qGray(colour.rgb()) > 140 ? Qt::black : Qt::white);
  // The texts, the chart and the object line change together: one layout pass for all,
  // posted (as for any geometry change), instead of one at once for each widget shown.
  layout()->setEnabled(false);
  title_->setPalette(p);
  // Hidden, the chart keeps its last bars: the next verdict changes them in place.
  const bool chartShown = state_ == State::Shown && !distances_.isEmpty();
  if (chartShown) distanceChart_->setDistances(distances_);
  distanceChart_->setVisible(chartShown);
  title_->setText(title);
  detail_->setText(detail);
  object_->setText(object);
  object_->setVisible(!object.isEmpty());
  layout()->setEnabled(true);
  layout()->invalidate();
}

void VerdictPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && title_) refresh();
  QWidget::changeEvent(event);
}

}  // namespace vigil::widgets
