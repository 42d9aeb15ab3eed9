#pragma once
// Danger zones on the live stream: in its own thread, the engine's occupancy monitor
// (engine/zones) runs on the camera's frames and reports who stands in which zone and each
// entry and exit. The capture worker submits frames directly (thread-safe); only the newest
// frame waits, so a slow monitor skips frames instead of falling behind. At most
// kMaxStatusInFlight status reports wait in the GUI's queue (acknowledgeStatus() frees
// one); alarm events are never dropped.

#include "vigil/zones/occupancy.h"
#include "vigil/zones/zone.h"

#include <QDateTime>
#include <QMetaType>
#include <QMutex>
#include <QObject>
#include <QPolygonF>
#include <QRect>
#include <QSize>
#include <QStringList>
#include <QVector>

#include <atomic>
#include <memory>
#include <optional>

namespace vigil::gui {

// Who stands where, after one frame (frame pixels).
struct ZoneStatus {
  QSize frameSize;
  QVector<QPolygonF> polygons;  // each zone's outline (empty for a whole-image cluster)
  QStringList names;            // engine names
  QVector<bool> occupied;
  QVector<QRect> people;
  QVector<QPointF> feet;
  bool ready = false;           // the background is learnt: alarms can be raised
  qint64 frames = 0;
};

struct ZoneAlarm {
  QDateTime when;        // wall clock when the event was seen
  QString zone;          // engine name
  QString camera;
  bool entered = true;   // false: left
  int person = 0;        // the tracker's id
  double streamTime = 0; // s since the stream started
};

class ZoneWatch : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaxStatusInFlight = 2;

  explicit ZoneWatch(QObject* parent = nullptr);
  ~ZoneWatch() override;

  // Thread-safe. The zones of the camera (replaces the watch; no zones: nothing watched).
  void setZones(const vigil::zones::CameraZones& zones);
  // Thread-safe. A frame (8-bit BGR or grey) exposed `seconds` after the stream started.
  void submit(const cv::Mat& frame, double seconds);
  // Thread-safe: the GUI has shown one status.
  void acknowledgeStatus();

  quint64 processed() const { return processed_.load(); }
  quint64 skipped() const { return skipped_.load(); }

 signals:
  void statusChanged(const vigil::gui::ZoneStatus& status);
  void alarm(const vigil::gui::ZoneAlarm& alarm);
  // The zones or a frame were refused (once per message).
  void failed(const QString& message);

 private:
  void process();

  QMutex mutex_;
  std::optional<vigil::zones::CameraZones> newZones_;
  cv::Mat pending_;
  double pendingSeconds_ = 0;
  bool scheduled_ = false;
  // Only touched in the watch's thread.
  std::unique_ptr<vigil::zones::OccupancyMonitor> monitor_;
  QString lastError_;
  std::atomic<int> statusInFlight_{0};
  std::atomic<quint64> processed_{0};
  std::atomic<quint64> skipped_{0};
};

}  // namespace vigil::gui

Q_DECLARE_METATYPE(vigil::gui::ZoneStatus)
Q_DECLARE_METATYPE(vigil::gui::ZoneAlarm)
