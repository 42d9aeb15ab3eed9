#pragma once
// The camera picture's structure, for the overlays: vanishing points with their support
// lines and the horizon (engine/vp) and the fuzzy C-means colour clusters (engine/segment),
// computed in their own thread on the newest frame the capture worker gave (thread-safe
// setFrame). Requests are coalesced: asking again while a detection waits does not queue a
// second one.

#include "vigil/segment/fuzzy_cmeans.h"
#include "vigil/vp/vp_detector.h"

#include <QMetaType>
#include <QMutex>
#include <QObject>
#include <QString>

#include <atomic>

namespace vigil::gui {

class FrameStudies : public QObject {
  Q_OBJECT

 public:
  static constexpr int kClusters = 6;  // as `vigil-cli zones init`

  explicit FrameStudies(QObject* parent = nullptr);

  // Thread-safe: the newest frame (8-bit BGR or grey; shared, not copied).
  void setFrame(const cv::Mat& frame);
  // Another camera went live: its predecessor's frame is dropped, and a study still running
  // on it reports nothing (thread-safe).
  void forgetFrame();
  bool hasFrame();
  // Thread-safe: run a detection on the newest frame soon (in the studies' thread).
  void requestVanishingPoints();
  void requestClusters();

 signals:
  void vanishingPointsFound(const vigil::VpResult& result, double ms);
  void clustersFound(const vigil::segment::FcmResult& result, double ms);
  // No frame yet, or the engine refused it.
  void failed(const QString& message);

 private:
  void findVanishingPoints();
  void findClusters();
  // The newest frame and the camera generation it belongs to.
  cv::Mat newestFrame(int* generation = nullptr);

  QMutex mutex_;
  cv::Mat frame_;
  int generation_ = 0;  // under mutex_; one more per forgetFrame()
  bool sameGeneration(int generation);
  std::atomic<bool> vpQueued_{false};
  std::atomic<bool> clustersQueued_{false};
};

}  // namespace vigil::gui

Q_DECLARE_METATYPE(vigil::VpResult)
Q_DECLARE_METATYPE(vigil::segment::FcmResult)
