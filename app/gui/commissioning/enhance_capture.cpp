#include "enhance_capture.h"

#include "still_picture.h"

#include "vigil/core/error.h"
#include "vigil/enhance/multi_frame.h"

#include <QException>
#include <QLocale>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace vigil::gui {

// Forwards the engine's progress to the GUI thread (queued) and carries the cancel flag.
class EnhanceCapture::Listener : public CancellableProgress {
 public:
  explicit Listener(EnhanceCapture* owner) : owner_(owner) {}
  void report(double fraction, const std::string& step) override {
    (void)step;
    // The capture is the first half of the bar, the fusion the second.
    // Dropped once the run is over or cancelled (the owner checks its own listener).
    QMetaObject::invokeMethod(owner_, [o = owner_, fraction] {
      if (o->listener_ && !o->listener_->cancelled())
        emit o->progressed(0.5 + 0.5 * fraction, EnhanceCapture::tr("Enhancing the frames…"));
    }, Qt::QueuedConnection);
  }

 private:
  EnhanceCapture* owner_;
};

EnhanceCapture::EnhanceCapture(QObject* parent) : QObject(parent) {
  watchdog_.setSingleShot(true);
  connect(&watchdog_, &QTimer::timeout, this, &EnhanceCapture::stalled);
  connect(&watcher_, &QFutureWatcher<cv::Mat>::finished, this, &EnhanceCapture::enhanced);
}

EnhanceCapture::~EnhanceCapture() {
  if (listener_) listener_->cancel();
  try {
    watcher_.waitForFinished();  // rethrows what the fusion threw (Qt 6): nobody listens now
  } catch (...) {
  }
}

void EnhanceCapture::setTiming(int intervalMs, int stallMs) {
  intervalMs_ = std::max(0, intervalMs);
  stallMs_ = std::max(1, stallMs);
}

void EnhanceCapture::start() {
  if (running()) return;
  frames_.clear();
  capturing_ = true;
  sinceLast_.invalidate();
  watchdog_.start(intervalMs_ + stallMs_);
  emit progressed(0.0, tr("Taking frame 1 of %1…").arg(kFrames));
}

void EnhanceCapture::cancel() {
  if (capturing_) {
    capturing_ = false;
    watchdog_.stop();
    frames_.clear();
    emit cancelled();
  } else if (listener_ && !listener_->cancelled()) {
    listener_->cancel();  // the fusion stops at its next check; cancelled() once it has
  }
}

void EnhanceCapture::offerFrame(const QImage& frame) {
  if (!capturing_ || frame.isNull()) return;
  if (sinceLast_.isValid() && sinceLast_.elapsed() < intervalMs_) return;
  cv::Mat bgr = bgrCopy(frame);
  if (!frames_.empty() && bgr.size() != frames_.front().size()) {
    fail(tr("The camera's frame size changed from %1×%2 to %3×%4 during the capture")
             .arg(frames_.front().cols).arg(frames_.front().rows).arg(bgr.cols).arg(bgr.rows));
    return;
  }
  frames_.push_back(std::move(bgr));
  sinceLast_.start();
  if (taken() < kFrames) {
    watchdog_.start(intervalMs_ + stallMs_);
    emit progressed(0.5 * taken() / kFrames, tr("Frame %1 of %2 taken, next in %3 s…")
                                                 .arg(taken()).arg(kFrames)
                                                 .arg(QLocale().toString(intervalMs_ / 1000.0, 'f', 1)));
    return;
  }
  capturing_ = false;
  watchdog_.stop();
  enhance();
}

void EnhanceCapture::stalled() {
  if (!capturing_) return;
  fail(tr("The camera stopped: no frame for %1 s (%2 of %3 frames taken)")
           .arg(QLocale().toString((intervalMs_ + stallMs_) / 1000.0, 'f', 1))
           .arg(taken())
           .arg(kFrames));
}

void EnhanceCapture::fail(const QString& reason) {
  capturing_ = false;
  watchdog_.stop();
  frames_.clear();
  emit failed(reason);
}

void EnhanceCapture::enhance() {
  EnhanceOptions options;
  const int width = frames_.front().cols;
  options.scale = std::clamp((kTargetWidth + width - 1) / width, 1, 4);
  listener_ = std::make_shared<Listener>(this);
  std::vector<cv::Mat> frames = std::move(frames_);
  frames_.clear();
  watcher_.setFuture(QtConcurrent::run([frames = std::move(frames), options, listener = listener_] {
    return enhanceFrames(frames, options, *listener).image;
  }));
  emit progressed(0.5, tr("Enhancing the frames…"));  // running() is true from here on
}

void EnhanceCapture::enhanced() {
  const bool dropped = listener_ && listener_->cancelled();
  listener_.reset();
  try {
    try {
      const cv::Mat image = watcher_.result();
      if (dropped) emit cancelled();
      else emit finished(image);
    } catch (const QUnhandledException& e) {  // QtConcurrent wraps what is not a QException
      if (e.exception()) std::rethrow_exception(e.exception());
      throw;
    }
  } catch (const Cancelled&) {
    emit cancelled();
  } catch (const std::exception& e) {
    if (dropped) emit cancelled();
    else emit failed(tr("The enhancement failed: %1").arg(QString::fromStdString(e.what())));
  }
}
}  // namespace vigil::gui
