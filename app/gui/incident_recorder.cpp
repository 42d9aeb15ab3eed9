#include "incident_recorder.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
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
    QStringLiteral("The incident log (SQLite file); empty: incidents.sqlite in the data folder"));

QString IncidentRecorder::defaultDatabasePath() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("incidents.sqlite"));
}

QString IncidentRecorder::databasePath() {
  const QString path = kDatabasePath.value();
  return path.isEmpty() ? defaultDatabasePath() : path;
}

incidents::NewIncident makeIncident(const AnalysisResult& result, const IncidentContext& context) {
  incidents::NewIncident n;
  n.camera = context.camera.toStdString();
  n.roi = cv::Rect(result.roi.x(), result.roi.y(), result.roi.width(), result.roi.height());
  const CapturedSet& set = result.capture;
  if (!set.ambient.empty()) n.images.push_back({"ambient", set.ambient});
  for (std::size_t k = 0; k < set.lit.size(); ++k)
    n.images.push_back({"light" + std::to_string(k + 1), set.lit[k]});
  const NormalMap& map = result.map;
  if (!map.nx.empty()) n.images.push_back({"nx", map.nx});
  if (!map.ny.empty()) n.images.push_back({"ny", map.ny});
  if (!map.nz.empty()) n.images.push_back({"nz", map.nz});
  if (!map.albedo.empty()) n.images.push_back({"albedo", map.albedo});
  if (!map.mask.empty()) n.images.push_back({"mask", map.mask});
  // Without a classifier the analysis has no verdict: the log says so, it never guesses.
  n.verdict = result.hasVerdict ? result.verdict.toStdString() : "uncertain";
  n.shape = result.shape.toStdString();
  n.confidence = result.hasVerdict ? result.confidence : 0.0;
  QJsonObject distances;
  for (auto it = result.distances.cbegin(); it != result.distances.cend(); ++it)
    distances.insert(it.key(), it.value());
  n.distancesJson = QJsonDocument(distances).toJson(QJsonDocument::Compact).toStdString();
  n.reason = result.hasVerdict ? result.reason.toStdString()
                               : std::string("no classifier in this build: normals only");
  if (!context.vpsJson.isEmpty()) n.vpsJson = context.vpsJson.toStdString();
  if (!context.clustersJson.isEmpty()) n.clustersJson = context.clustersJson.toStdString();
  return n;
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
  emit sessionChanged();
}

void IncidentRecorder::clearSession() {
  watcher_.waitForFinished();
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
    if (!QDir().mkpath(file.absolutePath())) {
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
  if (!result.error.isEmpty() || result.map.mask.empty()) {
    emit failed(tr("no analysis to raise: run Illuminate & analyse first"));
    return;
  }
  std::shared_ptr<incidents::IncidentStore> store = store_;
  const incidents::Actor actor = *actor_;
  watcher_.setFuture(QtConcurrent::run(&pool_, [store, actor, result, context]() -> Outcome {
    Outcome outcome;
    try {
      outcome.id = store->insert(actor, makeIncident(result, context));
    } catch (const std::exception& e) {
      outcome.error = QString::fromStdString(e.what());
    }
    return outcome;
  }));
}

void IncidentRecorder::done() {
  const Outcome outcome = watcher_.result();
  if (!outcome.error.isEmpty())
    emit failed(outcome.error);
  else
    emit raised(outcome.id);
}

}  // namespace vigil::gui
