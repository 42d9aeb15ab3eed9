#pragma once
// Owns the capture thread and its worker, the live-maps thread and its worker, the zone
// watch's thread and the frame studies' thread (VPs, clusters): start() opens the station
// in the capture worker, stop() ends the grab loop, joins every thread and switches every
// light off. The GUI talks to the workers only through the
// queued connections set up here; the capture worker hands its light-cycle sets to the
// maps worker directly (thread-safe submit), never through the GUI thread.

#include "station/camera_previews.h"
#include "station/capture_worker.h"
#include "station/frame_studies.h"
#include "station/live_maps.h"
#include "station/zone_watch.h"

#include "zones_file.h"

#include <QMutex>
#include <QObject>
#include <QThread>

#include <map>
#include <memory>
#include <string>

namespace vigil::gui {

class LiveStation : public QObject {
  Q_OBJECT

 public:
  // The station's cameras, from its configuration; the first is live at start.
  explicit LiveStation(const hw::StationConfig& station, QObject* parent = nullptr);
  // With the rigs' devices (tests: a stepped simulated clock, a fake USB transport).
  LiveStation(const hw::StationConfig& station, const hw::RigDevices& devices, QObject* parent = nullptr);
  // The built-in simulated station's camera count.
  static constexpr int kCameras = 3;
  ~LiveStation() override;  // stop()

  // The worker, to connect its signals (they arrive queued in the receiver's thread).
  CaptureWorker* worker() const { return worker_.get(); }
  LiveMapsWorker* mapsWorker() const { return maps_.get(); }
  ZoneWatch* zoneWatch() const { return zones_.get(); }
  FrameStudies* frameStudies() const { return studies_.get(); }
  CameraPreviews* previews() const { return previews_.get(); }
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
  // The live camera's zones announced again (queued to the worker): a zones file saved
  // meanwhile is applied (chooseLiveZones).
  void reloadZones();
  // Thread-safe. Where each camera of `station` keeps its zones from now on (the file its
  // entry names, else the default file: zonesLocation); applied at the next announcement
  // (reloadZones, a camera switch).
  void setZonesFiles(const hw::StationConfig& station);
  // Makes camera `index` live (queued to the worker), unless the camera is locked: then
  // switchRefused() says why.
  void switchCamera(int index);
  // While locked (the commissioning window edits this camera's zones and VPs), the live
  // camera stays.
  void lockCamera(const QString& reason) { lockReason_ = reason; }
  void unlockCamera() { lockReason_.clear(); }

 signals:
  void switchRefused(const QString& reason);
  // The zones the live camera's alarms watch: `summary` for the station panel, `problem`
  // (empty: none) when its zones file cannot be used (the watch then runs without it).
  void zonesChosen(const QString& camera, const QString& summary, const QString& problem);

 public slots:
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
  QThread previewsThread_;
  std::unique_ptr<CaptureWorker> worker_;
  std::unique_ptr<LiveMapsWorker> maps_;
  std::unique_ptr<ZoneWatch> zones_;
  std::unique_ptr<FrameStudies> studies_;
  std::unique_ptr<CameraPreviews> previews_;
  int liveSettleMs_ = 0;
  bool live_ = false;
  QString lockReason_;
  QMutex zonesFilesMutex_;
  std::map<std::string, ZonesLocation> zonesFiles_;  // by camera name
};

}  // namespace vigil::gui
