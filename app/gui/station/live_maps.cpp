#include "station/live_maps.h"

#include "vigil/classify/region_analysis.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QMutexLocker>

#include <exception>

namespace vigil::gui {

LiveMapsWorker::LiveMapsWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<vigil::gui::LiveMap>();
}

void LiveMapsWorker::submit(const CapturedSet& set, quint64 serial) {
  QMutexLocker lock(&mutex_);
  if (roi_.isEmpty()) return;
  if (pending_) dropped_.fetch_add(1);
  pending_ = set;
  pendingSerial_ = serial;
  if (scheduled_) return;
  scheduled_ = true;
  QMetaObject::invokeMethod(this, &LiveMapsWorker::process, Qt::QueuedConnection);
}

void LiveMapsWorker::setRoi(const QRect& roi) {
  QMutexLocker lock(&mutex_);
  roi_ = roi;
  if (roi.isEmpty()) pending_.reset();
}

void LiveMapsWorker::acknowledge() {
  int expected = inFlight_.load();
  while (expected > 0 && !inFlight_.compare_exchange_weak(expected, expected - 1)) {
  }
}

void LiveMapsWorker::process() {
  CapturedSet set;
  quint64 serial = 0;
  QRect roi;
  {
    QMutexLocker lock(&mutex_);
    scheduled_ = false;
    if (!pending_ || roi_.isEmpty()) return;
    set = std::move(*pending_);
    pending_.reset();
    serial = pendingSerial_;
    roi = roi_;
  }
  if (inFlight_.load() >= kMaxMapsInFlight) {
    dropped_.fetch_add(1);
    return;
  }
  LiveMap live;
  live.serial = serial;
  live.frameSize = QSize(set.ambient.cols, set.ambient.rows);
  try {
    QElapsedTimer timer;
    timer.start();
    const cv::Rect frame(0, 0, set.ambient.cols, set.ambient.rows);
    const cv::Rect r = cv::Rect(roi.x(), roi.y(), roi.width(), roi.height()) & frame;
    if (r.width < 1 || r.height < 1) return;
    // The same solve as Illuminate & analyse (one region analysis), without the verdict.
    RegionAnalysisOptions options = set.analysisOptions();
    options.decide = false;
    live.map = analyseRegion(set.lightCapture(options.geometry), r, options).regionNormals();
    live.roi = QRect(r.x, r.y, r.width, r.height);
    live.solveMs = timer.nsecsElapsed() / 1e6;
  } catch (const std::exception& e) {
    const QString message = QString::fromStdString(e.what());
    if (message != lastError_) {
      lastError_ = message;
      emit failed(message);
    }
    return;
  }
  lastError_.clear();
  ++inFlight_;
  emit mapReady(live);
}

}  // namespace vigil::gui
