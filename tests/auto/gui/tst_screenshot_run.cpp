// ScreenshotRun: saves after the wanted number of frames (exit 0), gives up without frames
// (exit 1) or when the camera fails (1), refuses a file it cannot write (2).
#include "window/main_window.h"
#include "qt_test_application.h"
#include "screenshot_run.h"
#include "vigil/widgets/camera/camera_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>

namespace {

using vigil::gui::MainWindow;
using vigil::gui::ScreenshotRun;

class ScreenshotRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
  QTemporaryDir dir_;
};

QImage frame() {
  QImage image(64, 48, QImage::Format_RGB32);
  image.fill(QColor(30, 140, 200));
  return image;
}

TEST_F(ScreenshotRunTest, SavesAfterTheWantedFramesAtLeast1024Wide) {
  MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.resize(800, 500);  // narrower than a screenshot may be
  const QString file = dir_.filePath(QStringLiteral("shot.png"));
  ScreenshotRun run(&window, file, 3, 30);
  QSignalSpy finished(&run, &ScreenshotRun::finished);
  run.start();
  window.show();
  EXPECT_GE(window.width(), ScreenshotRun::kMinimumWidth);
  for (int k = 1; k <= 2; ++k) {
    window.showFrame(frame(), static_cast<quint64>(k), 0);
    window.cameraView()->grab();  // paints the frame
  }
  QCoreApplication::processEvents();
  EXPECT_EQ(finished.count(), 0);  // two frames are not enough
  EXPECT_FALSE(QFile::exists(file));
  window.showFrame(frame(), 3, 0);
  window.cameraView()->grab();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return finished.count() == 1; }));
  EXPECT_EQ(finished.at(0).at(0).toInt(), 0);
  const QImage saved(file);
  ASSERT_FALSE(saved.isNull());
  EXPECT_GE(saved.width(), 1024);
}

// --demo: after the wanted frames it asks for the demo, and saves only a few frames after
// the analysis is shown; a failed analysis is still saved but exits 1.
void showFrames(MainWindow& window, quint64& sequence, int count) {
  for (int k = 0; k < count; ++k) {
    window.showFrame(frame(), ++sequence, 0);
    window.cameraView()->grab();
    QCoreApplication::processEvents();
  }
}

TEST_F(ScreenshotRunTest, DemoWaitsForTheAnalysis) {
  for (const bool succeeded : {true, false}) {
    MainWindow window;
    window.setSavesSettingsOnClose(false);
    const QString file =
        dir_.filePath(succeeded ? QStringLiteral("ok.png") : QStringLiteral("failed.png"));
    ScreenshotRun run(&window, file, 2, 30);
    run.setDemo(true);
    QSignalSpy demo(&run, &ScreenshotRun::demoRequested);
    QSignalSpy finished(&run, &ScreenshotRun::finished);
    run.start();
    window.show();
    quint64 sequence = 0;
    showFrames(window, sequence, 2);
    ASSERT_EQ(demo.count(), 1);
    showFrames(window, sequence, 5);  // no analysis yet: no picture
    EXPECT_EQ(finished.count(), 0);
    EXPECT_EQ(demo.count(), 1);
    run.analysisShown(succeeded);
    showFrames(window, sequence, 2);
    EXPECT_EQ(finished.count(), 0);
    showFrames(window, sequence, 2);
    ASSERT_EQ(finished.count(), 1);
    EXPECT_EQ(finished.at(0).at(0).toInt(), succeeded ? 0 : 1);
    EXPECT_TRUE(QFile::exists(file));
  }
}

TEST_F(ScreenshotRunTest, TimesOutWithoutFrames) {
  MainWindow window;
  ScreenshotRun run(&window, dir_.filePath(QStringLiteral("never.png")), 3, 1);
  QSignalSpy finished(&run, &ScreenshotRun::finished);
  run.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return finished.count() == 1; }, 20000));
  EXPECT_EQ(finished.at(0).at(0).toInt(), 1);
  EXPECT_FALSE(QFile::exists(dir_.filePath(QStringLiteral("never.png"))));
}

TEST_F(ScreenshotRunTest, ACameraFailureEndsTheRun) {
  MainWindow window;
  ScreenshotRun run(&window, dir_.filePath(QStringLiteral("x.png")), 3, 30);
  QSignalSpy finished(&run, &ScreenshotRun::finished);
  run.start();
  run.sourceFailed(QStringLiteral("stream lost"));
  run.sourceFailed(QStringLiteral("twice"));  // reported once only
  ASSERT_EQ(finished.count(), 1);
  EXPECT_EQ(finished.at(0).at(0).toInt(), 1);
}

TEST_F(ScreenshotRunTest, CheckTarget) {
  EXPECT_TRUE(ScreenshotRun::checkTarget(dir_.filePath(QStringLiteral("ok.png"))).isEmpty());
  EXPECT_TRUE(ScreenshotRun::checkTarget(dir_.filePath(QStringLiteral("OK.PNG"))).isEmpty());
  EXPECT_FALSE(ScreenshotRun::checkTarget(dir_.filePath(QStringLiteral("no/ok.png"))).isEmpty());
  EXPECT_FALSE(ScreenshotRun::checkTarget(dir_.filePath(QStringLiteral("bad.xyz"))).isEmpty());
  EXPECT_FALSE(ScreenshotRun::checkTarget(dir_.filePath(QStringLiteral("noext"))).isEmpty());
  QDir(dir_.path()).mkdir(QStringLiteral("folder.png"));
  EXPECT_FALSE(ScreenshotRun::checkTarget(dir_.filePath(QStringLiteral("folder.png"))).isEmpty());
}

}  // namespace
