#include "session_controller.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <exception>

#include "demo_users.h"
#include "analysis/incident_recorder.h"
#include "lock_cover.h"
#include "vigil/incidents/spool.h"
#include "login_window.h"
#include "review_window.h"
#include "user_admin_window.h"

namespace vigil::gui {

using incidents::Role;

const widgets::SettingsEntry<int> SessionController::kAutoLockMinutes(
    QStringLiteral("session/autoLockMinutes"), 10,
    QStringLiteral("Minutes without keyboard or mouse input before the session locks (0: never)"));

SessionController::SessionController(QMainWindow& window, IncidentRecorder& recorder, QObject* parent)
    : QObject(parent), window_(window), recorder_(recorder) {
  menu_ = window_.menuBar()->addMenu(QString());
  reviewAction_ = menu_->addAction(QString(), this, &SessionController::openReview);
  reviewAction_->setShortcut(QKeySequence(Qt::Key_F7));
  usersAction_ = menu_->addAction(QString(), this, &SessionController::openUsers);
  usersAction_->setShortcut(QKeySequence(Qt::Key_F8));
  commissioningAction_ = menu_->addAction(QString(), this, &SessionController::openCommissioning);
  commissioningAction_->setShortcut(QKeySequence(Qt::Key_F12));  // F9: the zone alarms
  menu_->addSeparator();
  lockAction_ = menu_->addAction(QString(), this, [this] { lock(); });
  lockAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
  lockAfterAction_ = menu_->addAction(QString(), this, &SessionController::askAutoLockMinutes);
  cover_ = new LockCover(window_);
  idle_.setSingleShot(true);
  const int minutes = kAutoLockMinutes.value();
  setAutoLockInterval(minutes > 0 ? minutes * 60 * 1000 : 0);
  connect(&idle_, &QTimer::timeout, this, [this] { lock(tr("Locked after inactivity.")); });
  qApp->installEventFilter(this);
  retranslate();
  route();
}

SessionController::~SessionController() {
  qApp->removeEventFilter(this);
  closeWindows();
  delete login_;
}

void SessionController::retranslate() {
  menu_->setTitle(tr("&Session"));
  reviewAction_->setText(tr("&Review incidents…"));
  usersAction_->setText(tr("&Users…"));
  commissioningAction_->setText(tr("&Commissioning…"));
  lockAction_->setText(tr("&Lock"));
  lockAfterAction_->setText(tr("Lock &after…"));
}

void SessionController::setAutoLockInterval(int ms) {
  idle_.setInterval(ms);
  if (ms <= 0)
    idle_.stop();
  else if (loggedIn())
    idle_.start();
}

bool SessionController::setAutoLockMinutes(int minutes) {
  if (!actor_ || !(actor_->role() == Role::Supervisor || actor_->role() == Role::Admin)) return false;
  minutes = std::clamp(minutes, 0, 24 * 60);
  const int before = kAutoLockMinutes.value();
  kAutoLockMinutes.setValue(minutes);
  setAutoLockInterval(minutes * 60 * 1000);
  if (before == minutes) return true;
  // A shorter or disabled lock is a security setting: the supervisor's change is audited.
  std::shared_ptr<incidents::IncidentStore> store = store_;
  const incidents::Actor actor = *actor_;
  (void)QtConcurrent::run(recorder_.storeThread(), [store, actor, before, minutes, host = store_->workstationName()] {
    try {
      store->recordStationChange(actor, "auto-lock minutes on " + host, std::to_string(before),
                                 std::to_string(minutes));
    } catch (const std::exception&) {
      // The setting holds either way; the log refusing it is shown nowhere else.
    }
  });
  return true;
}

void SessionController::askAutoLockMinutes() {
  if (!actor_ || !(actor_->role() == Role::Supervisor || actor_->role() == Role::Admin)) return;
  bool ok = false;
  const int minutes = QInputDialog::getInt(&window_, tr("Lock after"),
                                           tr("Minutes without input before the workstation locks (0: never):"),
                                           kAutoLockMinutes.value(), 0, 24 * 60, 1, &ok);
  if (ok) setAutoLockMinutes(minutes);
}

QString SessionController::userName() const {
  return actor_ ? QString::fromStdString(actor_->name()) : QString();
}

QString SessionController::spoolPath() { return IncidentRecorder::spoolPath(); }

bool SessionController::start(const QString& databasePath, QString* error) {
  serverLog_ = IncidentRecorder::isServerLog(databasePath);
  offline_ = false;
  try {
    const QFileInfo file(databasePath);
    if (!serverLog_) QDir().mkpath(file.absolutePath());
    try {
      store_ = std::make_shared<incidents::IncidentStore>(databasePath.toStdString());
    } catch (const incidents::StoreUnreachableError& e) {
      if (!serverLog_) throw;
      // Nothing is lost while the server is away: the session runs on the local spool.
      QDir().mkpath(QFileInfo(spoolPath()).absolutePath());
      store_ = std::make_shared<incidents::IncidentStore>(spoolPath().toStdString());
      offline_ = true;
      if (!store_->hasUsers())
        throw incidents::StoreUnreachableError(std::string(e.what()) +
                                               "; and no login has reached it from this workstation yet");
      window_.statusBar()->showMessage(
          tr("Offline: the incident server cannot be reached; incidents go to the local spool and are "
             "forwarded at the next login with the server back."));
    }
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  login_ = new LoginWindow(store_, recorder_.storeThread());
  login_->setAttribute(Qt::WA_QuitOnClose, false);  // closing the operator screen quits
  connect(login_, &LoginWindow::loggedIn, this, &SessionController::loggedInNow);
  if (!store_->hasUsers()) {
    // First run: the demo users (Argon2id four times) on the store's thread.
    login_->setEnabled(false);
    auto* watcher = new QFutureWatcher<QVector<CreatedUser>>(this);
    connect(watcher, &QFutureWatcher<QVector<CreatedUser>>::finished, this, [this, watcher] {
      watcher->deleteLater();
      QVector<CreatedUser> users;
      QString problem;
      try {
        users = watcher->result();
      } catch (const std::exception& e) {
        problem = QString::fromUtf8(e.what());
      }
      if (!login_) return;
      login_->reset(problem);
      if (!users.isEmpty()) login_->showCreatedUsers(users);
    });
    std::shared_ptr<incidents::IncidentStore> store = store_;
    watcher->setFuture(QtConcurrent::run(recorder_.storeThread(), [store] { return createDemoUsers(*store); }));
  }
  lock();
  return true;
}

void SessionController::startWith(std::shared_ptr<incidents::IncidentStore> store, const incidents::Actor& actor) {
  store_ = std::move(store);
  actor_.emplace(actor);
  recorder_.setSession(store_, *actor_);
  lockedUser_.clear();
  cover_->uncover();
  window_.setEnabled(true);
  route();
  if (idle_.interval() > 0) idle_.start();
  emit sessionStarted(userName());
}

void SessionController::loggedInNow() {
  std::optional<incidents::Actor> actor = login_ ? login_->takeActor() : std::nullopt;
  if (!actor) return;
  login_->hide();
  startWith(store_, *actor);
  window_.activateWindow();
  if (serverLog_ && !offline_) syncSpool(*actor);
}

void SessionController::syncSpool(const incidents::Actor& actor) {
  std::shared_ptr<incidents::IncidentStore> store = store_;
  const std::string spool = spoolPath().toStdString();
  auto* watcher = new QFutureWatcher<QString>(this);
  connect(watcher, &QFutureWatcher<QString>::finished, this, [this, watcher] {
    watcher->deleteLater();
    const QString message = watcher->result();
    if (!message.isEmpty()) window_.statusBar()->showMessage(message);
  });
  // On the store's thread, like every other use of the log.
  watcher->setFuture(QtConcurrent::run(recorder_.storeThread(), [store, actor, spool]() -> QString {
    try {
      QDir().mkpath(QFileInfo(QString::fromStdString(spool)).absolutePath());
      incidents::IncidentStore local(spool);
      incidents::refreshSpoolUsers(*store, local);
      const incidents::ForwardResult r = incidents::forwardSpool(local, *store, actor);
      if (r.forwarded + r.already == 0) return {};
      return SessionController::tr("%n incident(s) recorded offline forwarded to the incident server.", "",
                                   static_cast<int>(r.forwarded + r.already));
    } catch (const std::exception& e) {
      return SessionController::tr("The local spool could not be forwarded: %1").arg(QString::fromUtf8(e.what()));
    }
  }));
}

void SessionController::lock(const QString& reason) {
  closeWindows();
  if (actor_) {
    lockedUser_ = userName();
    recorder_.clearSession();
  }
  actor_.reset();
  idle_.stop();
  route();
  if (login_) {
    // The live video keeps running behind the cover; the screen takes no input until a login.
    cover_->cover(lockedUser_);
    window_.setEnabled(false);
    if (!lockedUser_.isEmpty()) login_->userEdit()->setText(lockedUser_);
    login_->reset(lockedUser_.isEmpty()
                      ? reason
                      : (reason.isEmpty() ? QString() : reason + QLatin1Char(' ')) +
                            tr("Locked by %1: their password unlocks the workstation.").arg(lockedUser_));
    login_->show();
    login_->raise();
    login_->activateWindow();
  }
  emit sessionLocked();
}

void SessionController::route() {
  const Role role = actor_ ? actor_->role() : Role::Operator;
  const bool supervisor = actor_ && (role == Role::Supervisor || role == Role::Admin);
  reviewAction_->setVisible(supervisor);
  usersAction_->setVisible(actor_ && role == Role::Admin);
  commissioningAction_->setVisible(actor_ && (role == Role::Technician || role == Role::Admin));
  lockAction_->setEnabled(actor_.has_value() && login_);
  lockAfterAction_->setVisible(supervisor);
  menu_->menuAction()->setVisible(actor_.has_value());
}

void SessionController::openReview() {
  if (!actor_ || !(actor_->role() == Role::Supervisor || actor_->role() == Role::Admin)) return;
  if (!review_) {
    review_ = new ReviewWindow(store_, *actor_, recorder_.storeThread());
    review_->setAttribute(Qt::WA_DeleteOnClose);
    review_->setAttribute(Qt::WA_QuitOnClose, false);
  }
  review_->show();
  review_->raise();
  review_->activateWindow();
}

void SessionController::openCommissioning() {
  if (!actor_ || !(actor_->role() == Role::Technician || actor_->role() == Role::Admin)) return;
  emit commissioningRequested(userName());
}

void SessionController::openUsers() {
  if (!actor_ || actor_->role() != Role::Admin) return;
  if (!users_) {
    users_ = new UserAdminWindow(store_, *actor_, recorder_.storeThread());
    users_->setAttribute(Qt::WA_DeleteOnClose);
    users_->setAttribute(Qt::WA_QuitOnClose, false);
  }
  users_->show();
  users_->raise();
  users_->activateWindow();
}

void SessionController::closeWindows() {
  delete review_;
  delete users_;
}

bool SessionController::eventFilter(QObject* watched, QEvent* event) {
  switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::MouseButtonPress:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::TouchBegin:
      if (actor_ && idle_.interval() > 0) idle_.start();
      break;
    case QEvent::LanguageChange:
      if (watched == &window_) retranslate();
      break;
    default:
      break;
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace vigil::gui
