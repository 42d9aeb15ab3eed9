#include "capture_worker.h"

#include "vigil/hw/sim/sim_scene.h"
#include "vigil/widgets/image_conversion.h"

#include <QMetaObject>
#include <QThread>

#include <exception>

namespace vigil::gui {

CaptureWorker::CaptureWorker(const hw::SimStationOptions& options, QObject* parent)
    : QObject(parent), options_(options) {}

CaptureWorker::~CaptureWorker() { switchAllOff(); }

void CaptureWorker::acknowledgeFrame() {
  int expected = framesInFlight_.load();
  while (expected > 0 && !framesInFlight_.compare_exchange_weak(expected, expected - 1)) {
  }
}

void CaptureWorker::switchAllOff() noexcept {
  if (lights_) lights_->allOff();
}

QVector<bool> CaptureWorker::lightStates() const {
  QVector<bool> states;
  if (lights_)
    for (bool on : lights_->states()) states.push_back(on);
  return states;
}

void CaptureWorker::open() {
  try {
    station_ = std::make_shared<hw::SimStation>(options_);
    camera_ = std::make_unique<hw::SimCamera>(station_);
    lights_ = std::make_unique<hw::SimLights>(station_);
    lights_->allOff();
  } catch (const std::exception& e) {
    camera_.reset();
    lights_.reset();
    station_.reset();
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  widgets::StationInfo info;
  info.sourceName = QString::fromStdString(camera_->name());
  info.scene = QString::fromLatin1(sim::toString(options_.scene.kind));
  info.seed = options_.scene.seed;
  info.frameSize = QSize(options_.scene.width, options_.scene.height);
  info.nominalFps = camera_->nominalFps();
  info.lightCount = lights_->lightCount();
  emit opened(info);
  reportLights();
  QMetaObject::invokeMethod(this, &CaptureWorker::step, Qt::QueuedConnection);
}

void CaptureWorker::step() {
  // One grab per event-loop turn: queued light commands and QThread::quit() are handled
  // between two grabs (at most grabTimeout_ apart).
  if (!camera_ || QThread::currentThread()->isInterruptionRequested()) return;
  try {
    if (std::optional<hw::Frame> frame = camera_->grab(grabTimeout_)) {
      if (framesInFlight_.load() < kMaxFramesInFlight) {
        QImage image = widgets::toQImage(frame->image);
        ++framesInFlight_;
        emit frameReady(
            image, frame->sequence,
            std::chrono::duration_cast<std::chrono::nanoseconds>(frame->exposure.time_since_epoch())
                .count());
      }
    }
  } catch (const std::exception& e) {
    camera_.reset();
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  QMetaObject::invokeMethod(this, &CaptureWorker::step, Qt::QueuedConnection);
}

void CaptureWorker::setLight(int light, bool on) {
  if (!lights_) return;
  try {
    lights_->set(light, on);
  } catch (const std::exception& e) {
    emit lightError(QString::fromStdString(e.what()));
  }
  reportLights();
}

void CaptureWorker::allOff() {
  if (!lights_) return;
  lights_->allOff();
  reportLights();
}

void CaptureWorker::reportLights() {
  if (!lights_) return;
  QVector<bool> states;
  try {
    states = lightStates();
  } catch (const std::exception& e) {
    emit lightError(QString::fromStdString(e.what()));
    return;
  }
  emit lightsChanged(states);
}

}  // namespace vigil::gui
