#include "commissioning_route.h"

#include "station/capture_worker.h"
#include "analysis/incident_recorder.h"
#include "station_document.h"
#include "commissioning_window.h"
#include "station/live_station.h"
#include "session_controller.h"

namespace vigil::gui {

CommissioningRoute::CommissioningRoute(SessionController& session, LiveStation& station, StationDocument& document,
                                       IncidentRecorder& recorder, QObject* parent)
    : QObject(parent), station_(station), document_(document) {
  connect(station.worker(), &CaptureWorker::opened, this, [this](const widgets::StationInfo& info) {
    camera_ = info.sourceName;
    cameraIndex_ = info.cameraIndex;
  });
  // Every saved change: who, what, old -> new into the audit trail (a refusal keeps the
  // change for the next save), and the live station uses the new configuration.
  document_.setAuditSink([&recorder](const std::string& what, const std::string& before, const std::string& after) {
    recorder.recordStationChange(what, before, after);
  });
  // A zones file recorded in the station (the commissioning's first save of a camera's
  // zones) is where the live watch reads that camera's zones from now on.
  connect(&document_, &StationDocument::zonesFileRecorded, this,
          [this] { station_.setZonesFiles(document_.savedConfig()); });
  connect(&document_, &StationDocument::saved, this, [this] {
    station_.setZonesFiles(document_.savedConfig());
    CaptureWorker* worker = station_.worker();
    for (int k = 0; k < document_.cameraCount(); ++k) {
      const hw::CameraConfig camera = document_.camera(k);
      QMetaObject::invokeMethod(worker, [worker, k, camera] { worker->setCameraConfig(k, camera); },
                                Qt::QueuedConnection);
    }
  });
  connect(&session, &SessionController::commissioningRequested, this, &CommissioningRoute::open);
  connect(&session, &SessionController::sessionLocked, this, [this] {
    if (window_) window_->close();
  });
}

CommissioningRoute::~CommissioningRoute() { delete window_; }

CommissioningWindow* CommissioningRoute::window() const { return window_; }

void CommissioningRoute::open(const QString& technician) {
  if (!window_) {
    window_ = new CommissioningWindow;
    window_->setAttribute(Qt::WA_DeleteOnClose);
    window_->setAttribute(Qt::WA_QuitOnClose, false);
    connect(station_.worker(), &CaptureWorker::frameReady, window_,
            [w = window_.data()](const QImage& image, quint64, qint64) { w->showLiveFrame(image); });
    // The live alarms use the technician's zones from now on: the worker announces the
    // camera's zones again and the station applies the saved file, scaled to the frames
    // (preferSavedZones), off the GUI thread.
    connect(window_, &CommissioningWindow::zonesSaved, &station_, &LiveStation::reloadZones);
  }
  // Its zones and VP checks are this camera's: the operator's strip keeps it live meanwhile.
  station_.lockCamera(tr("the commissioning window is open for this camera: close it first"));
  connect(window_, &QObject::destroyed, &station_, &LiveStation::unlockCamera, Qt::UniqueConnection);
  window_->setCamera(camera_.isEmpty() ? QStringLiteral("camera") : camera_);
  window_->setTechnician(technician);
  if (cameraIndex_ >= 0 && cameraIndex_ < document_.cameraCount()) window_->setStation(&document_, cameraIndex_);
  window_->show();
  window_->raise();
  window_->activateWindow();
}

}  // namespace vigil::gui
