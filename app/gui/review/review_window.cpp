#include "review_window.h"
#include "vigil/widgets/common/shown_text.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFile>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QScrollBar>
#include <QShortcut>
#include <QSocketNotifier>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <exception>

#include "evidence_images.h"
#include "vigil/core/error.h"
#include "vigil/record/analysis_record.h"
#include "incident_table_model.h"
#include "report_from_store.h"
#include "vigil/incidents/station_key.h"
#include "vigil/widgets/review/incident_filter_bar.h"

namespace vigil::gui {

using incidents::Actor;
using incidents::IncidentStore;

ReviewWindow::ReviewWindow(std::shared_ptr<IncidentStore> store, const Actor& actor,
                           QThreadPool* storeThread, QWidget* parent)
    : QMainWindow(parent), store_(std::move(store)), actor_(actor), storeThread_(storeThread) {
  setObjectName(QStringLiteral("reviewWindow"));
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 4);
  filters_ = new widgets::IncidentFilterBar(central);
  layout->addWidget(filters_);

  auto* split = new QSplitter(Qt::Horizontal, central);
  table_ = new QTableView(split);
  std::shared_ptr<IncidentStore> s = store_;
  const Actor a = actor_;
  model_ = new IncidentTableModel([s, a](const incidents::IncidentFilter& f) { return s->list(a, f); },
                                  storeThread_, this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSortIndicator(IncidentTableModel::Time, Qt::DescendingOrder);
  table_->setSortingEnabled(true);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  const QFontMetrics fm(table_->font());
  table_->setColumnWidth(IncidentTableModel::Id, fm.horizontalAdvance(QStringLiteral("0000000")));
  table_->setColumnWidth(IncidentTableModel::Time, fm.horizontalAdvance(QStringLiteral("2026-12-16 16:00:34.730Z  ")));
  table_->setColumnWidth(IncidentTableModel::Camera, fm.horizontalAdvance(QStringLiteral("sim-station-1  ")));
  for (int c : {IncidentTableModel::Verdict, IncidentTableModel::Confidence, IncidentTableModel::Review,
                IncidentTableModel::Hold}) {
    const QString header = model_->headerData(c, Qt::Horizontal).toString() + QStringLiteral("    ");
    table_->setColumnWidth(c, std::max(fm.horizontalAdvance(QStringLiteral("escalated  ")), fm.horizontalAdvance(header)));
  }
  view_ = new widgets::IncidentView(split);
  view_->setSupervisorActions(supervisor());
  split->addWidget(table_);
  split->addWidget(view_);
  // A larger window widens the incident, not the list.
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  // Room for every column of the list; the incident gets the rest.
  table_->setColumnWidth(IncidentTableModel::Operator,
                         std::max(fm.horizontalAdvance(QStringLiteral("supervisor  ")),
                                  fm.horizontalAdvance(model_->headerData(IncidentTableModel::Operator, Qt::Horizontal)
                                                           .toString() + QStringLiteral("    "))));
  int listWidth = table_->verticalScrollBar()->sizeHint().width() + 2 * table_->frameWidth() +
                  fm.horizontalAdvance(QStringLiteral("0000"));
  for (int c = 0; c < IncidentTableModel::ColumnCount; ++c) listWidth += table_->columnWidth(c);
  split->setSizes({listWidth, std::max(600, 1500 - listWidth)});
  layout->addWidget(split, 1);
  setCentralWidget(central);
  status_ = new QLabel(this);
  statusBar()->addWidget(status_, 1);
  evidenceMenu_ = menuBar()->addMenu(QString());
  rotateKey_ = evidenceMenu_->addAction(QString(), this, &ReviewWindow::askKeyRotation);
  evidenceMenu_->menuAction()->setVisible(supervisor());  // the store refuses anyone else too
  connect(&keyWatcher_, &QFutureWatcher<QString>::finished, this, [this] {
    const QString message = keyWatcher_.result();
    const bool ok = !message.startsWith(QLatin1Char('!'));
    status_->setText(ok ? message : message.mid(1));
    emit keyRotated(ok, ok ? message : message.mid(1));
  });

  selectionDelay_.setSingleShot(true);
  selectionDelay_.setInterval(150);
  connect(&selectionDelay_, &QTimer::timeout, this, &ReviewWindow::currentRowChanged);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this] { selectionDelay_.start(); });
  connect(filters_, &widgets::IncidentFilterBar::filterChanged, this, &ReviewWindow::applyFilters);
  connect(model_, &IncidentTableModel::pageLoaded, this, [this](int page) {
    updateStatus();
    // The first rows: select the newest so the screen is never empty.
    if (page == 0 && !table_->currentIndex().isValid() && model_->rowCount() > 0) selectRow(0);
  });
  connect(model_, &QAbstractItemModel::modelReset, this, &ReviewWindow::updateStatus);
  connect(model_, &IncidentTableModel::fetchFailed, this, [this](const QString& m) {
    status_->setText(tr("Cannot read the incident log: %1").arg(m));
  });
  connect(&loadWatcher_, &QFutureWatcher<Loaded>::finished, this, &ReviewWindow::incidentLoaded);
  connect(&camerasWatcher_, &QFutureWatcher<std::vector<std::string>>::finished, this, [this] {
    QStringList names;
    for (const std::string& c : camerasWatcher_.result()) names << QString::fromStdString(c);
    filters_->setCameras(names);
  });
  connect(view_, &widgets::IncidentView::reviewRequested, this, [this](qint64 id, incidents::ReviewState st) {
    runAction(id, [id, st](IncidentStore& st_, const Actor& who) { st_.setReview(who, id, st); });
  });
  connect(view_, &widgets::IncidentView::holdRequested, this, [this](qint64 id, bool hold) {
    runAction(id, [id, hold](IncidentStore& st_, const Actor& who) { st_.setHold(who, id, hold); });
  });
  connect(view_, &widgets::IncidentView::noteRequested, this, [this](qint64 id, const QString& text) {
    runAction(id, [id, note = text.toStdString()](IncidentStore& st_, const Actor& who) { st_.addNote(who, id, note); });
  });
  connect(view_, &widgets::IncidentView::exportRequested, this, &ReviewWindow::askExport);
  connect(&actionWatcher_, &QFutureWatcher<QString>::finished, this, [this] {
    const QString error = actionWatcher_.result();
    if (!error.isEmpty()) {
      status_->setText(error);
      emit actionFailed(error);
    }
    model_->refresh();
    loadIncident(actionId_);
  });
  connect(&exportWatcher_, &QFutureWatcher<QString>::finished, this, [this] {
    const QString message = exportWatcher_.result();
    const bool ok = !message.startsWith(QLatin1Char('!'));
    const QString text = ok ? message : message.mid(1);
    view_->showExportFinished(ok, text);
    status_->setText(text);
    emit exportFinished(ok, text);
  });

  // Keyboard: the table has the arrows, Page Up/Down, Home/End; these reach the rest.
  auto* find = new QShortcut(QKeySequence::Find, this);
  connect(find, &QShortcut::activated, this, [this] { filters_->tagEdit()->setFocus(); });
  auto* refresh = new QShortcut(QKeySequence::Refresh, this);
  connect(refresh, &QShortcut::activated, this, [this] {
    model_->refresh();
    reloadCameras();
  });
  auto* toTable = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_L), this);
  connect(toTable, &QShortcut::activated, this, [this] { table_->setFocus(); });
  auto* note = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_N), this);
  connect(note, &QShortcut::activated, this, [this] { view_->noteEdit()->setFocus(); });

  retranslate();
  resize(1500, 900);
  table_->setFocus();
  reloadCameras();
  model_->setFilter(filters_->filter());
  relisten_.setSingleShot(true);
  relisten_.setInterval(5000);
  connect(&relisten_, &QTimer::timeout, this, [this] {
    startListening();
    if (listener_) model_->refresh();  // back: what came meanwhile
  });
  if (store_->isPostgres()) startListening();
}

ReviewWindow::~ReviewWindow() {
  for (QFutureWatcherBase* w : std::initializer_list<QFutureWatcherBase*>{&loadWatcher_, &actionWatcher_, &exportWatcher_, &camerasWatcher_, &keyWatcher_})
    w->waitForFinished();
}

bool ReviewWindow::supervisor() const {
  return actor_.role() == incidents::Role::Supervisor || actor_.role() == incidents::Role::Admin;
}

void ReviewWindow::startListening() {
  delete changes_;
  changes_ = nullptr;
  try {
    if (!listener_) listener_ = std::make_unique<incidents::ChangeListener>(store_->path());
    if (!listener_->listens()) return;
    changes_ = new QSocketNotifier(static_cast<qintptr>(listener_->socket()), QSocketNotifier::Read, this);
    connect(changes_, &QSocketNotifier::activated, this, &ReviewWindow::changesArrived);
  } catch (const std::exception&) {
    listener_.reset();
    relisten_.start();  // the server is away: F5 still works, live review comes back later
  }
}

void ReviewWindow::changesArrived() {
  try {
    if (!listener_->take().empty()) {
      model_->refresh();
      reloadCameras();
    }
  } catch (const std::exception&) {
    // Lost and re-established (or not yet): reload once, watch the new socket.
    model_->refresh();
    listener_.reset();
    startListening();
  }
}

void ReviewWindow::retranslate() {
  setWindowTitle(tr("Vigil — incident review (%1)").arg(widgets::shownLine(actor_.name())));
  evidenceMenu_->setTitle(tr("&Evidence"));
  rotateKey_->setText(tr("&Rotate the station key…"));
  updateStatus();
}

void ReviewWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(event);
}

void ReviewWindow::updateStatus() {
  if (!status_ || !model_) return;
  status_->setText(model_->loading() && model_->total() == 0
                       ? tr("Reading the incident log…")
                       : tr("%n incident(s) match · F5 refresh · Ctrl+F filters · Ctrl+L list · Ctrl+N note",
                            nullptr, static_cast<int>(model_->total())));
}

void ReviewWindow::applyFilters() {
  wanted_ = 0;
  view_->clear();
  model_->setFilter(filters_->filter());
}

void ReviewWindow::reloadCameras() {
  if (camerasWatcher_.isRunning()) return;
  std::shared_ptr<IncidentStore> s = store_;
  const Actor a = actor_;
  camerasWatcher_.setFuture(QtConcurrent::run(storeThread_, [s, a]() -> std::vector<std::string> {
    try {
      return s->cameras(a);
    } catch (const std::exception&) {
      return {};  // the filter then offers "All cameras" only; the list reports the error
    }
  }));
}

void ReviewWindow::selectRow(int row) {
  if (row < 0 || row >= model_->rowCount()) return;
  const QModelIndex index = model_->index(row, 0);
  table_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table_->scrollTo(index);
}

void ReviewWindow::currentRowChanged() {
  const QModelIndex current = table_->currentIndex();
  const std::optional<incidents::IncidentSummary> s = model_->summaryAt(current.row());
  if (!s) {
    // Its page is on the way: try again once it is here.
    if (current.isValid()) selectionDelay_.start();
    return;
  }
  if (s->id != view_->incidentId() || !loadWatcher_.isRunning()) loadIncident(s->id);
}

void ReviewWindow::loadIncident(qint64 id) {
  if (id <= 0) return;
  wanted_ = id;
  if (loadWatcher_.isRunning()) return;  // incidentLoaded() asks for the wanted one next
  if (view_->incidentId() != id) view_->showLoading(id);
  std::shared_ptr<IncidentStore> s = store_;
  const Actor a = actor_;
  const bool withAudit = supervisor();
  loadWatcher_.setFuture(QtConcurrent::run(storeThread_, [s, a, id, withAudit]() -> Loaded {
    Loaded out;
    try {
      widgets::IncidentDetails& d = out.details;
      d.incident = s->get(a, id, true);
      d.frames = report::frameImages(d.incident);
      d.maps = report::normalMapOf(d.incident);
      d.distances = report::distancesOf(d.incident);
      if (!d.incident.analysisJson.empty()) {
        try {
          d.account = vigil::parseAnalysisJson(d.incident.analysisJson);
        } catch (const vigil::InputError&) {
          // Shown with the reason as it was stored.
        }
      }
      for (incidents::EvidenceBlob& b : d.incident.evidence) std::string().swap(b.data);  // shown decoded
      if (withAudit) d.audit = s->audit(a, id);
    } catch (const std::exception& e) {
      out.error = QString::fromUtf8(e.what());
    }
    return out;
  }));
}

void ReviewWindow::incidentLoaded() {
  const Loaded loaded = loadWatcher_.result();
  const qint64 got = loaded.details.incident.summary.id;
  if (wanted_ != 0 && got != wanted_ && loaded.error.isEmpty()) {
    loadIncident(wanted_);  // the selection moved on meanwhile
    return;
  }
  if (!loaded.error.isEmpty()) {
    view_->showError(loaded.error);
    return;
  }
  view_->setIncident(loaded.details);
  emit incidentShown(got);
}

void ReviewWindow::runAction(qint64 id, std::function<void(IncidentStore&, const Actor&)> action) {
  if (actionWatcher_.isRunning()) {
    status_->setText(tr("The previous change is still being stored; try again in a moment"));
    return;
  }
  actionId_ = id;
  std::shared_ptr<IncidentStore> s = store_;
  const Actor a = actor_;
  actionWatcher_.setFuture(QtConcurrent::run(storeThread_, [s, a, action]() -> QString {
    try {
      action(*s, a);
      return {};
    } catch (const std::exception& e) {
      return QString::fromUtf8(e.what());
    }
  }));
}

void ReviewWindow::askExport(qint64 id) {
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  // Window-modal and asynchronous: live video in the other window keeps running.
  auto* dialog = new QFileDialog(this, tr("Export incident %1: evidence file").arg(id), folder,
                                 tr("Vigil evidence (*.sqlite)"));
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setOption(QFileDialog::DontConfirmOverwrite);  // existing files are refused anyway
  dialog->selectFile(QStringLiteral("incident-%1.sqlite").arg(id));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::fileSelected, this, [this, id](const QString& file) {
    const QFileInfo info(file);
    startExport(id, file, info.dir().filePath(info.completeBaseName() + QStringLiteral(".pdf")));
  });
  dialog->open();
}

void ReviewWindow::startExport(qint64 id, const QString& evidenceFile, const QString& pdfFile) {
  if (exportWatcher_.isRunning()) return;
  view_->showExportProgress(0.0, tr("Exporting incident %1…").arg(id));
  std::shared_ptr<IncidentStore> s = store_;
  const Actor a = actor_;
  // Progress crosses to the GUI thread queued; it is dropped once the window is gone.
  auto progress = [this](double f, const QString& text) {
    QMetaObject::invokeMethod(this, [this, f, text] { view_->showExportProgress(f, text); }, Qt::QueuedConnection);
  };
  exportWatcher_.setFuture(QtConcurrent::run(storeThread_, [s, a, id, evidenceFile, pdfFile, progress]() -> QString {
    try {
      if (!pdfFile.isEmpty()) report::checkReportTarget(pdfFile);
      const incidents::StationKey key =
          incidents::StationKey::loadOrCreate(incidents::StationKey::pathForDatabase(s->path()));
      progress(0.1, ReviewWindow::tr("Writing the signed evidence file…"));
      const incidents::ExportResult r = s->exportIncident(a, id, evidenceFile.toStdString(), key);
      if (pdfFile.isEmpty()) return ReviewWindow::tr("Evidence file %1 written").arg(evidenceFile);
      progress(0.4, ReviewWindow::tr("Writing the PDF report…"));
      try {
        report::writeReportFromStore(*s, a, id, pdfFile, r, [&progress](double f) {
          progress(0.4 + 0.6 * f, ReviewWindow::tr("Writing the PDF report…"));
        });
      } catch (...) {
        QFile::remove(QString::fromStdString(r.file));  // never half an export
        throw;
      }
      return ReviewWindow::tr("Evidence file %1 and report %2 written (manifest %3)")
          .arg(QDir::toNativeSeparators(evidenceFile), QFileInfo(pdfFile).fileName(),
               QString::fromStdString(r.manifestSha256).left(16));
    } catch (const std::exception& e) {
      return QStringLiteral("!") + ReviewWindow::tr("Export failed: %1").arg(QString::fromUtf8(e.what()));
    }
  }));
}

}  // namespace vigil::gui
