#include "station/live_station.h"

#include "zones_file.h"

#include <QMetaObject>

namespace vigil::gui {

LiveStation::LiveStation(const hw::StationConfig& station, QObject* parent)
    : LiveStation(station, hw::RigDevices{}, parent) {}

LiveStation::LiveStation(const hw::StationConfig& station, const hw::RigDevices& devices, QObject* parent)
    : QObject(parent),
      worker_(std::make_unique<CaptureWorker>(station, devices)),
      maps_(std::make_unique<LiveMapsWorker>()),
      zones_(std::make_unique<ZoneWatch>()),
      studies_(std::make_unique<FrameStudies>()),
      previews_(std::make_unique<CameraPreviews>(worker_->station(), devices)) {
  qRegisterMetaType<vigil::widgets::StationInfo>();
  qRegisterMetaType<vigil::gui::CapturedSet>();
  qRegisterMetaType<vigil::hw::CameraHealth>();
  setZonesFiles(station);
  thread_.setObjectName(QStringLiteral("vigil-capture"));
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::started, worker_.get(), &CaptureWorker::open);
  mapsThread_.setObjectName(QStringLiteral("vigil-maps"));
  maps_->moveToThread(&mapsThread_);
  LiveMapsWorker* maps = maps_.get();
  // Direct: runs in the capture thread; submit() only stores the set and wakes the maps
  // thread.
  connect(
      worker_.get(), &CaptureWorker::liveSetReady, maps,
      [maps](const CapturedSet& set, quint64 serial) { maps->submit(set, serial); },
      Qt::DirectConnection);
  // The same for the scene's frames and zones: stored under a mutex, processed in the zone
  // watch's and the studies' threads.
  zonesThread_.setObjectName(QStringLiteral("vigil-zones"));
  zones_->moveToThread(&zonesThread_);
  studiesThread_.setObjectName(QStringLiteral("vigil-studies"));
  studies_->moveToThread(&studiesThread_);
  ZoneWatch* watch = zones_.get();
  FrameStudies* studies = studies_.get();
  connect(
      worker_.get(), &CaptureWorker::sceneFrame, watch,
      [watch, studies](const cv::Mat& frame, double seconds) {
        watch->submit(frame, seconds);
        studies->setFrame(frame);
      },
      Qt::DirectConnection);
  // A camera (re)opened: the studies forget the frames of the one before, and the previews
  // skip it.
  previewsThread_.setObjectName(QStringLiteral("vigil-previews"));
  previews_->moveToThread(&previewsThread_);
  CameraPreviews* previews = previews_.get();
  connect(
      worker_.get(), &CaptureWorker::opened, studies,
      [studies, previews](const widgets::StationInfo& info) {
        studies->forgetFrame();
        previews->setLiveCamera(info.cameraIndex);
      },
      Qt::DirectConnection);
  connect(
      worker_.get(), &CaptureWorker::zonesFound, watch,
      [this, watch](const zones::CameraZones& z) {
        // A technician's saved zones for this camera replace the source's own.
        ZonesLocation where = defaultZonesLocation(QString::fromStdString(z.camera));
        {
          QMutexLocker lock(&zonesFilesMutex_);
          const auto found = zonesFiles_.find(z.camera);
          if (found != zonesFiles_.end()) where = found->second;
        }
        const LiveZones chosen = chooseLiveZones(z, where);
        watch->setZones(chosen.zones);
        if (!chosen.problem.isEmpty()) qWarning("vigil: %s", qPrintable(chosen.problem));
        emit zonesChosen(QString::fromStdString(z.camera), chosen.summary, chosen.problem);
      },
      Qt::DirectConnection);
}

LiveStation::~LiveStation() { stop(); }

void LiveStation::start() {
  if (!mapsThread_.isRunning() && maps_) mapsThread_.start();
  if (!zonesThread_.isRunning() && zones_) zonesThread_.start();
  // The VPs and clusters are background work: they yield the CPU to the GUI and the camera.
  if (!studiesThread_.isRunning() && studies_) studiesThread_.start(QThread::IdlePriority);
  if (!thread_.isRunning() && worker_) thread_.start();
  if (!previewsThread_.isRunning() && previews_) {
    previewsThread_.start(QThread::IdlePriority);
    QMetaObject::invokeMethod(previews_.get(), &CameraPreviews::start, Qt::QueuedConnection);
  }
}

void LiveStation::stop() {
  if (thread_.isRunning()) {
    thread_.requestInterruption();
    thread_.quit();
    thread_.wait();
  }
  if (mapsThread_.isRunning()) {
    maps_->setRoi(QRect());
    mapsThread_.quit();
    mapsThread_.wait();
  }
  if (previewsThread_.isRunning()) {
    // Its timer is stopped in its own thread before that thread ends.
    QMetaObject::invokeMethod(previews_.get(), &CameraPreviews::stop, Qt::BlockingQueuedConnection);
  }
  for (QThread* thread : {&zonesThread_, &studiesThread_, &previewsThread_}) {
    if (!thread->isRunning()) continue;
    thread->quit();
    thread->wait();
  }
  // The worker's thread has finished: calling it directly from here is safe.
  if (worker_) worker_->switchAllOff();
}

void LiveStation::acknowledgeFrame() {
  if (worker_) worker_->acknowledgeFrame();
}

void LiveStation::setLight(int light, bool on) {
  QMetaObject::invokeMethod(worker_.get(), "setLight", Qt::QueuedConnection, Q_ARG(int, light),
                            Q_ARG(bool, on));
}

void LiveStation::reloadZones() {
  QMetaObject::invokeMethod(worker_.get(), &CaptureWorker::announceZones, Qt::QueuedConnection);
}

void LiveStation::setZonesFiles(const hw::StationConfig& station) {
  std::map<std::string, ZonesLocation> files;
  for (const hw::CameraConfig& c : station.cameras) files[c.name] = zonesLocation(station, c);
  QMutexLocker lock(&zonesFilesMutex_);
  zonesFiles_ = std::move(files);
}

void LiveStation::switchCamera(int index) {
  if (!lockReason_.isEmpty()) {
    emit switchRefused(lockReason_);
    return;
  }
  CaptureWorker* worker = worker_.get();
  QMetaObject::invokeMethod(worker, [worker, index] { worker->switchCamera(index); }, Qt::QueuedConnection);
}

void LiveStation::allOff() {
  QMetaObject::invokeMethod(worker_.get(), &CaptureWorker::allOff, Qt::QueuedConnection);
}

}  // namespace vigil::gui

namespace vigil::gui {

void LiveStation::setLiveRegion(const QRect& roi) {
  maps_->setRoi(roi);
  const bool live = !roi.isEmpty();
  if (live == live_) return;
  live_ = live;
  const int settle = liveSettleMs_;
  CaptureWorker* worker = worker_.get();
  QMetaObject::invokeMethod(
      worker, [worker, live, settle] { worker->setLiveCycling(live, settle); },
      Qt::QueuedConnection);
}

void LiveStation::setLiveSettleMs(int ms) {
  liveSettleMs_ = ms;
  if (!live_) return;
  CaptureWorker* worker = worker_.get();
  QMetaObject::invokeMethod(
      worker, [worker, ms] { worker->setLiveCycling(true, ms); }, Qt::QueuedConnection);
}

void LiveStation::acknowledgeMap() {
  if (maps_) maps_->acknowledge();
}

}  // namespace vigil::gui
