#include "review_demo.h"

#include "analysis_run.h"

#include <QApplication>
#include <QFutureWatcher>
#include <QTemporaryDir>
#include <QThreadPool>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <cstdio>
#include <exception>
#include <memory>
#include <optional>

#include "demo_incidents.h"
#include "demo_users.h"
#include "review_window.h"
#include "vigil/incidents/incident_store.h"

namespace vigil::gui {

namespace {

constexpr int kDemoIncidents = 10;  // the scenes in turn; the newest holds a knife

void printError(const QString& text) {
  std::fprintf(stderr, "vigil: %s\n", text.simplified().toLocal8Bit().constData());
}

struct Prepared {
  std::shared_ptr<incidents::IncidentStore> store;
  std::optional<incidents::Actor> supervisor;
  QString error;
};

// Users, incidents and the supervisor's login, all on the store's thread.
Prepared prepare(const QString& path) {
  Prepared p;
  try {
    p.store = std::make_shared<incidents::IncidentStore>(path.toStdString());
    QString supervisorPassword;
    for (const CreatedUser& u : createDemoUsers(*p.store))
      if (u.name == demoSupervisorName()) supervisorPassword = u.password;
    const incidents::Actor op =
        p.store->login(demoOperatorName().toStdString(), demoOperatorPassword().toStdString());
    app::DemoIncidentOptions options;
    // With the object class when the workstation has its tree (no tree: incidents without one).
    const auto tree = loadObjectTree(nullptr);
    options.classifier = tree.get();
    for (int i = 0; i < kDemoIncidents; ++i) p.store->insert(op, app::makeDemoIncident(i, options));
    p.supervisor.emplace(p.store->login(demoSupervisorName().toStdString(), supervisorPassword.toStdString()));
    // A reviewed and an escalated incident, one on hold, a note: the screen shows each state.
    p.store->setReview(*p.supervisor, 2, incidents::ReviewState::Reviewed);
    p.store->setReview(*p.supervisor, 4, incidents::ReviewState::Escalated);
    p.store->setHold(*p.supervisor, 4, true);
    p.store->addNote(*p.supervisor, kDemoIncidents, "demo: checked against camera 2");
  } catch (const std::exception& e) {
    p.error = QString::fromUtf8(e.what());
  }
  return p;
}

}  // namespace

int runReviewDemo(const QString& screenshotPath, int timeoutSeconds) {
  QTemporaryDir dir;
  if (!dir.isValid()) {
    printError(QApplication::translate("main", "cannot create a temporary folder: %1").arg(dir.errorString()));
    return 1;
  }
  QThreadPool storeThread;
  storeThread.setMaxThreadCount(1);
  std::unique_ptr<ReviewWindow> window;
  int code = 0;
  QTimer timeout;
  timeout.setSingleShot(true);
  QObject::connect(&timeout, &QTimer::timeout, [&code, timeoutSeconds] {
    printError(QApplication::translate("main", "the review screen showed no incident within %1 s").arg(timeoutSeconds));
    code = 1;
    QApplication::exit(1);
  });
  QFutureWatcher<Prepared> watcher;
  QObject::connect(&watcher, &QFutureWatcher<Prepared>::finished, [&] {
    Prepared p = watcher.result();
    if (!p.error.isEmpty()) {
      printError(QApplication::translate("main", "demo incidents: %1").arg(p.error));
      code = 1;
      QApplication::exit(1);
      return;
    }
    window = std::make_unique<ReviewWindow>(p.store, *p.supervisor, &storeThread);
    if (!screenshotPath.isEmpty()) {
      QObject::connect(window.get(), &ReviewWindow::incidentShown, window.get(), [&] {
        // Let the pictures and charts lay out before the grab.
        QTimer::singleShot(500, window.get(), [&] {
          if (!window->grab().save(screenshotPath, "PNG")) {
            printError(QApplication::translate("main", "cannot write the screenshot %1").arg(screenshotPath));
            code = 2;
          }
          QApplication::exit(code);
        });
      }, Qt::SingleShotConnection);
      window->resize(1900, 1040);
    }
    window->show();
  });
  if (!screenshotPath.isEmpty()) timeout.start(timeoutSeconds * 1000);
  const QString path = dir.filePath(QStringLiteral("incidents.sqlite"));
  watcher.setFuture(QtConcurrent::run(&storeThread, [path] { return prepare(path); }));
  const int result = QApplication::exec();
  window.reset();
  storeThread.waitForDone();
  return code != 0 ? code : result;
}

}  // namespace vigil::gui
