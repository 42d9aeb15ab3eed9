#include "analysis/incident_recorder.h"

#include "vigil/core/error.h"
#include "vigil/record/analysis_record.h"

#include <QDir>
#include <QPointer>
#include <QFileInfo>
#include <QStandardPaths>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace vigil::gui {
namespace {

// The same demo operator as `vigil-cli incidents demo`.
constexpr const char* kDemoUser = "demo";
constexpr const char* kDemoPassword = "vigil-demo-operator";

}  // namespace

const widgets::SettingsEntry<QString> IncidentRecorder::kDatabasePath(
    QStringLiteral("incidents/database"), QString(),
    QStringLiteral("The incident log: an SQLite file, or a postgresql:// URI (a control room's server, "
                   "multi-host URIs too); empty: incidents.sqlite in the data folder"));

QString IncidentRecorder::spoolPath() {
  return QFileInfo(defaultDatabasePath()).dir().filePath(QStringLiteral("incidents-spool.sqlite"));
}

bool IncidentRecorder::isServerLog(const QString& location) {
  return location.startsWith(QLatin1String("postgresql://")) || location.startsWith(QLatin1String("postgres://"));
}

QString IncidentRecorder::defaultDatabasePath() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("incidents.sqlite"));
}

QString IncidentRecorder::databasePath() {
  const QString path = kDatabasePath.value();
  return path.isEmpty() ? defaultDatabasePath() : path;
}

incidents::NewIncident makeIncident(const AnalysisResult& result, const IncidentContext& context) {
  checkInput(result.analysis != nullptr, "no analysis to record");
  const CapturedSet& set = result.capture;
  vigil::IncidentContext c;
  c.camera = context.camera.toStdString();
  const cv::Mat& frame = set.ambient.empty() ? set.lit.front() : set.ambient;
  c.scene = studyScene(frame);
  return incidentFromAnalysis(*result.analysis, set.lightCapture(result.analysis->geometry), c);
}

IncidentRecorder::IncidentRecorder(QObject* parent) : QObject(parent) {
  qRegisterMetaType<vigil::gui::IncidentContext>();
  pool_.setMaxThreadCount(1);
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &IncidentRecorder::done);
}

IncidentRecorder::~IncidentRecorder() {
  watcher_.waitForFinished();
  pool_.waitForDone();
}

void IncidentRecorder::setSession(std::shared_ptr<incidents::IncidentStore> store,
                                  const incidents::Actor& actor) {
  watcher_.waitForFinished();
  store_ = std::move(store);
  actor_.emplace(actor);
  if (!pendingEvents_.isEmpty()) {
    storeCameraEvents(pendingEvents_);
    pendingEvents_.clear();
  }
  emit sessionChanged();
}

void IncidentRecorder::clearSession() {
  watcher_.waitForFinished();
  pool_.waitForDone();  // camera events being stored
  store_.reset();
  actor_.reset();
  emit sessionChanged();
}

QString IncidentRecorder::userName() const {
  return actor_ ? QString::fromStdString(actor_->name()) : QString();
}

bool IncidentRecorder::useDemoOperator(const QString& path, QString* error) {
  try {
    const QFileInfo file(path);
    if (!isServerLog(path) && !QDir().mkpath(file.absolutePath())) {
      if (error) *error = tr("cannot create the folder %1").arg(QDir::toNativeSeparators(file.absolutePath()));
      return false;
    }
    auto store = std::make_shared<incidents::IncidentStore>(path.toStdString());
    const incidents::Actor actor =
        store->hasUsers() ? store->login(kDemoUser, kDemoPassword)
                          : store->bootstrapUser(kDemoUser, incidents::Role::Operator, kDemoPassword);
    setSession(std::move(store), actor);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void IncidentRecorder::raise(const AnalysisResult& result, const IncidentContext& context) {
  if (!store_ || !actor_) {
    emit failed(tr("log in to raise incidents"));
    return;
  }
  if (watcher_.isRunning()) {
    emit failed(tr("an incident is being stored; try again in a moment"));
    return;
  }
  if (!result.error.isEmpty() || !result.analysis) {
    emit failed(tr("no analysis to raise: run Illuminate & analyse first"));
    return;
  }
  std::shared_ptr<incidents::IncidentStore> store = store_;
  const incidents::Actor actor = *actor_;
  watcher_.setFuture(QtConcurrent::run(&pool_, [store, actor, result, context]() -> Outcome {
    Outcome outcome;
    try {
      const incidents::NewIncident incident = makeIncident(result, context);
      try {
        outcome.id = store->insert(actor, incident);
      } catch (const incidents::StoreUnreachableError&) {
        if (!store->isPostgres()) throw;
        // Nothing is lost while the server is away: the local spool keeps it.
        incidents::IncidentStore spool(spoolPath().toStdString());
        outcome.id = spool.insert(spool.adoptLogin(actor, store->displayName()), incident);
        outcome.spooled = true;
      }
    } catch (const std::exception& e) {
      outcome.error = QString::fromStdString(e.what());
    }
    return outcome;
  }));
}

void IncidentRecorder::recordCameraEvent(const QString& camera, const QString& event, const QString& atUtc,
                                         const QString& detail) {
  pendingEvents_.push_back({camera, event, atUtc, detail});
  if (store_ && actor_) {
    storeCameraEvents(pendingEvents_);
    pendingEvents_.clear();
  }
}

void IncidentRecorder::recordStationChange(const std::string& what, const std::string& before,
                                           const std::string& after) {
  if (!store_ || !actor_) throw InputError("nobody is logged in to record the change");
  std::shared_ptr<incidents::IncidentStore> store = store_;
  const incidents::Actor actor = *actor_;
  QtConcurrent::run(&pool_, [store, actor, what, before, after] {
    store->recordStationChange(actor, what, before, after);
  }).waitForFinished();  // rethrows the store's error here
}

void IncidentRecorder::storeCameraEvents(QVector<CameraEvent> events) {
  std::shared_ptr<incidents::IncidentStore> store = store_;
  const incidents::Actor actor = *actor_;
  QPointer<IncidentRecorder> self(this);
  // On the store's one thread, after any incident being stored.
  QThreadPool* pool = &pool_;
  pool->start([store, actor, events, self] {
    for (const CameraEvent& e : events) {
      try {
        store->recordCameraEvent(actor, e.camera.toStdString(), e.event.toStdString(), e.atUtc.toStdString(),
                                 e.detail.toStdString());
      } catch (const std::exception& ex) {
        const QString message = tr("camera event not logged (%1 %2): %3").arg(e.camera, e.event, QString::fromStdString(ex.what()));
        QMetaObject::invokeMethod(self, [self, message] { if (self) emit self->failed(message); }, Qt::QueuedConnection);
      }
    }
  });
}

void IncidentRecorder::done() {
  const Outcome outcome = watcher_.result();
  if (!outcome.error.isEmpty()) {
    emit failed(outcome.error);
    return;
  }
  if (outcome.spooled) emit spooled(outcome.id);
  emit raised(outcome.id);
}

}  // namespace vigil::gui
