#include "vigil/widgets/review/incident_filter_bar.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDate>
#include <QDateTime>
#include <QDateEdit>
#include <QHBoxLayout>
#include <QLabel>

#include "vigil/widgets/common/shown_text.h"
#include <QLineEdit>
#include <QToolButton>

namespace vigil::widgets {

namespace {

QString isoDay(const QDate& day) { return day.toString(Qt::ISODate); }

}  // namespace

IncidentFilterBar::IncidentFilterBar(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 2, 4, 2);
  const QDate today = QDateTime::currentDateTimeUtc().date();  // the log keeps UTC
  useFrom_ = new QCheckBox(tr("From"), this);
  from_ = new QDateEdit(today.addDays(-31), this);
  useTo_ = new QCheckBox(tr("To"), this);
  to_ = new QDateEdit(today, this);
  for (QDateEdit* edit : {from_, to_}) {
    edit->setCalendarPopup(true);
    edit->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    edit->setEnabled(false);
  }
  camera_ = new QComboBox(this);
  camera_->addItem(tr("All cameras"), QString());
  camera_->setMinimumContentsLength(12);
  verdict_ = new QComboBox(this);
  verdict_->addItem(tr("Any verdict"), QString());
  verdict_->addItem(tr("Knife"), QStringLiteral("knife"));
  verdict_->addItem(tr("Umbrella"), QStringLiteral("umbrella"));
  verdict_->addItem(tr("Uncertain"), QStringLiteral("uncertain"));
  review_ = new QComboBox(this);
  review_->addItem(tr("Any review state"), QString());
  review_->addItem(tr("New"), QStringLiteral("new"));
  review_->addItem(tr("Reviewed"), QStringLiteral("reviewed"));
  review_->addItem(tr("Escalated"), QStringLiteral("escalated"));
  tag_ = new QLineEdit(this);
  tag_->setPlaceholderText(tr("Tag"));
  tag_->setClearButtonEnabled(true);
  tag_->setMaximumWidth(160);
  auto* clear = new QToolButton(this);
  clear->setText(tr("Clear filters"));

  row->addWidget(useFrom_);
  row->addWidget(from_);
  row->addWidget(useTo_);
  row->addWidget(to_);
  row->addWidget(camera_);
  row->addWidget(verdict_);
  row->addWidget(review_);
  row->addWidget(tag_);
  row->addWidget(clear);
  row->addStretch(1);

  tagDelay_.setSingleShot(true);
  tagDelay_.setInterval(300);
  connect(&tagDelay_, &QTimer::timeout, this, &IncidentFilterBar::filterChanged);
  connect(tag_, &QLineEdit::textChanged, this, [this] { tagDelay_.start(); });
  connect(useFrom_, &QCheckBox::toggled, from_, &QWidget::setEnabled);
  connect(useTo_, &QCheckBox::toggled, to_, &QWidget::setEnabled);
  for (QCheckBox* box : {useFrom_, useTo_})
    connect(box, &QCheckBox::toggled, this, &IncidentFilterBar::filterChanged);
  for (QDateEdit* edit : {from_, to_})
    connect(edit, &QDateEdit::dateChanged, this, &IncidentFilterBar::filterChanged);
  for (QComboBox* box : {camera_, verdict_, review_})
    connect(box, &QComboBox::currentIndexChanged, this, &IncidentFilterBar::filterChanged);
  connect(clear, &QToolButton::clicked, this, &IncidentFilterBar::clearFilters);
}

incidents::IncidentFilter IncidentFilterBar::filter() const {
  incidents::IncidentFilter f;
  if (useFrom_->isChecked()) f.since = isoDay(from_->date()).toStdString();
  if (useTo_->isChecked()) f.until = isoDay(to_->date().addDays(1)).toStdString();
  const QString camera = camera_->currentData().toString();
  if (!camera.isEmpty()) f.camera = camera.toStdString();
  const QString verdict = verdict_->currentData().toString();
  if (!verdict.isEmpty()) f.verdict = verdict.toStdString();
  const QString review = review_->currentData().toString();
  if (!review.isEmpty()) f.review = incidents::reviewStateFromString(review.toStdString());
  const QString tag = tag_->text().trimmed();
  if (!tag.isEmpty()) f.tag = tag.toStdString();
  return f;
}

void IncidentFilterBar::setCameras(const QStringList& cameras) {
  const QString current = camera_->currentData().toString();
  const QSignalBlocker block(camera_);
  while (camera_->count() > 1) camera_->removeItem(1);
  for (const QString& name : cameras) camera_->addItem(shownLine(name, 80), name);  // stored names, shown safely
  const int index = camera_->findData(current);
  camera_->setCurrentIndex(index < 0 ? 0 : index);
  if (index < 0 && !current.isEmpty()) emit filterChanged();
}

void IncidentFilterBar::clearFilters() {
  {
    const QSignalBlocker b1(useFrom_), b2(useTo_), b3(camera_), b4(verdict_), b5(review_), b6(tag_);
    useFrom_->setChecked(false);
    useTo_->setChecked(false);
    from_->setEnabled(false);
    to_->setEnabled(false);
    camera_->setCurrentIndex(0);
    verdict_->setCurrentIndex(0);
    review_->setCurrentIndex(0);
    tag_->clear();
  }
  tagDelay_.stop();
  emit filterChanged();
}

}  // namespace vigil::widgets
