#include "screenshot_run.h"

#include "window/main_window.h"
#include "vigil/widgets/camera/camera_view.h"

#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QImageWriter>
#include <QScreen>

#include <algorithm>
#include <cstdio>

namespace vigil::gui {

ScreenshotRun::ScreenshotRun(MainWindow* window, QString path, int framesWanted, int timeoutSeconds,
                             QObject* parent)
    : QObject(parent),
      window_(window),
      path_(std::move(path)),
      framesWanted_(framesWanted),
      timeoutSeconds_(timeoutSeconds) {
  timeout_.setSingleShot(true);
  timeout_.setInterval(timeoutSeconds_ * 1000);
  connect(&timeout_, &QTimer::timeout, this, &ScreenshotRun::timedOut);
  connect(window_->cameraView(), &widgets::CameraView::frameShown, this,
          &ScreenshotRun::frameShown);
}

QString ScreenshotRun::checkTarget(const QString& path) {
  const QFileInfo file(path);
  const QString shown = QDir::toNativeSeparators(path);
  const QByteArray suffix = file.suffix().toLower().toLatin1();
  if (suffix.isEmpty() || !QImageWriter::supportedImageFormats().contains(suffix))
    return tr("cannot save the screenshot as %1: the name must end in .png").arg(shown);
  const QFileInfo folder(file.absolutePath());
  if (!folder.isDir())
    return tr("cannot save the screenshot to %1: folder %2 does not exist")
        .arg(shown, QDir::toNativeSeparators(folder.filePath()));
  if (file.exists() && (file.isDir() || !file.isWritable()))
    return tr("cannot save the screenshot to %1: the file cannot be overwritten").arg(shown);
  if (!file.exists() && !folder.isWritable())
    return tr("cannot save the screenshot to %1: folder %2 is not writable")
        .arg(shown, QDir::toNativeSeparators(folder.filePath()));
  return {};
}

void ScreenshotRun::start() {
  // The whole screen (the picture shows the layout an operator gets maximised), and never
  // narrower than kMinimumWidth.
  QSize size = window_->size();
  if (const QScreen* screen = window_->screen()) size = size.expandedTo(screen->availableGeometry().size());
  if (size.width() < kMinimumWidth) size = QSize(kMinimumWidth, qMax(size.height(), kMinimumWidth * 5 / 8));
  window_->resize(size);
  timeout_.start();
}

void ScreenshotRun::frameShown(quint64 count) {
  if (done_) return;
  timeout_.start();  // the time-out counts from the last frame
  if (count < static_cast<quint64>(framesWanted_)) return;
  const bool lit = analysisDone_ && isLitFrame();  // every frame counts towards the brightest
  if (!demo_) {
    save();
  } else if (!demoStarted_) {
    demoStarted_ = true;
    emit demoRequested();
  } else if (analysisDone_ && (!waitIncident_ || incidentDone_ || !analysisOk_) &&
             ++framesAfterAnalysis_ >= kFramesAfterAnalysis &&
             (window_->liveRegion().isEmpty() ||
              (window_->liveMapsShown() >= kLiveMapsWanted && lit) ||
              framesAfterAnalysis_ >= kMaxFramesForLiveMaps)) {
    // A few frames after the result (a frame queued before it may arrive first), with the
    // docks' pending layouts done.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    save();
  }
}

double ScreenshotRun::shownBrightness() const {
  const QImage image = window_->cameraView()->image();
  if (image.isNull()) return 0.0;
  constexpr int kSamples = 48;  // a grid of kSamples² pixels: enough to tell lit from dark
  double sum = 0.0;
  for (int j = 0; j < kSamples; ++j)
    for (int i = 0; i < kSamples; ++i)
      sum += qGray(image.pixel(i * (image.width() - 1) / (kSamples - 1), j * (image.height() - 1) / (kSamples - 1)));
  return sum / (kSamples * kSamples);
}

bool ScreenshotRun::isLitFrame() {
  const double brightness = shownBrightness();
  brightest_ = std::max(brightest_, brightness);
  return brightness >= kLitShare * brightest_;
}

void ScreenshotRun::analysisShown(bool succeeded) {
  if (!demoStarted_ || analysisDone_) return;
  analysisDone_ = true;
  analysisOk_ = succeeded;
}

void ScreenshotRun::incidentDone(bool stored) {
  if (!waitIncident_ || incidentDone_) return;
  incidentDone_ = true;
  incidentOk_ = stored;
}

void ScreenshotRun::timedOut() {
  finish(1, tr("no camera frame for %n second(s): screenshot not saved", nullptr, timeoutSeconds_));
}

void ScreenshotRun::sourceFailed(const QString& message) {
  finish(1, tr("the camera failed (%1): screenshot not saved").arg(message));
}

void ScreenshotRun::save() {
  QString error;
  if (!window_->saveScreenshot(path_, &error)) {
    finish(2, error);
    return;
  }
  if (demo_ && !analysisOk_) {
    finish(1, tr("the analysis failed (see the screenshot)"));
    return;
  }
  if (waitIncident_ && !incidentOk_) {
    finish(1, tr("the incident was not stored in the log (see the screenshot)"));
    return;
  }
  finish(0, {});
}

void ScreenshotRun::finish(int exitCode, const QString& error) {
  if (done_) return;
  done_ = true;
  timeout_.stop();
  if (!error.isEmpty()) {
    std::fprintf(stderr, "vigil: %s\n", error.toLocal8Bit().constData());
    std::fflush(stderr);
  }
  emit finished(exitCode);
}

}  // namespace vigil::gui
