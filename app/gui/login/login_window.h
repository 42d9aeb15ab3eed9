#pragma once
// The login of the workstation: user and password checked by the incident store (Argon2id
// on the store's thread, never the GUI thread). A window of its own, not modal: the live
// video behind it keeps running. On the first run it shows, once, the demo users that were
// just created with their passwords.

#include <QFutureWatcher>
#include <QThreadPool>
#include <QVector>
#include <QWidget>

#include <memory>
#include <optional>

#include "demo_users.h"
#include "vigil/incidents/incident_store.h"

class QLabel;
class QLineEdit;
class QPushButton;

namespace vigil::gui {

class LoginWindow : public QWidget {
  Q_OBJECT

 public:
  LoginWindow(std::shared_ptr<incidents::IncidentStore> store, QThreadPool* storeThread,
              QWidget* parent = nullptr);
  ~LoginWindow() override;

  // The users created on this first run, shown until the user confirms having noted them.
  void showCreatedUsers(const QVector<CreatedUser>& users);
  // Empties the password, says why the session was locked (may be empty) and focuses.
  void reset(const QString& reason = {});
  // The logged-in user after loggedIn(); empty before.
  std::optional<incidents::Actor> takeActor();

  QLineEdit* userEdit() const { return user_; }
  QLineEdit* passwordEdit() const { return password_; }
  QPushButton* loginButton() const { return login_; }
  QString messageText() const;
  QString createdUsersText() const;

 signals:
  void loggedIn();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Attempt {
    std::optional<incidents::Actor> actor;
    QString error;
  };
  void retranslate();
  void submit();
  void finished();

  std::shared_ptr<incidents::IncidentStore> store_;
  QThreadPool* storeThread_;
  QLabel* title_ = nullptr;
  QLabel* userLabel_ = nullptr;
  QLabel* passwordLabel_ = nullptr;
  QLineEdit* user_ = nullptr;
  QLineEdit* password_ = nullptr;
  QPushButton* login_ = nullptr;
  QLabel* message_ = nullptr;
  QWidget* created_ = nullptr;
  QLabel* createdText_ = nullptr;
  QPushButton* noted_ = nullptr;
  QFutureWatcher<Attempt> watcher_;
  std::optional<incidents::Actor> actor_;
};

}  // namespace vigil::gui
