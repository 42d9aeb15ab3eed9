// The workstation's lock (issue 19) with real widgets: after the idle time the session ends,
// an opaque cover hides the camera picture (a red frame here) and the review closes; the
// login names who locked it, a wrong password is a failed login audited with the
// workstation's name, and the right one brings the picture back. The idle minutes are a
// supervisor's setting that persists and is audited.
#include "analysis/incident_recorder.h"
#include "lock_cover.h"
#include "login_window.h"
#include "qt_test_application.h"
#include "review_window.h"
#include "session_controller.h"
#include "temp_dir.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QPixmap>
#include <QPushButton>
#include <QRegularExpression>
#include <QTest>

namespace {

using vigil::gui::SessionController;

// Pixels of the test's camera picture (pure red) in a grab of the window.
int redPixels(QWidget& window) {
  const QImage image = window.grab().toImage().convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      n += qRed(p) > 220 && qGreen(p) < 40 && qBlue(p) < 40;
    }
  return n;
}

class SessionLockTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  void SetUp() override {
    SessionController::kAutoLockMinutes.remove();
    auto* picture = new QLabel;
    QPixmap red(240, 160);
    red.fill(Qt::red);
    picture->setPixmap(red);
    window.setCentralWidget(picture);
    window.resize(480, 360);
    window.show();
    session = std::make_unique<SessionController>(window, recorder);
    QString error;
    ASSERT_TRUE(session->start(QString::fromStdString(dir.file("log.db")), &error)) << error.toStdString();
    ASSERT_TRUE(vigil::test::waitUntil([&] { return !login()->createdUsersText().isEmpty(); }, 20000));
    const QRegularExpression row(QStringLiteral("<td>([a-z]+)</td><td>[^<]*</td><td><tt>([^<]+)</tt>"));
    for (auto it = row.globalMatch(login()->createdUsersText()); it.hasNext();) {
      const auto m = it.next();
      passwords[m.captured(1)] = m.captured(2);
    }
  }
  void TearDown() override {
    session.reset();
    SessionController::kAutoLockMinutes.remove();
  }
  vigil::gui::LoginWindow* login() { return session->loginWindow(); }
  // Types the password (the user name as the login shows it unless `user` is given).
  bool enter(const QString& password, const QString& user = {}) {
    if (!user.isEmpty()) login()->userEdit()->setText(user);
    login()->passwordEdit()->setText(password);
    QTest::keyClick(login()->passwordEdit(), Qt::Key_Return);
    return vigil::test::waitUntil([&] { return session->loggedIn() || login()->loginButton()->isEnabled(); }, 20000) &&
           session->loggedIn();
  }
  std::vector<vigil::incidents::AuditRow> trail() {
    recorder.storeThread()->waitForDone();
    vigil::incidents::IncidentStore store(dir.file("log.db"));
    return store.audit(store.login("admin", passwords["admin"].toStdString()));
  }

  vigil::test::TempDir dir;
  QMainWindow window;
  vigil::gui::IncidentRecorder recorder;
  std::unique_ptr<SessionController> session;
  QMap<QString, QString> passwords;
};

TEST_F(SessionLockTest, BeforeTheFirstLoginThePictureIsCovered) {
  EXPECT_TRUE(session->lockCover()->covering());
  EXPECT_EQ(redPixels(window), 0);
  ASSERT_TRUE(enter(passwords["demo"], QStringLiteral("demo")));
  EXPECT_FALSE(session->lockCover()->covering());
  EXPECT_GT(redPixels(window), 240 * 160 / 2);
}

TEST_F(SessionLockTest, IdleLocksCoversThePictureAndOnlyThePasswordUnlocks) {
  ASSERT_TRUE(enter(passwords["supervisor"], QStringLiteral("supervisor")));
  session->reviewAction()->trigger();
  ASSERT_NE(session->reviewWindow(), nullptr);
  EXPECT_GT(redPixels(window), 240 * 160 / 2);  // the picture is there while unlocked
  session->setAutoLockInterval(300);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !session->loggedIn(); }, 5000));

  EXPECT_EQ(session->reviewWindow(), nullptr);  // the incident data closed
  EXPECT_TRUE(session->lockCover()->covering());
  EXPECT_EQ(session->lockCover()->geometry(), window.rect());
  EXPECT_EQ(redPixels(window), 0);
  window.resize(640, 480);  // still covered when the window grows
  EXPECT_EQ(session->lockCover()->geometry(), window.rect());
  EXPECT_EQ(redPixels(window), 0);
  EXPECT_EQ(session->lockedUser(), QStringLiteral("supervisor"));
  EXPECT_TRUE(session->lockCover()->text().contains(QStringLiteral("supervisor")));
  EXPECT_EQ(login()->userEdit()->text(), QStringLiteral("supervisor"));
  EXPECT_TRUE(login()->messageText().contains(QStringLiteral("inactivity")));
  EXPECT_FALSE(window.isEnabled());

  EXPECT_FALSE(enter(QStringLiteral("not the password")));
  EXPECT_TRUE(session->lockCover()->covering());
  EXPECT_EQ(redPixels(window), 0);
  const std::string workstation = vigil::incidents::IncidentStore(dir.file("log.db")).workstationName();
  ASSERT_FALSE(workstation.empty());
  bool audited = false;
  for (const auto& row : trail())
    audited = audited || (row.action == "failed login" && row.actor == "supervisor" &&
                          row.detail.find(workstation) != std::string::npos);
  EXPECT_TRUE(audited) << "no failed login of supervisor naming " << workstation;

  ASSERT_TRUE(enter(passwords["supervisor"]));
  EXPECT_FALSE(session->lockCover()->covering());
  EXPECT_TRUE(session->lockedUser().isEmpty());
  EXPECT_TRUE(window.isEnabled());
  EXPECT_GT(redPixels(window), 240 * 160 / 2);
}

TEST_F(SessionLockTest, AnotherUserMayLogInAtTheLock) {
  ASSERT_TRUE(enter(passwords["supervisor"], QStringLiteral("supervisor")));
  session->lockAction()->trigger();
  ASSERT_EQ(session->lockedUser(), QStringLiteral("supervisor"));
  ASSERT_TRUE(enter(passwords["demo"], QStringLiteral("demo")));
  EXPECT_EQ(session->userName(), QStringLiteral("demo"));
  EXPECT_FALSE(session->reviewAction()->isVisible());
  EXPECT_FALSE(session->lockCover()->covering());
}

TEST_F(SessionLockTest, TheIdleMinutesAreASupervisorsSettingThatPersistsAndIsAudited) {
  EXPECT_EQ(SessionController::kAutoLockMinutes.defaultValue(), 10);
  EXPECT_EQ(session->autoLockInterval(), 10 * 60 * 1000);
  ASSERT_TRUE(enter(passwords["demo"], QStringLiteral("demo")));
  EXPECT_FALSE(session->lockAfterAction()->isVisible());
  EXPECT_FALSE(session->setAutoLockMinutes(0));  // an operator cannot switch the lock off
  EXPECT_EQ(SessionController::kAutoLockMinutes.value(), 10);
  session->lock();
  ASSERT_TRUE(enter(passwords["supervisor"], QStringLiteral("supervisor")));
  EXPECT_TRUE(session->lockAfterAction()->isVisible());
  ASSERT_TRUE(session->setAutoLockMinutes(3));
  EXPECT_EQ(session->autoLockInterval(), 3 * 60 * 1000);
  EXPECT_EQ(SessionController::kAutoLockMinutes.value(), 3);
  bool audited = false;
  for (const auto& row : trail())
    audited = audited || (row.action == "station change" && row.actor == "supervisor" &&
                          row.detail.find("auto-lock minutes") != std::string::npos &&
                          row.detail.find("10 -> 3") != std::string::npos);
  EXPECT_TRUE(audited);
  // The next start of the workstation reads it back; 0 means never.
  session.reset();
  SessionController next(window, recorder);
  EXPECT_EQ(next.autoLockInterval(), 3 * 60 * 1000);
  SessionController::kAutoLockMinutes.setValue(0);
  SessionController never(window, recorder);
  EXPECT_EQ(never.autoLockInterval(), 0);
}

}  // namespace
