#pragma once
// "Raise incident": stores an analysis (the frames, the maps inside the region, the verdict)
// in the station's incident log (engine/incidents IncidentStore) as the logged-in user, on a
// worker thread of its own (one at a time, in order), and reports the incident id. The
// store and the user come from the login (setSession); without a session nothing can be
// raised. The database lives under the application's data folder unless the setting
// kDatabasePath names another file.

#include "analysis/analysis_run.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/widgets/common/settings_entry.h"

#include <QFutureWatcher>
#include <QObject>
#include <QVector>
#include <QString>
#include <QThreadPool>

#include <memory>
#include <optional>

namespace vigil::gui {

// What an incident records beyond the analysis itself (the VPs and colour clusters come from
// the analysed frame, found when the incident is stored).
struct IncidentContext {
  QString camera;  // the camera's name
};

// Turns an analysis into the store's NewIncident (the engine's incidentFromAnalysis, with the
// VPs and clusters of the analysed ambient frame). Any thread; throws InputError for a result
// without an analysis.
incidents::NewIncident makeIncident(const AnalysisResult& result, const IncidentContext& context);

class IncidentRecorder : public QObject {
  Q_OBJECT

 public:
  // The incident database file (empty: defaultDatabasePath()).
  static const widgets::SettingsEntry<QString> kDatabasePath;
  // <application data folder>/incidents.sqlite
  static QString defaultDatabasePath();
  // kDatabasePath's value, or the default.
  static QString databasePath();
  // A postgresql:// URI rather than a file.
  static bool isServerLog(const QString& location);
  // The local spool of a server log (incidents-spool.sqlite beside the default log file):
  // an incident raised while the server is away goes there, forwarded at the next login.
  static QString spoolPath();

  explicit IncidentRecorder(QObject* parent = nullptr);
  ~IncidentRecorder() override;  // waits for a raise in progress

  // The logged-in user of `store` (from the login). Replaces any previous session.
  void setSession(std::shared_ptr<incidents::IncidentStore> store, const incidents::Actor& actor);
  void clearSession();
  bool hasSession() const { return store_ != nullptr; }
  QString userName() const;
  bool busy() const { return watcher_.isRunning(); }
  // The one thread that uses the session's store: every other user of it (the review
  // screen, the login) queues its calls here, so transactions never interleave.
  QThreadPool* storeThread() { return &pool_; }

  // The simulated station's demo operator ("demo", as `vigil-cli incidents demo` makes it):
  // opens the database at `path`, creates the operator when the log has no user yet, and
  // logs in. On failure returns false with the reason in `error`.
  bool useDemoOperator(const QString& path, QString* error);

 public slots:
  // Ignored (failed() says why) without a session or while a raise is in progress.
  void raise(const vigil::gui::AnalysisResult& result, const vigil::gui::IncidentContext& context);
  // A camera went offline or came back (CaptureWorker::cameraEvent): into the audit trail as
  // the logged-in user; kept until someone logs in when nobody is.
  void recordCameraEvent(const QString& camera, const QString& event, const QString& atUtc, const QString& detail);

 public:
  // A technician's saved change to the station configuration, into the audit trail as the
  // logged-in user, on the store's thread; returns once it is stored. Throws (the store's
  // error, or "nobody is logged in") so the station document keeps it for the next save.
  void recordStationChange(const std::string& what, const std::string& before, const std::string& after);

 signals:
  void raised(qint64 id);
  // The server was away: the incident is kept as `spoolId` in the local spool.
  void spooled(qint64 spoolId);
  void failed(const QString& message);
  void sessionChanged();

 private:
  struct Outcome {
    qint64 id = 0;
    bool spooled = false;
    QString error;
  };
  void done();

  QThreadPool pool_;  // one thread: the store is used by one thread at a time
  std::shared_ptr<incidents::IncidentStore> store_;
  std::optional<incidents::Actor> actor_;
  struct CameraEvent {
    QString camera, event, atUtc, detail;
  };
  QVector<CameraEvent> pendingEvents_;  // seen while nobody was logged in
  void storeCameraEvents(QVector<CameraEvent> events);
  QFutureWatcher<Outcome> watcher_;
};

}  // namespace vigil::gui

Q_DECLARE_METATYPE(vigil::gui::IncidentContext)
