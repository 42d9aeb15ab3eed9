#pragma once
// The supervisor's review screen (issue 7): the incident browser (filters, a paged sortable
// table, keyboard navigation) beside the incident view (frames, maps, verdict, notes, tags,
// hashes, audit trail) with mark reviewed / escalate / hold / add note, and export of the
// signed evidence file with its PDF report, progress shown. Every store call runs on the
// store's thread (one at a time, in order); the GUI thread only shows results. The store
// enforces the roles; the window only hides what the user may not do. On a log on a
// PostgreSQL server the list reloads when another workstation commits an incident (LISTEN /
// NOTIFY on a connection of its own, watched on the GUI thread without waiting).

#include <QFutureWatcher>
#include <QMainWindow>
#include <QThreadPool>
#include <QTimer>

#include <memory>

#include "vigil/incidents/change_listener.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/widgets/review/incident_view.h"

class QAction;
class QLabel;
class QMenu;
class QSocketNotifier;
class QTableView;

namespace vigil::widgets {
class IncidentFilterBar;
}

namespace vigil::gui {

class IncidentTableModel;

class ReviewWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `storeThread`: the one thread that uses `store` (shared with the incident recorder).
  ReviewWindow(std::shared_ptr<incidents::IncidentStore> store, const incidents::Actor& actor,
               QThreadPool* storeThread, QWidget* parent = nullptr);
  ~ReviewWindow() override;  // waits for store calls in progress

  bool supervisor() const;
  // Exports incident `id` to `evidenceFile` and, when `pdfFile` is not empty, its report.
  void startExport(qint64 id, const QString& evidenceFile, const QString& pdfFile);
  bool exporting() const { return exportWatcher_.isRunning(); }
  // Evidence ▸ Rotate the station key (supervisors): a new key signs later exports, the old
  // one is retired (incidents::StationKey::rotate), audited by the store. The question
  // first (askKeyRotation), or at once (startKeyRotation; scripts, tests).
  QAction* rotateKeyAction() const { return rotateKey_; }
  void askKeyRotation();
  void startKeyRotation();
  // Selects `row` of the table (keyboard users and scripts).
  void selectRow(int row);

  widgets::IncidentFilterBar* filterBar() const { return filters_; }
  QTableView* table() const { return table_; }
  IncidentTableModel* model() const { return model_; }
  widgets::IncidentView* incidentView() const { return view_; }

 signals:
  void incidentShown(qint64 id);
  void exportFinished(bool ok, const QString& message);
  void actionFailed(const QString& message);
  void keyRotated(bool ok, const QString& message);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Loaded {
    widgets::IncidentDetails details;
    QString error;
  };
  void retranslate();
  void applyFilters();
  void reloadCameras();
  void currentRowChanged();
  void loadIncident(qint64 id);
  void incidentLoaded();
  // Runs `action` on the store's thread; then refreshes the rows and the shown incident.
  void runAction(qint64 id, std::function<void(incidents::IncidentStore&, const incidents::Actor&)> action);
  void askExport(qint64 id);
  void updateStatus();
  // Live review on a server log: other workstations' new incidents appear within a second.
  void startListening();
  void changesArrived();

  std::shared_ptr<incidents::IncidentStore> store_;
  incidents::Actor actor_;
  QThreadPool* storeThread_;
  widgets::IncidentFilterBar* filters_ = nullptr;
  QTableView* table_ = nullptr;
  IncidentTableModel* model_ = nullptr;
  widgets::IncidentView* view_ = nullptr;
  QLabel* status_ = nullptr;
  QTimer selectionDelay_;  // arrow keys held down do not read every incident passed
  qint64 wanted_ = 0;      // the incident to show once the current load is done
  QFutureWatcher<Loaded> loadWatcher_;
  QFutureWatcher<QString> actionWatcher_;
  QFutureWatcher<QString> exportWatcher_;
  QFutureWatcher<std::vector<std::string>> camerasWatcher_;
  QFutureWatcher<QString> keyWatcher_;
  QMenu* evidenceMenu_ = nullptr;
  QAction* rotateKey_ = nullptr;
  qint64 actionId_ = 0;
  std::unique_ptr<incidents::ChangeListener> listener_;
  QSocketNotifier* changes_ = nullptr;
  QTimer relisten_;  // after a lost connection, listen again a little later
};

}  // namespace vigil::gui
