#pragma once
// The cameras' health as the supervisor and the technician read it: one row per camera
// (state, frames per second, dropped frames, age of the last frame, reconnections, outages
// with their times in the tooltip), and the camera tile's health line ("OK · 15.0 fps",
// "offline since 12:03:10"). It shows the records hw::MonitoredCamera keeps; it computes
// nothing. Times are shown in the control room's local time.

#include <QString>
#include <QTableWidget>
#include <vector>

#include "vigil/hw/camera/camera_health.h"

namespace vigil::widgets {

struct TileHealth {
  QString text;
  bool healthy = true;  // false: shown as a failure (CameraStrip::setHealth)
};

// For CameraStrip::setHealth: "OK · 15.0 fps", "offline since 12:03:10", "connecting…".
TileHealth tileHealth(const hw::CameraHealth& health);

// A time of day in local time, "12:03:10".
QString localTimeOfDay(hw::WallClock::time_point t);

class CameraHealthTable : public QTableWidget {
  Q_OBJECT
 public:
  enum Column { Camera, State, Fps, Dropped, LastFrame, Reconnects, Outages, ColumnCount };
  explicit CameraHealthTable(QWidget* parent = nullptr);

  // Shows these cameras, one row each, in this order (a poll of every camera's health()).
  void showHealth(const std::vector<hw::CameraHealth>& cameras);
};

}  // namespace vigil::widgets
