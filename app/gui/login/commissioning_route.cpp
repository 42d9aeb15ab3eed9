#include "commissioning_route.h"

#include "capture_worker.h"
#include "commissioning_window.h"
#include "live_station.h"
#include "session_controller.h"

namespace vigil::gui {

CommissioningRoute::CommissioningRoute(SessionController& session, LiveStation& station, QObject* parent)
    : QObject(parent), station_(station) {
  connect(station.worker(), &CaptureWorker::opened, this,
          [this](const widgets::StationInfo& info) { camera_ = info.sourceName; });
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
  window_->show();
  window_->raise();
  window_->activateWindow();
}

}  // namespace vigil::gui
