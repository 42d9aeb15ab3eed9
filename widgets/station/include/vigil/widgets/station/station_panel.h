#pragma once
// What the workstation is connected to: camera name, scene and seed (simulated station),
// picture size and nominal frame rate. Display only.

#include <QMetaType>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QWidget>

class QFormLayout;
class QLabel;

namespace vigil::widgets {

struct StationInfo {
  QString sourceName;  // "simulated station", "/dev/video0", ...
  QString scene;       // the simulated scene's name; empty for a real camera
  quint32 seed = 0;    // the simulated scene's seed (meaningful when scene is set)
  QSize frameSize;     // pixels
  double nominalFps = 0.0;
  int lightCount = 0;
  QStringList cameras;  // every camera of the station, by name (sourceName among them)
  int cameraIndex = 0;  // the live one's place in `cameras`
  QString source;       // where the frames come from: "sim station seed 1", "rtsp://…", "usb 0"
  // From commissioning: focal length (px, at frameSize) and camera height (m, 0: unknown);
  // not calibrated: the verdict assumes distant lights, and the screen says so.
  bool calibrated = false;
  double focalPx = 0.0;
  double cameraHeightM = 0.0;
};

class StationPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StationPanel(QWidget* parent = nullptr);

  StationInfo info() const { return info_; }
  bool isConnected() const { return connected_; }
  // The text shown for one of the fields, for tests: "source", "scene", "seed", "size",
  // "fps", "lights", "origin", "calibration", "zones".
  QString fieldText(const QString& key) const;

 public slots:
  void setInfo(const StationInfo& info);
  // Not connected (yet, or any more): every field shows a dash.
  void clearInfo();
  // Which danger zones the live camera's alarms watch, as the workstation words it (the
  // file, or why there are none); `problem`: shown as a fault.
  void setZonesText(const QString& text, bool problem);
  bool zonesProblem() const { return zonesProblem_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void refresh();

  StationInfo info_;
  bool connected_ = false;
  QFormLayout* form_ = nullptr;
  QLabel* sourceLabel_ = nullptr;
  QLabel* sceneLabel_ = nullptr;
  QLabel* seedLabel_ = nullptr;
  QLabel* sizeLabel_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
  QLabel* lightsLabel_ = nullptr;
  QLabel* source_ = nullptr;
  QLabel* scene_ = nullptr;
  QLabel* seed_ = nullptr;
  QLabel* size_ = nullptr;
  QLabel* fps_ = nullptr;
  QLabel* lights_ = nullptr;
  QLabel* originLabel_ = nullptr;
  QLabel* origin_ = nullptr;
  QLabel* calibrationLabel_ = nullptr;
  QLabel* calibration_ = nullptr;
  QLabel* zonesLabel_ = nullptr;
  QLabel* zones_ = nullptr;
  QString zonesText_;
  bool zonesProblem_ = false;
};

}  // namespace vigil::widgets

Q_DECLARE_METATYPE(vigil::widgets::StationInfo)
