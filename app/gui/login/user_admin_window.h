#pragma once
// The admin's user management: the users with role and lock state; add a user, set a role,
// reset a password (a fresh random one shown once; it also unlocks). The store checks that
// the acting user is an admin; every call runs on the store's thread.

#include <QFutureWatcher>
#include <QThreadPool>
#include <QWidget>

#include <functional>
#include <memory>

#include "vigil/incidents/incident_store.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace vigil::gui {

class UserAdminWindow : public QWidget {
  Q_OBJECT

 public:
  UserAdminWindow(std::shared_ptr<incidents::IncidentStore> store, const incidents::Actor& actor,
                  QThreadPool* storeThread, QWidget* parent = nullptr);
  ~UserAdminWindow() override;

  void reload();
  void addUser(const QString& name, incidents::Role role, const QString& password);
  void setRole(const QString& name, incidents::Role role);
  // A new random password for `name`, shown in the message line once.
  void resetPassword(const QString& name);

  QTreeWidget* userList() const { return list_; }
  QString messageText() const;
  bool busy() const { return watcher_.isRunning(); }

 signals:
  void changed();  // after every store call (message says how it went)

 private:
  struct Outcome {
    std::vector<incidents::UserInfo> users;
    QString message;
    bool ok = true;
  };
  void run(std::function<QString(incidents::IncidentStore&, const incidents::Actor&)> action);
  void done();
  QString selectedUser() const;

  std::shared_ptr<incidents::IncidentStore> store_;
  incidents::Actor actor_;
  QThreadPool* storeThread_;
  QTreeWidget* list_ = nullptr;
  QLineEdit* newName_ = nullptr;
  QComboBox* newRole_ = nullptr;
  QLineEdit* newPassword_ = nullptr;
  QComboBox* role_ = nullptr;
  QLabel* message_ = nullptr;
  QFutureWatcher<Outcome> watcher_;
};

}  // namespace vigil::gui
