// The login and the roles: the first run creates the demo users and shows their passwords
// once; the operator screen takes no input until a login; operators get no review, a
// supervisor reaches the review screen, an admin the user list (add, role, new password);
// wrong passwords are refused; Lock and the inactivity timer end the session and close the
// supervisor's windows.
#include "analysis/incident_recorder.h"
#include "pg_test_server.h"
#include "login_window.h"
#include "qt_test_application.h"
#include "review_window.h"
#include "session_controller.h"
#include "temp_dir.h"
#include "user_admin_window.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QLineEdit>
#include <QMainWindow>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>
#include <QTreeWidget>
#include <QFile>
#include <QStatusBar>

#include <opencv2/core.hpp>

namespace vigil::test {
// One small incident (a grey frame) for the spool.
incidents::NewIncident smallIncident() {
  incidents::NewIncident n;
  n.camera = "cam-1";
  n.images.push_back({"ambient", cv::Mat(24, 32, CV_8UC3, cv::Scalar(90, 90, 90))});
  return n;
}
}  // namespace vigil::test

namespace {

using vigil::gui::SessionController;

class SessionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  // The incident log: a file here; a PostgreSQL server in SessionOnServer.
  virtual std::string log() { return dir.file("log.db"); }
  void SetUp() override {
    window.show();
    session = std::make_unique<SessionController>(window, recorder);
    QString error;
    ASSERT_TRUE(session->start(QString::fromStdString(log()), &error)) << error.toStdString();
    ASSERT_TRUE(vigil::test::waitUntil([&] { return !login()->createdUsersText().isEmpty(); }, 20000));
    // The passwords shown once: <td>name</td><td>role&nbsp;&nbsp;</td><td><tt>password</tt></td>
    const QRegularExpression row(QStringLiteral("<td>([a-z]+)</td><td>[^<]*</td><td><tt>([^<]+)</tt>"));
    for (auto it = row.globalMatch(login()->createdUsersText()); it.hasNext();) {
      const auto m = it.next();
      passwords[m.captured(1)] = m.captured(2);
    }
  }
  void TearDown() override { session.reset(); }
  vigil::gui::LoginWindow* login() { return session->loginWindow(); }
  bool logIn(const QString& user, const QString& password) {
    login()->userEdit()->setText(user);
    login()->passwordEdit()->setText(password);
    QTest::keyClick(login()->passwordEdit(), Qt::Key_Return);
    return vigil::test::waitUntil([&] { return session->loggedIn() || login()->loginButton()->isEnabled(); }, 20000) &&
           session->loggedIn();
  }

  vigil::test::TempDir dir;
  QMainWindow window;
  vigil::gui::IncidentRecorder recorder;
  std::unique_ptr<SessionController> session;
  QMap<QString, QString> passwords;
};

TEST_F(SessionTest, FirstRunShowsTheDemoUsersOnceAndLocksTheScreen) {
  EXPECT_EQ(passwords.keys(), (QStringList{"admin", "demo", "supervisor", "technician"}));
  EXPECT_EQ(passwords["demo"], QStringLiteral("vigil-demo-operator"));
  EXPECT_NE(passwords["admin"], passwords["supervisor"]);
  EXPECT_GE(passwords["admin"].size(), 12);
  EXPECT_FALSE(window.isEnabled());
  EXPECT_TRUE(login()->isVisible());
  EXPECT_FALSE(session->loggedIn());
  QTest::mouseClick(login()->findChildren<QPushButton*>().last(), Qt::LeftButton);  // "noted"
  EXPECT_TRUE(login()->createdUsersText().isEmpty());
}

TEST_F(SessionTest, OperatorsGetTheOperatorScreenOnly) {
  ASSERT_TRUE(logIn("demo", passwords["demo"]));
  EXPECT_TRUE(window.isEnabled());
  EXPECT_FALSE(login()->isVisible());
  EXPECT_TRUE(recorder.hasSession());
  EXPECT_EQ(recorder.userName(), QStringLiteral("demo"));
  EXPECT_FALSE(session->reviewAction()->isVisible());
  EXPECT_FALSE(session->usersAction()->isVisible());
  EXPECT_FALSE(session->commissioningAction()->isVisible());
  QSignalSpy commissioning(session.get(), &SessionController::commissioningRequested);
  session->openCommissioning();
  EXPECT_EQ(commissioning.count(), 0);
  session->openReview();
  EXPECT_EQ(session->reviewWindow(), nullptr);
}

TEST_F(SessionTest, TechniciansReachCommissioningOnly) {
  ASSERT_TRUE(logIn("technician", passwords["technician"]));
  EXPECT_TRUE(session->commissioningAction()->isVisible());
  EXPECT_FALSE(session->reviewAction()->isVisible());
  EXPECT_FALSE(session->usersAction()->isVisible());
  QSignalSpy commissioning(session.get(), &SessionController::commissioningRequested);
  session->commissioningAction()->trigger();
  ASSERT_EQ(commissioning.count(), 1);
  EXPECT_EQ(commissioning.at(0).at(0).toString(), QStringLiteral("technician"));
  session->openReview();
  EXPECT_EQ(session->reviewWindow(), nullptr);
}

TEST_F(SessionTest, AWrongPasswordIsRefused) {
  EXPECT_FALSE(logIn("supervisor", "not the password"));
  EXPECT_FALSE(login()->messageText().isEmpty());
  EXPECT_FALSE(window.isEnabled());
  EXPECT_TRUE(login()->passwordEdit()->text().isEmpty());
  EXPECT_FALSE(logIn("nobody", "x"));
}

TEST_F(SessionTest, SupervisorsReachTheReviewAndLockClosesIt) {
  ASSERT_TRUE(logIn("supervisor", passwords["supervisor"]));
  EXPECT_TRUE(session->reviewAction()->isVisible());
  EXPECT_FALSE(session->usersAction()->isVisible());
  session->reviewAction()->trigger();
  ASSERT_NE(session->reviewWindow(), nullptr);
  EXPECT_TRUE(session->reviewWindow()->isVisible());
  session->lockAction()->trigger();
  EXPECT_FALSE(session->loggedIn());
  EXPECT_EQ(session->reviewWindow(), nullptr);
  EXPECT_FALSE(recorder.hasSession());
  EXPECT_FALSE(window.isEnabled());
  EXPECT_TRUE(login()->isVisible());
}

TEST_F(SessionTest, InactivityLocksAndInputKeepsTheSessionOpen) {
  ASSERT_TRUE(logIn("supervisor", passwords["supervisor"]));
  session->setAutoLockInterval(400);
  for (int i = 0; i < 5; ++i) {  // input every 150 ms: still open after 750 ms
    vigil::test::processEventsFor(150);
    QTest::mouseMove(&window, QPoint(10 + i, 10));
  }
  EXPECT_TRUE(session->loggedIn());
  EXPECT_TRUE(vigil::test::waitUntil([&] { return !session->loggedIn(); }, 3000));
  EXPECT_TRUE(login()->messageText().contains(QStringLiteral("inactivity")));
}

TEST_F(SessionTest, AdminsManageUsersInTheStore) {
  ASSERT_TRUE(logIn("admin", passwords["admin"]));
  EXPECT_TRUE(session->usersAction()->isVisible());
  session->openUsers();
  vigil::gui::UserAdminWindow* users = session->userAdminWindow();
  ASSERT_NE(users, nullptr);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return users->userList()->topLevelItemCount() == 4; }));
  users->addUser(QStringLiteral("alice"), vigil::incidents::Role::Operator, QStringLiteral("alice password 1"));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return users->userList()->topLevelItemCount() == 5; }, 20000));
  users->setRole(QStringLiteral("alice"), vigil::incidents::Role::Supervisor);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return users->messageText().contains(QStringLiteral("alice is now")); }, 20000));
  users->resetPassword(QStringLiteral("alice"));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return users->messageText().contains(QStringLiteral("New password")); }, 20000));
  const QString fresh = users->messageText().section(QStringLiteral(": "), -1);
  users->addUser(QStringLiteral("alice"), vigil::incidents::Role::Operator, QStringLiteral("again"));
  // A second alice is refused by the store, with its reason shown.
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !users->busy() && !users->messageText().contains(QStringLiteral("New password")); }, 20000));
  EXPECT_FALSE(users->messageText().contains(QStringLiteral("added"))) << users->messageText().toStdString();
  EXPECT_FALSE(users->messageText().isEmpty());
  EXPECT_EQ(users->userList()->topLevelItemCount(), 5);
  session->lock();
  ASSERT_TRUE(logIn("alice", fresh));
  EXPECT_TRUE(session->reviewAction()->isVisible());  // the new role
}

}  // namespace

// The workstation's store setting may name the control room's server (issue 15): the same
// first run, login and roles on a log on PostgreSQL.
class SessionOnServer : public SessionTest {
 protected:
  std::string log() override { return vigil::test::PgTestServer::instance().createDatabase(); }
};

TEST_F(SessionOnServer, ALogOnTheServerGivesTheSameLoginAndRoles) {
  EXPECT_EQ(passwords.keys(), (QStringList{"admin", "demo", "supervisor", "technician"}));
  EXPECT_FALSE(logIn("demo", "not the password"));
  ASSERT_TRUE(logIn("demo", passwords["demo"]));
  EXPECT_TRUE(recorder.hasSession());
  EXPECT_EQ(recorder.userName(), QStringLiteral("demo"));
}

// The server away at start (issue 15): the session runs on the local spool with the users an
// earlier online login copied there, the status bar says so, and the next login with the
// server back forwards what was recorded offline.
TEST(SessionOffline, AnUnreachableServerRunsOnTheSpoolAndTheNextLoginForwardsIt) {
  vigil::test::ensureApplication();
  using namespace vigil::incidents;
  auto& server = vigil::test::PgTestServer::instance();
  const std::string log = server.createDatabase();
  {
    IncidentStore store(log);
    const Actor root = store.bootstrapUser("root", Role::Admin, "admin password");
    store.addUser(root, "op", Role::Operator, "operator password");
  }
  QFile::remove(SessionController::spoolPath());
  QMainWindow window;
  window.show();
  vigil::gui::IncidentRecorder recorder;
  auto logInAs = [](SessionController& s, const char* user, const char* password) {
    s.loginWindow()->userEdit()->setText(QString::fromLatin1(user));
    s.loginWindow()->passwordEdit()->setText(QString::fromLatin1(password));
    QTest::keyClick(s.loginWindow()->passwordEdit(), Qt::Key_Return);
    return vigil::test::waitUntil([&] { return s.loggedIn(); }, 20000);
  };
  const auto spooledUsers = [] {
    if (!QFile::exists(SessionController::spoolPath())) return false;
    IncidentStore spool(SessionController::spoolPath().toStdString());
    return spool.hasUsers();
  };
  QString error;
  {
    SessionController online(window, recorder);
    ASSERT_TRUE(online.start(QString::fromStdString(log), &error)) << error.toStdString();
    ASSERT_TRUE(logInAs(online, "op", "operator password"));
    ASSERT_TRUE(vigil::test::waitUntil(spooledUsers, 10000));
    recorder.storeThread()->waitForDone();
  }
  {
    SessionController offline(window, recorder);
    ASSERT_TRUE(offline.start(QStringLiteral("postgresql://vigiltest:x@127.0.0.1:1/gone"), &error)) << error.toStdString();
    EXPECT_TRUE(offline.offline());
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("local spool")));
    ASSERT_TRUE(logInAs(offline, "op", "operator password"));  // checked against the copied users
    EXPECT_TRUE(recorder.hasSession());
    recorder.storeThread()->waitForDone();
  }
  {
    // What the recorder stored meanwhile (on the spool's store, as it does).
    IncidentStore spool(SessionController::spoolPath().toStdString());
    spool.insert(spool.login("op", "operator password"), vigil::test::smallIncident());
  }
  SessionController back(window, recorder);
  ASSERT_TRUE(back.start(QString::fromStdString(log), &error)) << error.toStdString();
  EXPECT_FALSE(back.offline());
  ASSERT_TRUE(logInAs(back, "op", "operator password"));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.statusBar()->currentMessage().contains(QStringLiteral("forwarded")); },
                                     10000))
      << window.statusBar()->currentMessage().toStdString();
  recorder.storeThread()->waitForDone();
  IncidentStore store(log);
  const auto trail = store.audit(store.login("root", "admin password"));
  bool forwarded = false;
  for (const auto& row : trail) forwarded = forwarded || row.action == "forwarded";
  EXPECT_TRUE(forwarded);
  EXPECT_TRUE(store.verify().ok());
}
