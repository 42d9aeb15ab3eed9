#include "vigil/widgets/alarms/zone_alarm_list.h"
#include "vigil/widgets/common/headline_label.h"

#include <QEvent>
#include <QLabel>

#include "vigil/widgets/common/shown_text.h"
#include <QListWidget>
#include <QLocale>
#include <QVBoxLayout>

namespace vigil::widgets {

ZoneAlarmList::ZoneAlarmList(QWidget* parent) : QWidget(parent) {
  status_ = new HeadlineLabel(1.35, this);
  status_->setObjectName(QStringLiteral("zoneStatus"));
  status_->setTextFormat(Qt::PlainText);  // zone names come from the zones file
  status_->setAlignment(Qt::AlignCenter);
  status_->setWordWrap(true);
  status_->setMargin(6);
  list_ = new QListWidget(this);
  list_->setObjectName(QStringLiteral("zoneAlarmEntries"));
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(status_);
  layout->addWidget(list_, 1);
  setFocusProxy(list_);  // the keyboard browses the entries
  refresh();
}

QString ZoneAlarmList::statusText() const { return status_->text(); }
int ZoneAlarmList::entryCount() const { return list_->count(); }
QString ZoneAlarmList::entryText(int row) const {
  const QListWidgetItem* item = list_->item(row);
  return item ? item->text() : QString();
}

void ZoneAlarmList::setState(State state, const QStringList& occupied) {
  if (state == state_ && occupied == occupied_) return;
  state_ = state;
  occupied_ = occupied;
  refresh();
}

void ZoneAlarmList::addEntry(const QDateTime& when, const QString& zone, bool entered, int person) {
  entries_.push_back({when, zone, entered, person});
  auto* item = new QListWidgetItem(textOf(entries_.back()));
  if (entered) item->setForeground(QColor(0xff, 0x8a, 0x80));
  list_->insertItem(0, item);
  while (entries_.size() > kMaxEntries) {
    entries_.removeFirst();
    delete list_->takeItem(list_->count() - 1);
  }
}

void ZoneAlarmList::clearEntries() {
  entries_.clear();
  list_->clear();
}

QString ZoneAlarmList::textOf(const Entry& entry) const {
  const QString time = QLocale().toString(entry.when.time(), QStringLiteral("HH:mm:ss"));
  const QString zone = shownLine(entry.zone, 80);
  return entry.entered ? tr("%1  %2: person %3 entered").arg(time, zone).arg(entry.person)
                       : tr("%1  %2: person %3 left").arg(time, zone).arg(entry.person);
}

void ZoneAlarmList::refresh() {
  QString text;
  QString colours;
  switch (state_) {
    case State::NoZones:
      text = tr("No danger zone on this camera");
      colours = QStringLiteral("background:#37474f; color:#eceff1;");
      break;
    case State::Learning:
      text = tr("Zone watch: learning the empty scene…");
      colours = QStringLiteral("background:#37474f; color:#eceff1;");
      break;
    case State::Clear:
      text = tr("Zones clear");
      colours = QStringLiteral("background:#1b5e20; color:#ffffff;");
      break;
    case State::Alarm:
      text = tr("ALARM: someone in %1").arg(shownLine(occupied_.join(QStringLiteral(", ")), 200));
      colours = QStringLiteral("background:#c62828; color:#ffffff;");
      break;
  }
  status_->setText(text);
  status_->setStyleSheet(QStringLiteral("QLabel { %1 border-radius:4px; }").arg(colours));
  for (int row = 0; row < list_->count(); ++row)
    list_->item(row)->setText(textOf(entries_[entries_.size() - 1 - row]));
}

void ZoneAlarmList::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) refresh();
  QWidget::changeEvent(event);
}

}  // namespace vigil::widgets
