#pragma once
// Owns the capture thread and its worker, the live-maps thread and its worker, the zone
// watch's thread and the frame studies' thread (VPs, clusters): start() opens the station
// in the capture worker, stop() ends the grab loop, joins every thread and switches every
// light off. The GUI talks to the workers only through the
// queued connections set up here; the capture worker hands its light-cycle sets to the
// maps worker directly (thread-safe submit), never through the GUI thread.

#include "capture_worker.h"
#include "frame_studies.h"
#include "live_maps.h"
#include "zone_watch.h"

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
  LiveMapsWorker* mapsWorker() const { return maps_.get(); }
  ZoneWatch* zoneWatch() const { return zones_.get(); }
  FrameStudies* frameStudies() const { return studies_.get(); }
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
  // Live normals inside `roi` (image pixels); an empty roi stops the light cycle.
  void setLiveRegion(const QRect& roi);
  // The settle time of the live light cycle (ms), from the next cycle on.
  void setLiveSettleMs(int ms);
  // The GUI has shown a map from mapsWorker()->mapReady (thread-safe).
  void acknowledgeMap();

 private:
  QThread thread_;
  QThread mapsThread_;
  QThread zonesThread_;
  QThread studiesThread_;
  std::unique_ptr<CaptureWorker> worker_;
  std::unique_ptr<LiveMapsWorker> maps_;
  std::unique_ptr<ZoneWatch> zones_;
  std::unique_ptr<FrameStudies> studies_;
  int liveSettleMs_ = 0;
  bool live_ = false;
};

}  // namespace vigil::gui
