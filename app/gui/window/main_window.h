#pragma once
// The workstation's main window: the live camera in the centre, the Lights and Station
// docks, the menus and the status bar. It shows what the capture worker reports and turns
// the operator's requests into signals; it owns no device and computes nothing. Its rooms
// are their own classes, made and wired here: the analysis and its verdict
// (AnalysisController), the live normals (LiveNormalsDock), the cameras' strip
// (CameraSwitcher) and the status bar's fields (StatusFields).

#include "analysis/analysis_cloud_dock.h"
#include "analysis/analysis_controller.h"
#include "analysis/analysis_run.h"
#include "window/camera_switcher.h"
#include "analysis/incident_recorder.h"
#include "station/live_maps.h"
#include "window/live_normals_dock.h"
#include "window/scene_overlays.h"
#include "window/status_fields.h"
#include "window/text_size.h"
#include "vigil/widgets/health/camera_health_table.h"
#include "vigil/widgets/station/station_panel.h"

#include <QImage>
#include <QMainWindow>
#include <QTimer>

#include <vector>
#include <QVector>

class QAction;
class QDockWidget;
class QMenu;
class QSettings;
class QToolBar;

namespace vigil::widgets {
class CameraStrip;
class CameraView;
class LightPanel;
class NeedleOverlay;
class NormalMapView;
class RoiTool;
class VerdictPanel;
}  // namespace vigil::widgets

namespace vigil::gui {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

  // Settings keys (written once, here) and the size used when none is saved.
  static const QString kGeometryKey;
  static const QString kStateKey;
  static constexpr int kStateVersion = 1;
  static QSize defaultSize() { return {1280, 800}; }

  // Window geometry and the docks' layout. restoreSettings() falls back on defaultSize()
  // and returns false when nothing usable was saved.
  bool restoreSettings(const QSettings& settings);
  void saveSettings(QSettings& settings) const;
  // Whether closing the window writes the settings to the application's QSettings
  // (off for a --screenshot run, which must leave the operator's layout alone).
  void setSavesSettingsOnClose(bool saves) { savesSettingsOnClose_ = saves; }

  widgets::CameraView* cameraView() const { return cameraView_; }
  widgets::LightPanel* lightPanel() const { return lightPanel_; }
  widgets::StationPanel* stationPanel() const { return stationPanel_; }
  QDockWidget* lightsDock() const { return lightsDock_; }
  QDockWidget* stationDock() const { return stationDock_; }
  widgets::RoiTool* roiTool() const { return roiTool_; }
  widgets::NormalMapView* normalMapView() const { return normalMapView_; }
  widgets::VerdictPanel* verdictPanel() const { return verdictPanel_; }
  QDockWidget* mapsDock() const { return mapsDock_; }
  AnalysisCloudDock* analysisCloudDock() const { return cloudDock_; }
  // Live normals: the maps of the light cycle inside the region, and their needles.
  widgets::NormalMapView* liveMapView() const { return liveNormals_->mapView(); }
  QDockWidget* liveDock() const { return liveNormals_->dock(); }
  widgets::NeedleOverlay* needleOverlay() const { return liveNormals_->needles(); }
  QAction* liveAction() const { return liveNormals_->liveAction(); }
  QAction* needlesAction() const { return liveNormals_->needlesAction(); }
  // VPs, clusters and danger zones over the picture, and the zone alarms.
  SceneOverlays* sceneOverlays() const { return sceneOverlays_; }
  QDockWidget* alarmsDock() const { return alarmsDock_; }
  QMenu* overlaysMenu() const { return overlaysMenu_; }
  // The station's cameras (the simulated station has one) with their health.
  widgets::CameraStrip* cameraStrip() const { return cameras_->strip(); }
  QDockWidget* camerasDock() const { return cameras_->dock(); }
  // Live maps shown per second (over the last two seconds).
  double liveMapsPerSecond() const { return liveNormals_->mapsPerSecond(); }
  quint64 liveMapsShown() const { return liveNormals_->mapsShown(); }
  // The region the live normals are asked for (empty: none).
  QRect liveRegion() const { return liveNormals_->liveRegion(); }
  // Raise incident: enabled with a logged-in user and an analysis not raised yet.
  QAction* raiseIncidentAction() const { return analysis_->raiseIncidentAction(); }
  // The last incident raised from this window (0: none).
  qint64 lastIncidentId() const { return analysis_->lastIncidentId(); }
  QDockWidget* verdictDock() const { return verdictDock_; }
  // Illuminate & analyse: enabled with a region and no analysis running.
  QAction* analyseAction() const { return analysis_->analyseAction(); }
  QAction* cancelAnalysisAction() const { return analysis_->cancelAction(); }
  // AnalysisRun::busy() as its signals report it (see AnalysisController).
  bool analysisRunning() const { return analysis_->running(); }
  // The status bar's fields, for tests: "source", "fps", "frame", "lights", "maps".
  QString statusText(const QString& key) const;

  // The whole window as it is drawn now (QWidget::grab).
  QImage screenshot();
  // Saves screenshot() to `path` (format from the suffix, PNG recommended). On failure
  // returns false with a reason in `error`.
  bool saveScreenshot(const QString& path, QString* error);

 public slots:
  void showStation(const vigil::widgets::StationInfo& info);
  void showFrame(const QImage& image, quint64 sequence, qint64 exposureNs);
  void showLightStates(const QVector<bool>& states);
  // The source failed: back to "No signal", with the reason in the status bar.
  void showSourceError(const QString& message);
  // Asks for camera `camera` to be made live (the strip's click, View > Live camera, Alt+N).
  void requestCamera(int camera);
  // The live camera stays (the reason is shown).
  void showCameraSwitchRefused(const QString& reason);
  // Which zones the live camera's alarms watch (station panel); a zones file that cannot be
  // used is said in the status bar too.
  void showZonesChoice(const QString& camera, const QString& summary, const QString& problem);
  // A camera that is not live: its tile's picture (null: it could not be made).
  void showPreview(int camera, const QImage& image);
  // A camera's health (its tile: "offline since 12:03:10" in red while it is out).
  void showCameraHealth(int camera, const QString& text, bool healthy);
  // A camera's health record, for the Camera health table (online, fps, dropped frames, the
  // last frame's age, reconnections, outages).
  void showCameraHealthRecord(int camera, const vigil::hw::CameraHealth& health);
  void showLightError(const QString& message);
  // Illuminate & analyse, as AnalysisRun reports it.
  void showAnalysisStarted();
  void showAnalysisProgress(double fraction, const QString& text);
  void showAnalysisResult(const vigil::gui::AnalysisResult& result);
  void showAnalysisFailure(const QString& message, bool cancelled);
  // Nothing could be analysed, and no analysis ran (the demo found no item).
  void showNothingToAnalyse(const QString& message);
  // One live map from the maps worker.
  void showLiveMap(const vigil::gui::LiveMap& map);
  void showLiveMapError(const QString& message);
  // Starts Illuminate & analyse on the current region (as the action does).
  void analyse();
  // Whether incidents can be raised, and as whom (from the incident recorder).
  void setIncidentUser(const QString& user);
  void showIncidentRaised(qint64 id);
  void showIncidentFailure(const QString& message);
  // Asks for the shown analysis to be stored as an incident (as the action does).
  void raiseIncident();

 signals:
  void analysisRequested(const QRect& imageRoi);
  void analysisCancelRequested();
  // showAnalysisResult() or showAnalysisFailure() has updated the window.
  void analysisShown(bool succeeded);
  void incidentRequested(const vigil::gui::AnalysisResult& result,
                         const vigil::gui::IncidentContext& context);
  void lightToggleRequested(int light, bool on);
  void allLightsOffRequested();
  // File > Open station… (Ctrl+O): the operator wants another station configuration.
  void openStationRequested();
  // The operator picked another camera in the strip (not while an analysis runs).
  void cameraSwitchRequested(int camera);
  // showFrame() has handed a frame to the camera view (the worker may send the next one).
  void frameAccepted();
  // The live normals are wanted inside this region (empty: stop the light cycle).
  void liveRegionChanged(const QRect& imageRoi);
  // showLiveMap() has shown a map (the maps worker may send the next one).
  void liveMapAccepted();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void createDocks();
  void createStatusBar();
  void retranslate();
  void rebuildLightActions(int count);
  void updateTitle();
  void updateLiveRegion();
  void showMessage(const QString& text, int timeoutMs);
  void saveScreenshotInteractively();
  void about();

  widgets::CameraView* cameraView_ = nullptr;
  widgets::LightPanel* lightPanel_ = nullptr;
  widgets::StationPanel* stationPanel_ = nullptr;
  QDockWidget* lightsDock_ = nullptr;
  QDockWidget* stationDock_ = nullptr;
  QDockWidget* healthDock_ = nullptr;
  widgets::CameraHealthTable* healthTable_ = nullptr;
  std::vector<hw::CameraHealth> healths_;  // per camera, as last reported
  QTimer healthRefresh_;
  widgets::RoiTool* roiTool_ = nullptr;
  widgets::NormalMapView* normalMapView_ = nullptr;
  widgets::VerdictPanel* verdictPanel_ = nullptr;
  QDockWidget* mapsDock_ = nullptr;
  AnalysisCloudDock* cloudDock_ = nullptr;
  QDockWidget* verdictDock_ = nullptr;
  QMenu* overlaysMenu_ = nullptr;
  SceneOverlays* sceneOverlays_ = nullptr;
  QDockWidget* alarmsDock_ = nullptr;
  // The rooms.
  StatusFields* status_ = nullptr;
  LiveNormalsDock* liveNormals_ = nullptr;
  AnalysisController* analysis_ = nullptr;
  CameraSwitcher* cameras_ = nullptr;

  QToolBar* operatorToolBar_ = nullptr;
  QMenu* editMenu_ = nullptr;
  QMenu* analysisMenu_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QAction* clearRoiAction_ = nullptr;
  QAction* resetZoomAction_ = nullptr;
  TextSize* textSize_ = nullptr;

  QMenu* fileMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QMenu* lightsMenu_ = nullptr;
  QMenu* helpMenu_ = nullptr;
  QAction* saveScreenshotAction_ = nullptr;
  QAction* openStationAction_ = nullptr;
  QAction* quitAction_ = nullptr;
  QAction* fullScreenAction_ = nullptr;
  QAction* focusCameraAction_ = nullptr;
  QAction* focusAlarmsAction_ = nullptr;
  QAction* allOffAction_ = nullptr;
  QAction* lightsSeparator_ = nullptr;
  QVector<QAction*> lightActions_;
  QAction* aboutAction_ = nullptr;
  QAction* aboutQtAction_ = nullptr;

  widgets::StationInfo info_;
  QVector<bool> lightStates_;
  bool savesSettingsOnClose_ = true;
};

}  // namespace vigil::gui
