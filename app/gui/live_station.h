#pragma once
// Owns the capture thread and its worker: start() opens the station in the worker, stop()
// ends the grab loop, joins the thread and switches every light off. The GUI talks to the
// worker only through the queued connections set up here.

#include "capture_worker.h"

#include <QObject>
#include <QThread>

#include <memory>

namespace vigil::gui {

class LiveStation : public QObject {
  Q_OBJECT

 public:
  explicit LiveStation(const hw::SimStationOptions& options, QObject* parent = nullptr);
  ~LiveStation() override;  // stop()

  // The worker, to connect its signals (they arrive queued in the receiver's thread).
  CaptureWorker* worker() const { return worker_.get(); }
  bool isRunning() const { return thread_.isRunning(); }

 public slots:
  void start();
  // Idempotent. Returns when the thread has ended and the lights are off.
  void stop();
  // The GUI has shown a frame from worker()->frameReady (thread-safe).
  void acknowledgeFrame();
  // Queued to the worker.
  void setLight(int light, bool on);
  void allOff();

 private:
  QThread thread_;
  std::unique_ptr<CaptureWorker> worker_;
};

}  // namespace vigil::gui
