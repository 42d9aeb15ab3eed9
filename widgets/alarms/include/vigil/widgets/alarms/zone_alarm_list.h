#pragma once
// The zone alarms for the operator: a status line in large type on a colour a control room
// reads at a glance (red while someone stands in a danger zone, green when every zone is
// clear, grey while the watch learns the empty scene or has no zone), and the list of
// entries and exits with their time and zone, newest on top. Display only: the events come
// from the engine's zone watch through the application.

#include <QDateTime>
#include <QString>
#include <QStringList>
#include <QWidget>

class QLabel;
class QListWidget;

namespace vigil::widgets {

class ZoneAlarmList : public QWidget {
  Q_OBJECT

 public:
  enum class State { NoZones, Learning, Clear, Alarm };
  // Older entries are dropped beyond this many (a twelve-hour shift stays browsable).
  static constexpr int kMaxEntries = 500;

  explicit ZoneAlarmList(QWidget* parent = nullptr);

  State state() const { return state_; }
  QString statusText() const;
  int entryCount() const;
  // Entry `row` as shown (0: the newest).
  QString entryText(int row) const;

 public slots:
  // `occupied`: the shown names of the zones someone stands in (Alarm).
  void setState(vigil::widgets::ZoneAlarmList::State state, const QStringList& occupied = {});
  // One event; `entered` false for a person leaving the zone.
  void addEntry(const QDateTime& when, const QString& zone, bool entered, int person);
  void clearEntries();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Entry {
    QDateTime when;
    QString zone;
    bool entered = true;
    int person = 0;
  };
  QString textOf(const Entry& entry) const;
  void refresh();

  State state_ = State::NoZones;
  QStringList occupied_;
  QVector<Entry> entries_;  // oldest first
  QLabel* status_ = nullptr;
  QListWidget* list_ = nullptr;
};

}  // namespace vigil::widgets
