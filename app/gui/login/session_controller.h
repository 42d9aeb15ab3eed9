#pragma once
// Who is at the workstation. On start it opens the incident log (creating the demo users on
// the first run), disables the operator screen (the live video keeps playing) and shows the
// login; once logged in it hands the user to the incident recorder and routes by role:
//   operator:             the operator screen only;
//   technician:           + Session ▸ Commissioning (F12);
//   supervisor:           + Session ▸ Review incidents (F7);
//   admin:                + all of them and Session ▸ Users (F8).
// The store enforces the same rights. After kAutoLockMinutes without keyboard or mouse
// input (default 10, 0: never; supervisors and admins set it in Session ▸ Lock after, which
// is audited) or on Session ▸ Lock (Ctrl+Shift+L) the session ends: the review and user
// windows close, a cover hides the camera pictures and incident data (LockCover), and the
// login comes back with the user who locked it filled in, so their password unlocks it
// (another user may log in instead). A wrong password there is a failed login to the
// store, audited with the workstation's name and counted towards the user's lock-out.
// A log on a server (postgresql:// URI) that cannot be reached at start: the session runs on
// the local spool (spoolPath(), an SQLite log with the users copied at the last online
// login), the status bar says so, and at the next login with the server there the spool is
// forwarded to it in order (incidents/spool.h).

#include <QObject>
#include <QPointer>
#include <QTimer>

#include <memory>
#include <optional>

#include "login_window.h"
#include "review_window.h"
#include "user_admin_window.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/widgets/common/settings_entry.h"

class QAction;
class QMainWindow;
class QMenu;

namespace vigil::gui {

class IncidentRecorder;
class LockCover;

class SessionController : public QObject {
  Q_OBJECT

 public:
  static const widgets::SettingsEntry<int> kAutoLockMinutes;

  SessionController(QMainWindow& window, IncidentRecorder& recorder, QObject* parent = nullptr);
  ~SessionController() override;

  // Opens `databasePath` and shows the login. False with the reason in `error` when the
  // log cannot be opened (the operator screen then stays usable without incidents).
  bool start(const QString& databasePath, QString* error);
  // Uses an existing logged-in user (scripted demo runs): no login window.
  void startWith(std::shared_ptr<incidents::IncidentStore> store, const incidents::Actor& actor);
  void lock(const QString& reason = {});
  bool loggedIn() const { return actor_.has_value(); }
  QString userName() const;
  // Who locked the workstation (empty when unlocked or nobody had logged in).
  QString lockedUser() const { return lockedUser_; }
  void setAutoLockInterval(int ms);
  int autoLockInterval() const { return idle_.interval(); }
  // Supervisors and admins: the idle minutes before the lock (0: never), stored in
  // kAutoLockMinutes, applied now and audited as a station change. False for other roles.
  bool setAutoLockMinutes(int minutes);
  void askAutoLockMinutes();

  void openReview();
  void openUsers();
  // Technicians and admins: asks for the commissioning screen (commissioningRequested).
  void openCommissioning();

  // The local spool of a server log: incidents-spool.sqlite beside the default log file.
  static QString spoolPath();
  // True while the session runs on the spool because the server could not be reached.
  bool offline() const { return offline_; }

  LoginWindow* loginWindow() const { return login_; }
  ReviewWindow* reviewWindow() const { return review_; }
  UserAdminWindow* userAdminWindow() const { return users_; }
  QAction* reviewAction() const { return reviewAction_; }
  QAction* usersAction() const { return usersAction_; }
  QAction* lockAction() const { return lockAction_; }
  QAction* lockAfterAction() const { return lockAfterAction_; }
  LockCover* lockCover() const { return cover_; }
  QAction* commissioningAction() const { return commissioningAction_; }

 signals:
  void sessionStarted(const QString& user);
  void sessionLocked();
  // A technician or admin asked for the commissioning screen.
  void commissioningRequested(const QString& technician);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void retranslate();
  void loggedInNow();
  void route();
  void closeWindows();
  // After an online login to a server log: the users into the spool, the spool forwarded.
  void syncSpool(const incidents::Actor& actor);

  QMainWindow& window_;
  IncidentRecorder& recorder_;
  std::shared_ptr<incidents::IncidentStore> store_;
  std::optional<incidents::Actor> actor_;
  QPointer<LoginWindow> login_;
  QPointer<ReviewWindow> review_;
  QPointer<UserAdminWindow> users_;
  QMenu* menu_ = nullptr;
  QAction* reviewAction_ = nullptr;
  QAction* usersAction_ = nullptr;
  QAction* lockAction_ = nullptr;
  QAction* lockAfterAction_ = nullptr;
  QAction* commissioningAction_ = nullptr;
  LockCover* cover_ = nullptr;
  QString lockedUser_;
  QTimer idle_;
  bool serverLog_ = false;
  bool offline_ = false;
};

}  // namespace vigil::gui
