#include "review_scripted.h"

#include <QApplication>
#include <QDateTime>
#include <QThreadPool>
#include <QTimer>

#include <cstdio>
#include <exception>
#include <memory>

#include "incident_table_model.h"
#include "review_window.h"
#include "vigil/incidents/incident_store.h"

namespace vigil::gui {

namespace {

void printTo(std::FILE* stream, const QString& text) {
  std::fprintf(stream, "%s\n", text.toLocal8Bit().constData());
  std::fflush(stream);
}

QString nowUtc() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs); }

// The largest incident id among the model's fetched rows (0: none yet).
qint64 newestListed(const IncidentTableModel& model) {
  qint64 newest = 0;
  for (int row = 0; row < model.rowCount(); ++row)
    if (const auto s = model.summaryAt(row)) newest = qMax<qint64>(newest, s->id);
  return newest;
}

}  // namespace

int runReviewScripted(const QString& log, const QString& user, const QString& password,
                      const QString& screenshotPath, int timeoutSeconds, bool waitNew) {
  QThreadPool storeThread;
  storeThread.setMaxThreadCount(1);
  std::shared_ptr<incidents::IncidentStore> store;
  std::unique_ptr<incidents::Actor> actor;
  try {
    store = std::make_shared<incidents::IncidentStore>(log.toStdString());
    actor = std::make_unique<incidents::Actor>(store->login(user.toStdString(), password.toStdString()));
  } catch (const std::exception& e) {
    printTo(stderr, QStringLiteral("vigil: ") + QApplication::translate("main", "cannot log in as %1: %2")
                                                     .arg(user, QString::fromUtf8(e.what())));
    return 2;
  }
  int code = 0;
  auto window = std::make_unique<ReviewWindow>(store, *actor, &storeThread);
  QTimer timeout;
  timeout.setSingleShot(true);
  QObject::connect(&timeout, &QTimer::timeout, [&code, waitNew, timeoutSeconds] {
    printTo(stderr, QStringLiteral("vigil: ") +
                        (waitNew ? QApplication::translate("main", "no new incident was listed within %1 s")
                                 : QApplication::translate("main", "the review screen showed no incident within %1 s"))
                            .arg(timeoutSeconds));
    code = 1;
    QApplication::exit(1);
  });
  qint64 baseline = -1;  // the newest incident when the list first loaded
  qint64 wanted = 0;     // the incident the picture is of
  auto save = [&] {
    // Let the pictures and charts lay out before the grab.
    QTimer::singleShot(500, window.get(), [&] {
      if (!window->grab().save(screenshotPath, "PNG")) {
        printTo(stderr, QStringLiteral("vigil: ") +
                            QApplication::translate("main", "cannot write the screenshot %1").arg(screenshotPath));
        code = 2;
      }
      QApplication::exit(code);
    });
  };
  IncidentTableModel* model = window->model();
  QObject::connect(model, &IncidentTableModel::pageLoaded, window.get(), [&](int page) {
    if (page != 0 || wanted != 0) return;
    const qint64 newest = newestListed(*model);
    if (baseline < 0) {
      baseline = newest;
      printTo(stdout, QStringLiteral("review listening at %1 (newest incident %2)").arg(nowUtc()).arg(newest));
      if (waitNew) return;
    }
    if (newest <= baseline && waitNew) return;
    if (newest == 0) return;
    wanted = newest;
    if (waitNew) printTo(stdout, QStringLiteral("incident %1 listed at %2").arg(newest).arg(nowUtc()));
    window->selectRow(model->rowOf(newest));
  });
  QObject::connect(window.get(), &ReviewWindow::incidentShown, window.get(), [&](qint64 id) {
    if (wanted != 0 && id == wanted) save();
  });
  window->resize(1900, 1040);  // a supervisor's screen, as the review demo's picture
  window->show();
  timeout.start(timeoutSeconds * 1000);
  const int result = QApplication::exec();
  window.reset();
  storeThread.waitForDone();
  return code != 0 ? code : result;
}

}  // namespace vigil::gui
