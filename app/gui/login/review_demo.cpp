#include "review_demo.h"

#include "analysis/analysis_run.h"

#include <QApplication>
#include <QFutureWatcher>
#include <QTemporaryDir>
#include <QThreadPool>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <cstdio>
#include <functional>
#include <exception>
#include <memory>
#include <optional>

#include "demo_incidents.h"
#include "demo_users.h"
#include "review_window.h"
#include "user_admin_window.h"
#include "vigil/incidents/incident_store.h"

namespace vigil::gui {

namespace {

constexpr int kDemoIncidents = 10;  // the scenes in turn; the newest holds a knife

void printError(const QString& text) {
  std::fprintf(stderr, "vigil: %s\n", text.simplified().toLocal8Bit().constData());
}

struct Prepared {
  std::shared_ptr<incidents::IncidentStore> store;
  std::optional<incidents::Actor> actor;  // who the window opens as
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
    p.actor.emplace(p.store->login(demoSupervisorName().toStdString(), supervisorPassword.toStdString()));
    // A reviewed and an escalated incident, one on hold, a note: the screen shows each state.
    p.store->setReview(*p.actor, 2, incidents::ReviewState::Reviewed);
    p.store->setReview(*p.actor, 4, incidents::ReviewState::Escalated);
    p.store->setHold(*p.actor, 4, true);
    p.store->addNote(*p.actor, kDemoIncidents, "demo: checked against camera 2");
  } catch (const std::exception& e) {
    p.error = QString::fromUtf8(e.what());
  }
  return p;
}

// A window on a temporary incident log that `prepare` fills on the store's thread; with a
// screenshot file, saved once `ready` (a signal of the window) has fired, then exit.
template <class Window, class Ready>
int runDemoWindow(const QString& screenshotPath, int timeoutSeconds, const QString& lateMessage,
                  std::function<Prepared(const QString&)> prepare, Ready ready, QSize size) {
  QTemporaryDir dir;
  if (!dir.isValid()) {
    printError(QApplication::translate("main", "cannot create a temporary folder: %1").arg(dir.errorString()));
    return 1;
  }
  QThreadPool storeThread;
  storeThread.setMaxThreadCount(1);
  std::unique_ptr<Window> window;
  int code = 0;
  QTimer timeout;
  timeout.setSingleShot(true);
  QObject::connect(&timeout, &QTimer::timeout, [&code, lateMessage] {
    printError(lateMessage);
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
    window = std::make_unique<Window>(p.store, *p.actor, &storeThread);
    if (!screenshotPath.isEmpty()) {
      QObject::connect(window.get(), ready, window.get(), [&] {
        // Let the pictures and charts lay out before the grab.
        QTimer::singleShot(500, window.get(), [&] {
          if (!window->grab().save(screenshotPath, "PNG")) {
            printError(QApplication::translate("main", "cannot write the screenshot %1").arg(screenshotPath));
            code = 2;
          }
          QApplication::exit(code);
        });
      }, Qt::SingleShotConnection);
      window->resize(size);
    }
    window->show();
  });
  if (!screenshotPath.isEmpty()) timeout.start(timeoutSeconds * 1000);
  const QString path = dir.filePath(QStringLiteral("incidents.sqlite"));
  watcher.setFuture(QtConcurrent::run(&storeThread, [path, prepare] { return prepare(path); }));
  const int result = QApplication::exec();
  window.reset();
  storeThread.waitForDone();
  return code != 0 ? code : result;
}

// The demo users and the admin's login (the users window needs no incidents).
Prepared prepareUsers(const QString& path) {
  Prepared p;
  try {
    p.store = std::make_shared<incidents::IncidentStore>(path.toStdString());
    for (const CreatedUser& u : createDemoUsers(*p.store))
      if (u.role == incidents::Role::Admin) p.actor.emplace(p.store->login(u.name.toStdString(), u.password.toStdString()));
    if (!p.actor) p.error = QApplication::translate("main", "the demo users have no admin");
  } catch (const std::exception& e) {
    p.error = QString::fromUtf8(e.what());
  }
  return p;
}

}  // namespace

int runReviewDemo(const QString& screenshotPath, int timeoutSeconds) {
  return runDemoWindow<ReviewWindow>(
      screenshotPath, timeoutSeconds,
      QApplication::translate("main", "the review screen showed no incident within %1 s").arg(timeoutSeconds),
      prepare, &ReviewWindow::incidentShown, QSize(1900, 1040));
}

int runUsersDemo(const QString& screenshotPath, int timeoutSeconds) {
  return runDemoWindow<UserAdminWindow>(
      screenshotPath, timeoutSeconds,
      QApplication::translate("main", "the users window listed no user within %1 s").arg(timeoutSeconds),
      prepareUsers, &UserAdminWindow::changed, QSize(1100, 700));
}

}  // namespace vigil::gui
