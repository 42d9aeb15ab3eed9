// The built `vigil`, run as an operator or a script would: --version, --help, bad options,
// --screenshot (PNG ≥ 1024 px wide showing the live station) and its failures.
// Usage: tst_gui_app PATH/TO/vigil [gtest flags]. Runs offscreen, with a private settings
// folder (XDG_CONFIG_HOME) so that the user's settings are never touched.
#include "vigil/core/version.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <cstdlib>
#include <filesystem>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>

namespace {

QString g_vigil;  // the executable under test

struct ProcessResult {
  int exitCode = -1;
  bool finished = false;
  QString out;
  QString err;
};

ProcessResult runVigil(const QStringList& arguments, const QString& configHome,
                       const QString& runtimeDir, bool withDisplay, int timeoutMs = 90000) {
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("XDG_CONFIG_HOME"), configHome);
  env.insert(QStringLiteral("XDG_RUNTIME_DIR"), runtimeDir);
  env.insert(QStringLiteral("LANG"), QStringLiteral("C.UTF-8"));
  env.remove(QStringLiteral("LANGUAGE"));
  env.remove(QStringLiteral("LC_ALL"));
  if (withDisplay) {
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  } else {
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
  }
  process.setProcessEnvironment(env);
  process.start(g_vigil, arguments);
  ProcessResult run;
  if (!process.waitForStarted(10000)) return run;
  run.finished = process.waitForFinished(timeoutMs);
  if (!run.finished) {
    process.kill();
    process.waitForFinished(5000);
  }
  run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  run.out = QString::fromLocal8Bit(process.readAllStandardOutput());
  run.err = QString::fromLocal8Bit(process.readAllStandardError());
  return run;
}

// The lines vigil itself wrote (Qt's own warnings, if any, are not counted).
int countLines(const QString& text) {
  int n = 0;
  for (const QString& line : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
    if (line.startsWith(QLatin1String("vigil: "))) ++n;
  return n;
}

class AppTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
  QString path(const QString& name) const { return dir_.filePath(name); }
  QString configHome() const { return dir_.filePath(QStringLiteral("config")); }
  // Private XDG_CONFIG_HOME and XDG_RUNTIME_DIR (the latter must be mode 0700, as
  // QTemporaryDir makes it).
  ProcessResult runApp(const QStringList& arguments, bool withDisplay = true) {
    return runVigil(arguments, configHome(), dir_.path(), withDisplay);
  }
  void expectDemoViewAndRefusalWithoutDemo(const QString& view, QRgb colour);
  QTemporaryDir dir_;
};

TEST_F(AppTest, VersionNeedsNoDisplay) {
  const ProcessResult run = runApp({QStringLiteral("--version")}, /*withDisplay=*/false);
  ASSERT_TRUE(run.finished);
  EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
  EXPECT_EQ(run.out, QStringLiteral("vigil %1\n").arg(QLatin1String(vigil::versionString())));
  EXPECT_EQ(run.out, QStringLiteral("vigil 0.1.0\n"));
  EXPECT_TRUE(run.err.isEmpty()) << run.err.toStdString();
}

TEST_F(AppTest, HelpListsTheOptions) {
  const ProcessResult run = runApp({QStringLiteral("--help")}, /*withDisplay=*/false);
  ASSERT_TRUE(run.finished);
  EXPECT_EQ(run.exitCode, 0);
  for (const char* option : {"--screenshot", "--lang", "--scene", "--seed", "--version"})
    EXPECT_TRUE(run.out.contains(QLatin1String(option))) << option;
}

TEST_F(AppTest, HelpInFrench) {
  const ProcessResult run =
      runApp({QStringLiteral("--lang"), QStringLiteral("fr"), QStringLiteral("--help")},
             /*withDisplay=*/false);
  ASSERT_TRUE(run.finished);
  EXPECT_EQ(run.exitCode, 0);
  EXPECT_TRUE(run.out.contains(QStringLiteral("Affiche la version"))) << run.out.toStdString();
}

TEST_F(AppTest, BadOptionsExit2WithOneLine) {
  const QList<QStringList> cases = {
      {QStringLiteral("--scene"), QStringLiteral("garden")},
      {QStringLiteral("--seed"), QStringLiteral("minus-one")},
      {QStringLiteral("--lang"), QStringLiteral("de")},
      {QStringLiteral("--no-such-option")},
      {QStringLiteral("stray-argument")},
  };
  for (const QStringList& arguments : cases) {
    const ProcessResult run = runApp(arguments, /*withDisplay=*/false);
    ASSERT_TRUE(run.finished);
    EXPECT_EQ(run.exitCode, 2) << arguments.join(' ').toStdString();
    EXPECT_EQ(countLines(run.err), 1) << run.err.toStdString();
    EXPECT_TRUE(run.err.startsWith(QLatin1String("vigil: "))) << run.err.toStdString();
  }
}

void expectStationScreenshot(const QString& file) {
  const QImage image(file);
  ASSERT_FALSE(image.isNull()) << "not a readable image: " << file.toStdString();
  EXPECT_GE(image.width(), 1024);
  EXPECT_GE(image.height(), 600);
  // Not a flat colour, and far more colours than a window of flat panels and antialiased
  // text: the rendered station (noise, shading) is in it.
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
  EXPECT_GT(colours.size(), 1000) << "the camera picture seems missing";
}

TEST_F(AppTest, ScreenshotOfTheLiveStation) {
  const QString file = path(QStringLiteral("station.png"));
  const ProcessResult run = runApp({QStringLiteral("--screenshot"), file});
  ASSERT_TRUE(run.finished) << "vigil --screenshot did not finish";
  EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
  ASSERT_TRUE(QFileInfo::exists(file));
  expectStationScreenshot(file);
  // The workstation creates its files owner-only (umask 077), whatever the caller's umask.
  EXPECT_EQ(std::filesystem::status(file.toStdString()).permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  // A screenshot run leaves the operator's window layout alone.
  EXPECT_FALSE(QFileInfo::exists(configHome() + QStringLiteral("/Vigil/vigil.conf")));
}

TEST_F(AppTest, ScreenshotInFrenchOfAnotherScene) {
  const QString file = path(QStringLiteral("board.png"));
  const ProcessResult run =
      runApp({QStringLiteral("--lang"), QStringLiteral("fr"), QStringLiteral("--scene"),
              QStringLiteral("board"), QStringLiteral("--seed"), QStringLiteral("7"),
              QStringLiteral("--screenshot"), file});
  ASSERT_TRUE(run.finished);
  EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
  expectStationScreenshot(file);
}

// --demo: the region on the knife, Illuminate & analyse, then the picture with the maps.
bool containsColour(const QImage& image, QRgb colour, int tolerance = 8) {
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - qRed(colour)) <= tolerance &&
          std::abs(qGreen(p) - qGreen(colour)) <= tolerance &&
          std::abs(qBlue(p) - qBlue(colour)) <= tolerance)
        return true;
    }
  return false;
}

TEST_F(AppTest, DemoScreenshotShowsTheNormalMaps) {
  const QString file = path(QStringLiteral("demo.png"));
  const ProcessResult run = runApp({QStringLiteral("--screenshot"), file, QStringLiteral("--demo"),
                                    QStringLiteral("--scene"), QStringLiteral("knife")});
  ASSERT_TRUE(run.finished) << "vigil --screenshot --demo did not finish";
  EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
  const QImage shot(file);
  ASSERT_FALSE(shot.isNull());
  EXPECT_GE(shot.width(), 1024);
  // The legends' end colours are drawn only once maps are shown.
  EXPECT_TRUE(containsColour(shot, qRgb(0x21, 0x66, 0xac)));  // N_x: -1
  EXPECT_TRUE(containsColour(shot, qRgb(0xfd, 0xe7, 0x25)));  // N_z: 1
}

// `vigil --screenshot F --view VIEW --demo`: it finishes with exit 0 and a wide picture that
// shows `colour`; without --demo (nobody logged in) it refuses in one line, writing nothing.
void AppTest::expectDemoViewAndRefusalWithoutDemo(const QString& view, QRgb colour) {
  const QString file = path(view + QStringLiteral(".png"));
  const ProcessResult run = runApp({QStringLiteral("--screenshot"), file, QStringLiteral("--view"), view,
                                    QStringLiteral("--demo")});
  ASSERT_TRUE(run.finished) << "vigil --view " << view.toStdString() << " --demo did not finish";
  EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
  const QImage shot(file);
  ASSERT_FALSE(shot.isNull());
  EXPECT_GE(shot.width(), 1024);
  EXPECT_TRUE(containsColour(shot, colour));

  const QString none = path(QStringLiteral("none.png"));
  const ProcessResult refused = runApp({QStringLiteral("--screenshot"), none, QStringLiteral("--view"), view});
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(countLines(refused.err), 1) << refused.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(none));
}

// --view review --demo: the supervisor's review screen on demo incidents in a temporary
// log: the newest incident (a knife) with its maps (the N_z legend's end colour), the user's
// own log untouched.
TEST_F(AppTest, ReviewDemoScreenshotShowsAnIncident) {
  expectDemoViewAndRefusalWithoutDemo(QStringLiteral("review"), qRgb(0xfd, 0xe7, 0x25));
}

// --view commissioning --demo: the technician's screen on a rendered station picture, the
// band outlined (the zone overlay's amber outline) and clustered, in a temporary folder.
TEST_F(AppTest, CommissioningDemoScreenshotShowsTheZones) {
  expectDemoViewAndRefusalWithoutDemo(QStringLiteral("commissioning"), qRgb(0xff, 0xc1, 0x07));
}

// --view users --demo: the admin's users window on the demo users in a temporary log (the
// list's dark base is drawn once the users are loaded).
TEST_F(AppTest, UsersDemoScreenshotShowsTheUsers) {
  expectDemoViewAndRefusalWithoutDemo(QStringLiteral("users"), qRgb(0x1e, 0x1f, 0x22));
}

TEST_F(AppTest, UnwritableScreenshotExits2) {
  const QString file = path(QStringLiteral("no/such/folder/shot.png"));
  const ProcessResult run = runApp({QStringLiteral("--screenshot"), file});
  ASSERT_TRUE(run.finished);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_EQ(countLines(run.err), 1) << run.err.toStdString();
  EXPECT_TRUE(run.err.contains(QLatin1String("shot.png"))) << run.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(file));

  const ProcessResult bad =
      runApp({QStringLiteral("--screenshot"), path(QStringLiteral("shot.xyz"))});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(bad.err.contains(QLatin1String(".png"))) << bad.err.toStdString();

  // A folder where the file should be.
  QDir(dir_.path()).mkdir(QStringLiteral("taken.png"));
  const ProcessResult taken =
      runApp({QStringLiteral("--screenshot"), path(QStringLiteral("taken.png"))});
  EXPECT_EQ(taken.exitCode, 2) << taken.err.toStdString();
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QCoreApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s PATH/TO/vigil [gtest flags]\n", argv[0]);
    return 2;
  }
  g_vigil = QFileInfo(QString::fromLocal8Bit(argv[1])).absoluteFilePath();
  if (!QFileInfo(g_vigil).isExecutable()) {
    std::fprintf(stderr, "not an executable: %s\n", argv[1]);
    return 2;
  }
  return RUN_ALL_TESTS();
}
