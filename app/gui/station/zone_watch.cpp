#include "station/zone_watch.h"

#include <QMetaObject>
#include <QMutexLocker>

#include <exception>

namespace vigil::gui {

ZoneWatch::ZoneWatch(QObject* parent) : QObject(parent) {
  qRegisterMetaType<vigil::gui::ZoneStatus>();
  qRegisterMetaType<vigil::gui::ZoneAlarm>();
}

ZoneWatch::~ZoneWatch() = default;

void ZoneWatch::setZones(const zones::CameraZones& zones) {
  QMutexLocker lock(&mutex_);
  newZones_ = zones;
  if (scheduled_) return;
  scheduled_ = true;
  QMetaObject::invokeMethod(this, &ZoneWatch::process, Qt::QueuedConnection);
}

void ZoneWatch::submit(const cv::Mat& frame, double seconds) {
  QMutexLocker lock(&mutex_);
  if (!pending_.empty()) skipped_.fetch_add(1);
  pending_ = frame;
  pendingSeconds_ = seconds;
  if (scheduled_) return;
  scheduled_ = true;
  QMetaObject::invokeMethod(this, &ZoneWatch::process, Qt::QueuedConnection);
}

void ZoneWatch::acknowledgeStatus() {
  int expected = statusInFlight_.load();
  while (expected > 0 && !statusInFlight_.compare_exchange_weak(expected, expected - 1)) {
  }
}

void ZoneWatch::process() {
  std::optional<zones::CameraZones> newZones;
  cv::Mat frame;
  double seconds = 0;
  {
    QMutexLocker lock(&mutex_);
    scheduled_ = false;
    newZones.swap(newZones_);
    std::swap(frame, pending_);
    seconds = pendingSeconds_;
  }
  auto fail = [this](const std::exception& e) {
    const QString message = QString::fromStdString(e.what());
    if (message != lastError_) {
      lastError_ = message;
      emit failed(message);
    }
  };
  if (newZones) {
    monitor_.reset();
    try {
      if (!newZones->zones.empty()) {
        zones::OccupancyOptions options;
        options.snapshots = false;  // the workstation keeps its own pictures
        monitor_ = std::make_unique<zones::OccupancyMonitor>(*newZones, options);
      }
    } catch (const std::exception& e) {
      fail(e);
    }
    ZoneStatus empty;  // the zones changed: nobody seen in them yet
    if (newZones->zones.empty()) emit statusChanged(empty);
  }
  if (!monitor_ || frame.empty()) return;
  std::vector<zones::ZoneEvent> events;
  try {
    events = monitor_->process(frame, seconds);
  } catch (const std::exception& e) {
    fail(e);
    return;
  }
  processed_.fetch_add(1);
  const QDateTime now = QDateTime::currentDateTime();
  for (const zones::ZoneEvent& e : events) {
    ZoneAlarm alarm;
    alarm.when = now;
    alarm.zone = QString::fromStdString(e.zone);
    alarm.camera = QString::fromStdString(e.camera);
    alarm.entered = e.kind == zones::ZoneEvent::Kind::Enter;
    alarm.person = e.track;
    alarm.streamTime = e.time;
    emit this->alarm(alarm);
  }
  if (statusInFlight_.load() >= kMaxStatusInFlight && events.empty()) return;
  ZoneStatus status;
  status.frameSize = QSize(frame.cols, frame.rows);
  const zones::CameraZones& watched = monitor_->zones();
  for (const zones::Zone& zone : watched.zones) {
    QPolygonF polygon;
    for (const cv::Point2d& p : zone.polygon) polygon << QPointF(p.x, p.y);
    status.polygons.push_back(polygon);
    status.names << QString::fromStdString(zone.name);
    status.occupied.push_back(false);
  }
  for (const zones::Person& person : monitor_->people()) {
    status.people.push_back(QRect(person.box.x, person.box.y, person.box.width, person.box.height));
    status.feet.push_back(QPointF(person.foot.x, person.foot.y));
    for (int z : person.zones)
      if (z >= 0 && z < status.occupied.size()) status.occupied[z] = true;
  }
  status.ready = monitor_->ready();
  status.frames = monitor_->frames();
  ++statusInFlight_;
  emit statusChanged(status);
}

}  // namespace vigil::gui
