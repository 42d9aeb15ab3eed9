#include "live_maps.h"

#include "vigil/photometric/photometric_stereo.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QMutexLocker>

#include <algorithm>
#include <cmath>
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
    // Solve a crop around the region (a margin for the engine's edge-preserving smoothing),
    // with the full frame's pinhole for the near lights. The crop reaches the principal
    // point's row and column: the engine reads a negative principal point as "the crop's
    // centre".
    const double cx = (frame.width - 1) / 2.0, cy = (frame.height - 1) / 2.0;
    constexpr int kMargin = 6;
    cv::Rect crop(r.x - kMargin, r.y - kMargin, r.width + 2 * kMargin, r.height + 2 * kMargin);
    crop &= frame;
    const int x0 = std::min(crop.x, static_cast<int>(std::floor(cx)));
    const int y0 = std::min(crop.y, static_cast<int>(std::floor(cy)));
    crop = cv::Rect(x0, y0, crop.x + crop.width - x0, crop.y + crop.height - y0);
    PhotometricOptions options = PhotometricOptions::policy();
    options.focalPx = set.focalPx > 0 ? set.focalPx : frame.width;
    options.nearDistance = set.nearDistance;
    options.principalX = cx - crop.x;
    options.principalY = cy - crop.y;
    const PhotometricStereo solver(set.lights, options);
    std::vector<cv::Mat> lit;
    for (const cv::Mat& m : set.lit) lit.push_back(m(crop));
    const NormalMap solved = solver.solveImages(lit, set.ambient(crop));
    const cv::Rect inCrop(r.x - crop.x, r.y - crop.y, r.width, r.height);
    auto cut = [&inCrop](const cv::Mat& m) { return m.empty() ? cv::Mat() : m(inCrop).clone(); };
    live.map.nx = cut(solved.nx);
    live.map.ny = cut(solved.ny);
    live.map.nz = cut(solved.nz);
    live.map.albedo = cut(solved.albedo);
    live.map.mask = cut(solved.mask);
    live.map.completed = cut(solved.completed);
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
