#include "live_station.h"

#include <QMetaObject>

namespace vigil::gui {

LiveStation::LiveStation(const hw::SimStationOptions& options, QObject* parent)
    : QObject(parent), worker_(std::make_unique<CaptureWorker>(options)) {
  qRegisterMetaType<vigil::widgets::StationInfo>();
  thread_.setObjectName(QStringLiteral("vigil-capture"));
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::started, worker_.get(), &CaptureWorker::open);
}

LiveStation::~LiveStation() { stop(); }

void LiveStation::start() {
  if (!thread_.isRunning() && worker_) thread_.start();
}

void LiveStation::stop() {
  if (thread_.isRunning()) {
    thread_.requestInterruption();
    thread_.quit();
    thread_.wait();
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

void LiveStation::allOff() {
  QMetaObject::invokeMethod(worker_.get(), &CaptureWorker::allOff, Qt::QueuedConnection);
}

}  // namespace vigil::gui
