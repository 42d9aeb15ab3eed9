#pragma once
// The technician's commissioning screen: the camera and its lights, the danger-zone editor,
// the check of the vanishing points and the calibration from them, one tab each, all fed with the live camera's
// frames. A window of its own beside the operator's (never modal: live video goes on).
// With a station open (setStation), the Camera & lights and Calibration tabs edit the camera's configuration
// through the StationDocument; Undo, Redo and Save station act on it.

#include <QImage>
#include <QWidget>

class QLabel;
class QPushButton;
class QTabWidget;

namespace vigil::gui {

class CalibrationTab;
class CameraLightsTab;
class StationDocument;
class DepthTab;
class VpCheck;
class ZoneEditor;

class CommissioningWindow : public QWidget {
  Q_OBJECT

 public:
  explicit CommissioningWindow(QWidget* parent = nullptr);

  // The camera being commissioned and who does it. Its zones file and check log are the
  // default ones (application data folder) unless given; with a station (setStation) and
  // no zones file given, the zones file is the one its station entry names (zones_file.h),
  // and the first save of a camera that names none records it in the station file.
  void setCamera(const QString& camera, const QString& zonesFile = QString(), const QString& checkLog = QString());
  void setTechnician(const QString& name);
  QString camera() const { return camera_; }
  // The station being commissioned and the index of this camera in it (not owned; null:
  // none, the station tabs then say so).
  void setStation(StationDocument* document, int camera);
  StationDocument* station() const { return document_; }

  ZoneEditor* zoneEditor() const { return zones_; }
  VpCheck* vpCheck() const { return vps_; }
  CalibrationTab* calibrationTab() const { return calibration_; }
  CameraLightsTab* cameraLightsTab() const { return cameraLights_; }
  QLabel* stationStatus() const { return stationStatus_; }
  DepthTab* depthTab() const { return depth_; }
  QTabWidget* tabs() const { return tabs_; }

 public slots:
  void showLiveFrame(const QImage& frame);

 signals:
  // The zones file of `camera` was saved (the live zone watch may reload it).
  void zonesSaved(const QString& camera, const QString& file);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void updateStationBar();
  void saveStation();
  // The zone editor on the station's zones file of camera stationCamera_ (unless a file
  // was given to setCamera).
  void useStationZones();
  void zonesSavedInEditor(const QString& file);

  QString camera_;
  bool zonesFileGiven_ = false;
  int stationCamera_ = -1;
  QTabWidget* tabs_ = nullptr;
  ZoneEditor* zones_ = nullptr;
  VpCheck* vps_ = nullptr;
  CalibrationTab* calibration_ = nullptr;
  CameraLightsTab* cameraLights_ = nullptr;
  StationDocument* document_ = nullptr;
  QPushButton* undoButton_ = nullptr;
  QPushButton* redoButton_ = nullptr;
  QPushButton* saveButton_ = nullptr;
  QLabel* stationStatus_ = nullptr;
  QString stationMessage_;
  bool stationError_ = false;
  DepthTab* depth_ = nullptr;
};

}  // namespace vigil::gui
