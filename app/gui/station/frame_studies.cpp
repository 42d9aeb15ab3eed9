#include "station/frame_studies.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QMutexLocker>

#include <exception>

namespace vigil::gui {

FrameStudies::FrameStudies(QObject* parent) : QObject(parent) {
  qRegisterMetaType<vigil::VpResult>();
  qRegisterMetaType<vigil::segment::FcmResult>();
}

void FrameStudies::setFrame(const cv::Mat& frame) {
  QMutexLocker lock(&mutex_);
  frame_ = frame;
}

void FrameStudies::forgetFrame() {
  QMutexLocker lock(&mutex_);
  frame_ = cv::Mat();
  ++generation_;
}

bool FrameStudies::sameGeneration(int generation) {
  QMutexLocker lock(&mutex_);
  return generation == generation_;
}

bool FrameStudies::hasFrame() {
  QMutexLocker lock(&mutex_);
  return !frame_.empty();
}

cv::Mat FrameStudies::newestFrame(int* generation) {
  QMutexLocker lock(&mutex_);
  if (generation) *generation = generation_;
  return frame_;
}

void FrameStudies::requestVanishingPoints() {
  if (vpQueued_.exchange(true)) return;
  QMetaObject::invokeMethod(this, &FrameStudies::findVanishingPoints, Qt::QueuedConnection);
}

void FrameStudies::requestClusters() {
  if (clustersQueued_.exchange(true)) return;
  QMetaObject::invokeMethod(this, &FrameStudies::findClusters, Qt::QueuedConnection);
}

void FrameStudies::findVanishingPoints() {
  vpQueued_.store(false);
  int generation = 0;
  const cv::Mat frame = newestFrame(&generation);
  if (frame.empty()) {
    emit failed(tr("no camera picture yet for the vanishing points"));
    return;
  }
  try {
    QElapsedTimer timer;
    timer.start();
    const VpResult result = detectVanishingPoints(frame);
    if (!sameGeneration(generation)) return;  // another camera is live now
    emit vanishingPointsFound(result, timer.nsecsElapsed() / 1e6);
  } catch (const std::exception& e) {
    emit failed(tr("vanishing points: %1").arg(QString::fromStdString(e.what())));
  }
}

void FrameStudies::findClusters() {
  clustersQueued_.store(false);
  int generation = 0;
  const cv::Mat frame = newestFrame(&generation);
  if (frame.empty()) {
    emit failed(tr("no camera picture yet for the colour clusters"));
    return;
  }
  try {
    QElapsedTimer timer;
    timer.start();
    segment::FcmOptions options;
    options.clusters = kClusters;
    const segment::FcmResult result = segment::fuzzyCMeans(frame, options);
    if (!sameGeneration(generation)) return;  // another camera is live now
    emit clustersFound(result, timer.nsecsElapsed() / 1e6);
  } catch (const std::exception& e) {
    emit failed(tr("colour clusters: %1").arg(QString::fromStdString(e.what())));
  }
}

}  // namespace vigil::gui
