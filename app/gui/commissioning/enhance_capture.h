#pragma once
// The VP check's enhanced picture (thesis §4-1): takes `frames` live frames `intervalMs`
// apart (the mount's small shakes give sub-pixel shifts), then fuses them off the GUI thread
// with the engine's multi-frame enhancement (enhance/multi_frame.h) to 1280 px wide (the
// smallest integer scale, 1..4, that reaches it: 640×480 → 1280×960). Reports progress and
// can be cancelled at any time. It fails with a reason when the camera stops (no frame for
// `intervalMs` + `stallMs`), when the frames change size, or when the engine refuses them.

#include "vigil/core/progress.h"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QImage>
#include <QObject>
#include <QTimer>

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

namespace vigil::gui {

class EnhanceCapture : public QObject {
  Q_OBJECT

 public:
  static constexpr int kFrames = 6;
  static constexpr int kIntervalMs = 2000;
  static constexpr int kTargetWidth = 1280;

  explicit EnhanceCapture(QObject* parent = nullptr);
  ~EnhanceCapture() override;

  // Shorter timings for tests; the technician's button uses the defaults.
  void setTiming(int intervalMs, int stallMs);
  bool running() const { return capturing_ || watcher_.isRunning(); }
  int taken() const { return static_cast<int>(frames_.size()); }

 public slots:
  void start();
  // During the capture at once; during the fusion as soon as the engine stops (cancelled()).
  void cancel();
  // Every live frame; kept only while capturing, one per interval.
  void offerFrame(const QImage& frame);

 signals:
  // fraction in [0, 1] of the whole job and what is being done, for a person.
  void progressed(double fraction, const QString& step);
  void finished(const cv::Mat& bgr);
  void failed(const QString& reason);
  void cancelled();

 private:
  class Listener;
  void fail(const QString& reason);
  void stalled();
  void enhance();
  void enhanced();

  int intervalMs_ = kIntervalMs, stallMs_ = 3000;
  bool capturing_ = false;
  std::vector<cv::Mat> frames_;
  QElapsedTimer sinceLast_;
  QTimer watchdog_;
  std::shared_ptr<Listener> listener_;
  QFutureWatcher<cv::Mat> watcher_;
};

}  // namespace vigil::gui
