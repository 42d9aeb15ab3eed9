// StartupChecks: a corrupt settings file is named, set aside and replaced by the defaults; a
// data folder that cannot be made or written gives one line naming it. Each test has its
// own XDG folders, never the user's.
#include "qt_test_application.h"
#include "startup_checks.h"
#include "temp_dir.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QStandardPaths>

#include <gtest/gtest.h>

namespace {

using vigil::gui::StartupChecks;

class StartupChecksTest : public ::testing::Test {
 protected:
  void SetUp() override {
    vigil::test::ensureApplication();
    QCoreApplication::setOrganizationName(QStringLiteral("Vigil"));
    QCoreApplication::setApplicationName(QStringLiteral("vigil"));
    root_ = QString::fromStdString(dir_.path());
    // QSettings reads XDG_CONFIG_HOME once per process: each test sets its folder directly.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, root_ + QStringLiteral("/config"));
    qputenv("XDG_DATA_HOME", QFile::encodeName(root_ + QStringLiteral("/data")));
    settingsFile_ = QSettings().fileName();
    ASSERT_TRUE(settingsFile_.startsWith(root_)) << settingsFile_.toStdString();
    QDir().mkpath(QFileInfo(settingsFile_).absolutePath());
  }

  void writeSettingsFile(const QByteArray& bytes) {
    QFile file(settingsFile_);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(bytes);
  }

  QStringList asideFiles() const {
    return QFileInfo(settingsFile_).dir().entryList({QFileInfo(settingsFile_).fileName() +
                                                     QStringLiteral(".corrupt-*")});
  }

  vigil::test::TempDir dir_;
  QString root_, settingsFile_;
};

TEST_F(StartupChecksTest, ReadableSettingsAreLeftAlone) {
  {
    QSettings settings;
    settings.setValue(QStringLiteral("session/autoLockMinutes"), 7);
  }
  EXPECT_TRUE(StartupChecks::setAsideCorruptSettings().isEmpty());
  EXPECT_TRUE(asideFiles().isEmpty());
  EXPECT_EQ(QSettings().value(QStringLiteral("session/autoLockMinutes")).toInt(), 7);
}

TEST_F(StartupChecksTest, NoSettingsFileIsNothingToDo) {
  EXPECT_TRUE(StartupChecks::setAsideCorruptSettings().isEmpty());
  EXPECT_FALSE(QFile::exists(settingsFile_));
}

TEST_F(StartupChecksTest, UnparsableSettingsAreSetAsideAndDefaultsApply) {
  const QByteArray junk("[session\nautoLockMinutes=3\n[[[=");
  writeSettingsFile(junk);
  ASSERT_EQ(QSettings().status(), QSettings::FormatError);

  const QString message = StartupChecks::setAsideCorruptSettings();
  ASSERT_EQ(asideFiles().size(), 1);
  const QString aside = QFileInfo(settingsFile_).dir().filePath(asideFiles().first());
  EXPECT_TRUE(message.contains(QDir::toNativeSeparators(settingsFile_))) << message.toStdString();
  EXPECT_TRUE(message.contains(QDir::toNativeSeparators(aside))) << message.toStdString();
  EXPECT_FALSE(QFile::exists(settingsFile_));
  QFile kept(aside);
  ASSERT_TRUE(kept.open(QIODevice::ReadOnly));
  EXPECT_EQ(kept.readAll(), junk);  // kept for inspection, byte for byte

  const QSettings fresh;
  EXPECT_EQ(fresh.status(), QSettings::NoError);
  EXPECT_FALSE(fresh.contains(QStringLiteral("session/autoLockMinutes")));
}

TEST_F(StartupChecksTest, ZeroedSettingsFileIsCorruptToo) {
  // A file zeroed by a power cut parses as "no keys": without this check it would pass.
  writeSettingsFile(QByteArray(4096, '\0'));
  const QString message = StartupChecks::setAsideCorruptSettings();
  EXPECT_FALSE(message.isEmpty());
  EXPECT_EQ(asideFiles().size(), 1);
  EXPECT_FALSE(QFile::exists(settingsFile_));
}

TEST_F(StartupChecksTest, WritableDataFolderIsMadeAndAccepted) {
  EXPECT_TRUE(StartupChecks::dataFolderProblem().isEmpty());
  EXPECT_TRUE(QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).exists());
}

TEST_F(StartupChecksTest, DataFolderThatCannotBeMadeIsNamed) {
  // A file where the data folder's parent should be: no user, root included, can make it.
  const QString blocker = root_ + QStringLiteral("/blocker");
  QFile file(blocker);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.close();
  qputenv("XDG_DATA_HOME", QFile::encodeName(blocker));
  const QString problem = StartupChecks::dataFolderProblem();
  EXPECT_TRUE(problem.startsWith(QStringLiteral("no writable data folder"))) << problem.toStdString();
  EXPECT_TRUE(problem.contains(QDir::toNativeSeparators(blocker))) << problem.toStdString();
  EXPECT_TRUE(problem.contains(QStringLiteral("XDG_DATA_HOME")));
  EXPECT_FALSE(problem.contains(QLatin1Char('\n')));
}

}  // namespace
