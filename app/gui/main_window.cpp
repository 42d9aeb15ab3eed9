#include "main_window.h"

#include "vigil/core/version.h"
#include "vigil/widgets/camera_strip.h"
#include "vigil/widgets/camera_view.h"
#include "vigil/widgets/light_panel.h"
#include "vigil/widgets/needle_overlay.h"
#include "vigil/widgets/normal_map_view.h"
#include "vigil/widgets/roi_tool.h"
#include "vigil/widgets/verdict_panel.h"
#include "vigil/widgets/zone_alarm_list.h"

#include <algorithm>
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QImageWriter>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include <chrono>

namespace vigil::gui {
namespace {

// Names that come from the devices and the simulated scenes, shown translated. Anything
// else (a real camera's URL or device path) is shown as the device reports it.
const char* const kDisplayNames[] = {
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "simulated station"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "station"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "board"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "knife"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "umbrella"),
};

QString displayName(const QString& name) {
  for (const char* known : kDisplayNames)
    if (name == QLatin1String(known)) return MainWindow::tr(known);
  // The simulated station's other cameras (CaptureWorker::simulatedCameras).
  static const QRegularExpression platform(QStringLiteral("^simulated station \\(platform (\\d+)\\)$"));
  const QRegularExpressionMatch m = platform.match(name);
  if (m.hasMatch()) return MainWindow::tr("simulated station (platform %1)").arg(m.captured(1));
  return name;
}

}  // namespace

const QString MainWindow::kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString MainWindow::kStateKey = QStringLiteral("mainWindow/state");

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  cameraView_ = new widgets::CameraView(this);
  cameraView_->setObjectName(QStringLiteral("cameraView"));
  setCentralWidget(cameraView_);
  roiTool_ = new widgets::RoiTool(cameraView_, this);
  connect(roiTool_, &widgets::RoiTool::messageEmitted, this,
          [this](const QString& message) { statusBar()->showMessage(message, 5000); });
  connect(roiTool_, &widgets::RoiTool::roiChanged, this, [this] {
    updateAnalysisActions();
    updateLiveRegion();
  });
  needles_ = new widgets::NeedleOverlay(this);
  cameraView_->addOverlay(needles_);
  sceneOverlays_ = new SceneOverlays(cameraView_, this);
  connect(sceneOverlays_, &SceneOverlays::message, this,
          [this](const QString& text, int ms) { statusBar()->showMessage(text, ms); });
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  frameTextTimer_.setSingleShot(true);
  connect(&frameTextTimer_, &QTimer::timeout, this, [this] {
    if (hasFrame_) flushFrameTexts();
  });

  createDocks();
  createActions();
  createMenus();
  createStatusBar();
  retranslate();
  resize(defaultSize());
}

void MainWindow::createDocks() {
  // The right column: the verdict on top (what the operator reads first), the lights and
  // the station under it. Under the picture: the live normals and the analysis maps.
  verdictPanel_ = new widgets::VerdictPanel;
  verdictDock_ = new QDockWidget(this);
  verdictDock_->setObjectName(QStringLiteral("verdictDock"));
  verdictDock_->setWidget(verdictPanel_);
  addDockWidget(Qt::RightDockWidgetArea, verdictDock_);

  lightPanel_ = new widgets::LightPanel;
  lightsDock_ = new QDockWidget(this);
  lightsDock_->setObjectName(QStringLiteral("lightsDock"));
  lightsDock_->setWidget(lightPanel_);
  splitDockWidget(verdictDock_, lightsDock_, Qt::Vertical);
  connect(lightPanel_, &widgets::LightPanel::toggleRequested, this,
          &MainWindow::lightToggleRequested);
  connect(lightPanel_, &widgets::LightPanel::allOffRequested, this,
          &MainWindow::allLightsOffRequested);

  stationPanel_ = new widgets::StationPanel;
  stationDock_ = new QDockWidget(this);
  stationDock_->setObjectName(QStringLiteral("stationDock"));
  stationDock_->setWidget(stationPanel_);
  splitDockWidget(lightsDock_, stationDock_, Qt::Vertical);
  // The zone alarms share the station's place, in front: a night shift watches them.
  alarmsDock_ = new QDockWidget(this);
  alarmsDock_->setObjectName(QStringLiteral("alarmsDock"));
  alarmsDock_->setWidget(sceneOverlays_->alarmList());
  // The cameras' strip: one tile per camera with its picture and health; a click makes that
  // camera live.
  cameraStrip_ = new widgets::CameraStrip;
  cameraStrip_->setObjectName(QStringLiteral("cameraStrip"));
  connect(cameraStrip_, &widgets::CameraStrip::cameraRequested, this, &MainWindow::requestCamera);
  camerasDock_ = new QDockWidget(this);
  camerasDock_->setObjectName(QStringLiteral("camerasDock"));
  camerasDock_->setWidget(cameraStrip_);
  // Stacked beside the picture by default, where a 4:3 picture leaves room on a wide screen;
  // side by side when the operator docks it above or below. The station's details share a
  // tab with the zone alarms, which stay in front: the night shift watches the alarms.
  addDockWidget(Qt::LeftDockWidgetArea, camerasDock_);
  cameraStrip_->setOrientation(Qt::Vertical);
  connect(camerasDock_, &QDockWidget::dockLocationChanged, this, [this](Qt::DockWidgetArea area) {
    cameraStrip_->setOrientation(area == Qt::TopDockWidgetArea || area == Qt::BottomDockWidgetArea
                                     ? Qt::Horizontal : Qt::Vertical);
  });
  tabifyDockWidget(stationDock_, alarmsDock_);
  alarmsDock_->raise();

  liveMapView_ = new widgets::NormalMapView;
  liveMapView_->setObjectName(QStringLiteral("liveMapView"));
  liveDock_ = new QDockWidget(this);
  liveDock_->setObjectName(QStringLiteral("liveDock"));
  liveDock_->setWidget(liveMapView_);
  addDockWidget(Qt::BottomDockWidgetArea, liveDock_);
  normalMapView_ = new widgets::NormalMapView;
  mapsDock_ = new QDockWidget(this);
  mapsDock_->setObjectName(QStringLiteral("mapsDock"));
  mapsDock_->setWidget(normalMapView_);
  splitDockWidget(liveDock_, mapsDock_, Qt::Horizontal);


  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  resizeDocks({verdictDock_}, {470}, Qt::Horizontal);  // room for the profile legend
  resizeDocks({verdictDock_, lightsDock_, stationDock_}, {560, 120, 200}, Qt::Vertical);
  resizeDocks({liveDock_, mapsDock_}, {500, 500}, Qt::Horizontal);
  resizeDocks({liveDock_}, {280}, Qt::Vertical);
}

void MainWindow::createActions() {
  saveScreenshotAction_ = new QAction(this);
  saveScreenshotAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  connect(saveScreenshotAction_, &QAction::triggered, this,
          &MainWindow::saveScreenshotInteractively);

  quitAction_ = new QAction(this);
  quitAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));
  quitAction_->setMenuRole(QAction::QuitRole);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);

  fullScreenAction_ = new QAction(this);
  fullScreenAction_->setCheckable(true);
  fullScreenAction_->setShortcut(QKeySequence(Qt::Key_F11));
  connect(fullScreenAction_, &QAction::toggled, this, [this](bool on) {
    if (on)
      showFullScreen();
    else
      showNormal();
  });

  // The keyboard's way to the picture (the ROI tool's arrow keys, Space) and to the alarms.
  focusCameraAction_ = new QAction(this);
  focusCameraAction_->setShortcut(QKeySequence(Qt::Key_F6));
  connect(focusCameraAction_, &QAction::triggered, this,
          [this] { cameraView_->setFocus(Qt::ShortcutFocusReason); });
  focusAlarmsAction_ = new QAction(this);
  focusAlarmsAction_->setShortcut(QKeySequence(Qt::Key_F9));  // F7, F8: the Session menu
  connect(focusAlarmsAction_, &QAction::triggered, this, [this] {
    alarmsDock_->show();
    alarmsDock_->raise();
    sceneOverlays_->alarmList()->setFocus(Qt::ShortcutFocusReason);
  });

  allOffAction_ = new QAction(this);
  allOffAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  allOffAction_->setEnabled(false);
  connect(allOffAction_, &QAction::triggered, this, &MainWindow::allLightsOffRequested);

  undoAction_ = roiTool_->undoStack()->createUndoAction(this);
  undoAction_->setShortcut(QKeySequence::Undo);
  redoAction_ = roiTool_->undoStack()->createRedoAction(this);
  redoAction_->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z),
                             QKeySequence(Qt::CTRL | Qt::Key_Y)});
  clearRoiAction_ = new QAction(this);
  clearRoiAction_->setShortcut(QKeySequence(Qt::Key_Delete));
  clearRoiAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  cameraView_->addAction(clearRoiAction_);
  connect(clearRoiAction_, &QAction::triggered, roiTool_, &widgets::RoiTool::clearRoi);
  textSize_ = new TextSize(this);
  resetZoomAction_ = new QAction(this);
  resetZoomAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_9));
  connect(resetZoomAction_, &QAction::triggered, cameraView_, &widgets::CameraView::resetView);

  analyseAction_ = new QAction(this);
  analyseAction_->setObjectName(QStringLiteral("analyseAction"));
  analyseAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  analyseAction_->setEnabled(false);
  connect(analyseAction_, &QAction::triggered, this, &MainWindow::analyse);
  // Space too, but only on the camera picture: elsewhere Space presses the focused button.
  auto* analyseOnSpace = new QAction(this);
  analyseOnSpace->setShortcut(QKeySequence(Qt::Key_Space));
  analyseOnSpace->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  cameraView_->addAction(analyseOnSpace);
  connect(analyseOnSpace, &QAction::triggered, this, [this] {
    if (analyseAction_->isEnabled()) analyse();
  });
  liveAction_ = new QAction(this);
  liveAction_->setObjectName(QStringLiteral("liveAction"));
  liveAction_->setCheckable(true);
  liveAction_->setChecked(true);
  liveAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  connect(liveAction_, &QAction::toggled, this, [this] { updateLiveRegion(); });
  needlesAction_ = new QAction(this);
  needlesAction_->setCheckable(true);
  needlesAction_->setChecked(true);
  needlesAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
  connect(needlesAction_, &QAction::toggled, needles_, &widgets::CameraOverlay::setVisible);

  raiseIncidentAction_ = new QAction(this);
  raiseIncidentAction_->setObjectName(QStringLiteral("raiseIncidentAction"));
  raiseIncidentAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  raiseIncidentAction_->setEnabled(false);
  connect(raiseIncidentAction_, &QAction::triggered, this, &MainWindow::raiseIncident);
  verdictPanel_->setRaiseAction(raiseIncidentAction_);

  cancelAnalysisAction_ = new QAction(this);
  cancelAnalysisAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Period));
  cancelAnalysisAction_->setEnabled(false);
  connect(cancelAnalysisAction_, &QAction::triggered, this, &MainWindow::analysisCancelRequested);

  aboutAction_ = new QAction(this);
  aboutAction_->setMenuRole(QAction::AboutRole);
  connect(aboutAction_, &QAction::triggered, this, &MainWindow::about);
  aboutQtAction_ = new QAction(this);
  aboutQtAction_->setMenuRole(QAction::AboutQtRole);
  connect(aboutQtAction_, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus() {
  fileMenu_ = menuBar()->addMenu(QString());
  fileMenu_->addAction(saveScreenshotAction_);
  fileMenu_->addSeparator();
  fileMenu_->addAction(quitAction_);

  editMenu_ = menuBar()->addMenu(QString());
  editMenu_->addAction(undoAction_);
  editMenu_->addAction(redoAction_);
  editMenu_->addSeparator();
  editMenu_->addAction(clearRoiAction_);

  viewMenu_ = menuBar()->addMenu(QString());
  viewMenu_->addAction(lightsDock_->toggleViewAction());
  viewMenu_->addAction(stationDock_->toggleViewAction());
  viewMenu_->addAction(mapsDock_->toggleViewAction());
  viewMenu_->addAction(verdictDock_->toggleViewAction());
  viewMenu_->addAction(liveDock_->toggleViewAction());
  viewMenu_->addAction(alarmsDock_->toggleViewAction());
  viewMenu_->addAction(camerasDock_->toggleViewAction());
  viewMenu_->addSeparator();
  camerasMenu_ = viewMenu_->addMenu(QString());
  camerasMenu_->setObjectName(QStringLiteral("camerasMenu"));
  overlaysMenu_ = viewMenu_->addMenu(QString());
  overlaysMenu_->setObjectName(QStringLiteral("overlaysMenu"));
  overlaysMenu_->addAction(needlesAction_);
  overlaysMenu_->addAction(sceneOverlays_->vanishingPointsAction());
  overlaysMenu_->addAction(sceneOverlays_->clustersAction());
  overlaysMenu_->addAction(sceneOverlays_->zonesAction());
  overlaysMenu_->addSeparator();
  overlaysMenu_->addAction(sceneOverlays_->refreshAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(resetZoomAction_);
  viewMenu_->addSeparator();
  viewMenu_->addAction(textSize_->largerAction());
  viewMenu_->addAction(textSize_->smallerAction());
  viewMenu_->addAction(textSize_->normalAction());
  viewMenu_->addAction(fullScreenAction_);
  viewMenu_->addSeparator();
  viewMenu_->addAction(focusCameraAction_);
  viewMenu_->addAction(focusAlarmsAction_);

  lightsMenu_ = menuBar()->addMenu(QString());
  lightsSeparator_ = lightsMenu_->addSeparator();
  lightsMenu_->addAction(allOffAction_);

  analysisMenu_ = menuBar()->addMenu(QString());
  analysisMenu_->addAction(analyseAction_);
  analysisMenu_->addAction(cancelAnalysisAction_);
  analysisMenu_->addAction(raiseIncidentAction_);
  analysisMenu_->addSeparator();
  analysisMenu_->addAction(liveAction_);

  operatorToolBar_ = addToolBar(QString());
  operatorToolBar_->setObjectName(QStringLiteral("operatorToolBar"));
  operatorToolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  operatorToolBar_->addAction(analyseAction_);
  operatorToolBar_->addAction(cancelAnalysisAction_);
  operatorToolBar_->addAction(raiseIncidentAction_);
  operatorToolBar_->addAction(liveAction_);
  operatorToolBar_->addSeparator();
  operatorToolBar_->addAction(undoAction_);
  operatorToolBar_->addAction(redoAction_);

  helpMenu_ = menuBar()->addMenu(QString());
  helpMenu_->addAction(aboutAction_);
  helpMenu_->addAction(aboutQtAction_);
}

void MainWindow::createStatusBar() {
  sourceStatus_ = new QLabel(this);
  fpsStatus_ = new QLabel(this);
  frameStatus_ = new QLabel(this);
  lightsStatus_ = new QLabel(this);
  mapsStatus_ = new QLabel(this);
  analysisProgress_ = new QProgressBar(this);
  analysisProgress_->setRange(0, 100);
  analysisProgress_->setMaximumWidth(220);
  analysisProgress_->setTextVisible(true);
  analysisProgress_->hide();
  statusBar()->addPermanentWidget(analysisProgress_);
  cancelButton_ = new QToolButton(this);
  cancelButton_->setDefaultAction(cancelAnalysisAction_);
  cancelButton_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  cancelButton_->hide();
  statusBar()->addPermanentWidget(cancelButton_);
  for (QLabel* label : {sceneOverlays_->zoneStatusLabel(), sourceStatus_, fpsStatus_, mapsStatus_,
                        frameStatus_, lightsStatus_}) {
    label->setContentsMargins(6, 0, 6, 0);
    statusBar()->addPermanentWidget(label);
  }
}

void MainWindow::retranslate() {
  textSize_->retranslate();
  fileMenu_->setTitle(tr("&File"));
  editMenu_->setTitle(tr("&Edit"));
  viewMenu_->setTitle(tr("&View"));
  analysisMenu_->setTitle(tr("&Analysis"));
  lightsMenu_->setTitle(tr("&Lights"));
  helpMenu_->setTitle(tr("&Help"));

  saveScreenshotAction_->setText(tr("Save &screenshot…"));
  saveScreenshotAction_->setStatusTip(tr("Save a picture of the whole window"));
  quitAction_->setText(tr("&Quit"));
  quitAction_->setStatusTip(tr("Switch the lights off and quit"));
  fullScreenAction_->setText(tr("&Full screen"));
  focusCameraAction_->setText(tr("Go to the camera &picture"));
  focusAlarmsAction_->setText(tr("Go to the zone &alarms"));
  allOffAction_->setText(tr("&All off"));
  allOffAction_->setStatusTip(tr("Switch every light off"));
  undoAction_->setText(tr("&Undo region change"));
  redoAction_->setText(tr("&Redo region change"));
  clearRoiAction_->setText(tr("&Clear region"));
  resetZoomAction_->setText(tr("&Fit picture"));
  resetZoomAction_->setStatusTip(tr("Show the whole camera picture (zoom with the wheel or + and -, pan with the middle button)"));
  analyseAction_->setText(tr("&Illuminate && analyse"));
  analyseAction_->setToolTip(tr("Illuminate && analyse (Ctrl+I, or Space on the camera picture): cycle the lights and compute the normals in the region"));
  analyseAction_->setStatusTip(tr("Cycle the lights and compute the normals inside the region"));
  cancelAnalysisAction_->setText(tr("&Cancel analysis"));
  raiseIncidentAction_->setText(tr("&Raise incident"));
  updateIncidentTexts();
  operatorToolBar_->setWindowTitle(tr("Operator"));
  mapsDock_->setWindowTitle(tr("Analysis maps"));
  liveDock_->setWindowTitle(tr("Live normals"));
  liveDock_->toggleViewAction()->setText(tr("L&ive normals panel"));
  liveAction_->setText(tr("&Live normals"));
  liveAction_->setToolTip(tr("Live normals (Ctrl+L): cycle the lights while a region is set and show its normal maps live"));
  liveAction_->setStatusTip(tr("Cycle the lights and show the region's normals live"));
  needlesAction_->setText(tr("&Needles of the live normals"));
  overlaysMenu_->setTitle(tr("&Overlays"));
  camerasMenu_->setTitle(tr("Live c&amera"));
  for (int k = 0; k < cameraActions_.size() && k < info_.cameras.size(); ++k)
    cameraActions_[k]->setText(tr("Camera &%1: %2").arg(k + 1).arg(displayName(info_.cameras[k])));
  sceneOverlays_->retranslate();
  alarmsDock_->setWindowTitle(tr("Zone alarms"));
  alarmsDock_->toggleViewAction()->setText(tr("&Zone alarms panel"));
  camerasDock_->setWindowTitle(tr("Cameras"));
  camerasDock_->toggleViewAction()->setText(tr("&Cameras strip"));
  if (!liveMapsShown_ || liveRegion_.isEmpty())
    liveMapView_->setPlaceholder(liveRegion_.isEmpty()
                                     ? tr("Live normals: draw a region on the camera (Live normals on, Ctrl+L).")
                                     : tr("Live normals: cycling the lights…"));
  verdictDock_->setWindowTitle(tr("Verdict"));
  mapsDock_->toggleViewAction()->setText(tr("A&nalysis maps panel"));
  verdictDock_->toggleViewAction()->setText(tr("&Verdict panel"));
  aboutAction_->setText(tr("&About Vigil"));
  aboutQtAction_->setText(tr("About &Qt"));

  lightsDock_->setWindowTitle(tr("Lights"));
  stationDock_->setWindowTitle(tr("Station"));
  lightsDock_->toggleViewAction()->setText(tr("&Lights panel"));
  stationDock_->toggleViewAction()->setText(tr("&Station panel"));

  rebuildLightActions(static_cast<int>(lightStates_.size()));
  updateTitle();

  updateAnalysisActions();
  if (hasAnalysis_) updateAnalysisTexts();
  else if (!lastAnalysisError_.isEmpty()) normalMapView_->setPlaceholder(lastAnalysisError_);

  const QLocale locale;
  if (!sourceError_.isEmpty())
    sourceStatus_->setText(tr("Camera: failed"));
  else if (connected_)
    sourceStatus_->setText(tr("Camera: %1").arg(displayName(info_.sourceName)));
  else
    sourceStatus_->setText(tr("Camera: connecting…"));
  fpsStatus_->setText(hasFrame_ ? tr("%1 fps").arg(locale.toString(meter_.fps(), 'f', 1))
                                : tr("— fps"));
  frameStatus_->setText(hasFrame_ ? tr("Frame %1").arg(lastSequence_) : tr("Frame —"));
  mapsStatus_->setText(liveMapsShown_ && !liveRegion_.isEmpty()
                           ? tr("%1 maps/s").arg(locale.toString(mapsMeter_.fps(), 'f', 1))
                           : tr("— maps/s"));
  updateLightsStatus();
  updateCameraHealth();
}

void MainWindow::updateCameraHealth() const {
  if (cameraStrip_->cameraCount() == 0) return;
  const QLocale locale;
  const int live = liveCamera_;
  if (!sourceError_.isEmpty())
    cameraStrip_->setHealth(live, tr("failed: %1").arg(sourceError_), false);
  else if (!connected_)
    cameraStrip_->setHealth(live, tr("connecting…"), true);
  else if (!hasFrame_)
    cameraStrip_->setHealth(live, tr("no picture yet"), true);
  else
    cameraStrip_->setHealth(live, tr("OK · %1 fps").arg(locale.toString(meter_.fps(), 'f', 1)), true);
}

void MainWindow::requestCamera(int camera) {
  // The strip and the menu go on showing the live camera until the worker reports another.
  showLiveCamera();
  if (camera == liveCamera_ || camera < 0 || camera >= cameraStrip_->cameraCount()) return;
  if (analysisRunning_) {
    statusBar()->showMessage(tr("An analysis is running: pick the camera again once it has finished"), 5000);
    return;
  }
  if (camera < info_.cameras.size())
    statusBar()->showMessage(tr("Switching to %1…").arg(displayName(info_.cameras[camera])), 3000);
  // Until the new camera is live, the region still lies on the old one's picture.
  switchPending_ = true;
  updateAnalysisActions();
  emit cameraSwitchRequested(camera);
}

void MainWindow::showLiveCamera() {
  cameraStrip_->setCurrent(liveCamera_);
  for (int k = 0; k < cameraActions_.size(); ++k) cameraActions_[k]->setChecked(k == liveCamera_);
}

void MainWindow::showCameraSwitchRefused(const QString& reason) {
  switchPending_ = false;
  updateAnalysisActions();
  showLiveCamera();
  statusBar()->showMessage(tr("The camera stays: %1").arg(reason), 8000);
}

void MainWindow::showPreview(int camera, const QImage& image) {
  if (camera < 0 || camera >= cameraStrip_->cameraCount() || camera == liveCamera_) return;
  cameraStrip_->setThumbnail(camera, image);
  cameraStrip_->setHealth(camera, image.isNull() ? tr("no preview") : tr("preview"), !image.isNull());
}

void MainWindow::updateTitle() {
  if (connected_)
    setWindowTitle(tr("Vigil — %1").arg(displayName(info_.sourceName)));
  else
    setWindowTitle(tr("Vigil"));
}

void MainWindow::rebuildLightActions(int count) {
  if (count != lightActions_.size()) {
    qDeleteAll(lightActions_);
    lightActions_.clear();
    for (int k = 1; k <= count; ++k) {
      auto* action = new QAction(this);
      action->setCheckable(true);
      if (k <= 9) action->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_0 + k)));
      // Like the panel, the action shows the confirmed state: it asks for the opposite and
      // waits for showLightStates().
      connect(action, &QAction::triggered, this, [this, k, action] {
        const bool on = k <= lightStates_.size() && lightStates_[k - 1];
        action->setChecked(on);
        emit lightToggleRequested(k, !on);
      });
      lightsMenu_->insertAction(lightsSeparator_, action);
      lightActions_.push_back(action);
    }
  }
  for (int k = 0; k < lightActions_.size(); ++k) {
    lightActions_[k]->setText(tr("Light &%1").arg(k + 1));
    lightActions_[k]->setChecked(k < lightStates_.size() && lightStates_[k]);
  }
  allOffAction_->setEnabled(count > 0);
}

void MainWindow::updateLightsStatus() {
  if (lightStates_.isEmpty()) {
    lightsStatus_->setText(tr("Lights: —"));
    return;
  }
  QStringList parts;
  for (int k = 0; k < lightStates_.size(); ++k)
    parts << (lightStates_[k] ? tr("%1 on").arg(k + 1) : tr("%1 off").arg(k + 1));
  lightsStatus_->setText(tr("Lights: %1").arg(parts.join(QStringLiteral(" · "))));
}

void MainWindow::flushFrameTexts() const {
  if (!frameTextsDirty_) return;
  frameTextsDirty_ = false;
  statusClock_.start();
  const QLocale locale;
  fpsStatus_->setText(tr("%1 fps").arg(locale.toString(meter_.fps(), 'f', 1)));
  frameStatus_->setText(tr("Frame %1").arg(lastSequence_));
  updateCameraHealth();
}

QString MainWindow::statusText(const QString& key) const {
  if (hasFrame_) flushFrameTexts();
  if (key == QLatin1String("source")) return sourceStatus_->text();
  if (key == QLatin1String("fps")) return fpsStatus_->text();
  if (key == QLatin1String("frame")) return frameStatus_->text();
  if (key == QLatin1String("lights")) return lightsStatus_->text();
  if (key == QLatin1String("maps")) return mapsStatus_->text();
  return {};
}

void MainWindow::showStation(const widgets::StationInfo& info) {
  const bool otherCamera = connected_ && info.sourceName != info_.sourceName;
  switchPending_ = false;
  info_ = info;
  connected_ = true;
  if (otherCamera) {
    // The region, the live maps and the overlays belong to the camera before.
    roiTool_->clearRoi();
    sceneOverlays_->forgetScene();
    meter_.reset();
    hasFrame_ = false;
  }
  roiTool_->setCameraId(info.sourceName);
  sourceError_.clear();
  widgets::StationInfo shown = info;
  shown.sourceName = displayName(info.sourceName);
  shown.scene = displayName(info.scene);
  stationPanel_->setInfo(shown);
  const QStringList cameras = info.cameras.isEmpty() ? QStringList{info.sourceName} : info.cameras;
  for (int k = 0; k < cameras.size(); ++k) {
    if (k >= cameraStrip_->cameraCount()) {
      cameraStrip_->addCamera(displayName(cameras[k]));
      if (k != info.cameraIndex) cameraStrip_->setHealth(k, tr("waiting for a preview"), true);
    } else {
      cameraStrip_->setCameraName(k, displayName(cameras[k]));
    }
  }
  if (liveCamera_ != info.cameraIndex && liveCamera_ < cameraStrip_->cameraCount())
    cameraStrip_->setHealth(liveCamera_, tr("preview"), true);
  liveCamera_ = std::clamp(info.cameraIndex, 0, cameraStrip_->cameraCount() - 1);
  // View > Live camera, Alt+1 … Alt+9 (Ctrl+digit are the lights).
  while (cameraActions_.size() < cameras.size()) {
    const int k = static_cast<int>(cameraActions_.size());
    auto* action = new QAction(this);
    action->setCheckable(true);
    if (k < 9) action->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_1 + k)));
    connect(action, &QAction::triggered, this, [this, k] { requestCamera(k); });
    camerasMenu_->addAction(action);
    cameraActions_.push_back(action);
  }
  showLiveCamera();
  statusBar()->showMessage(tr("Connected to %1").arg(shown.sourceName), 5000);
  retranslate();
  updateLiveRegion();
}

void MainWindow::showFrame(const QImage& image, quint64 sequence, qint64 exposureNs) {
  cameraView_->setImage(image);
  meter_.addFrame(widgets::FrameRateMeter::Clock::time_point(
      std::chrono::duration_cast<widgets::FrameRateMeter::Clock::duration>(
          std::chrono::nanoseconds(exposureNs))));
  lastSequence_ = sequence;
  hasFrame_ = true;
  // The texts at most 4 times a second (each change lays the status bar out again); the
  // timer writes the last ones.
  frameTextsDirty_ = true;
  if (!statusClock_.isValid() || statusClock_.elapsed() >= 250)
    flushFrameTexts();
  else if (!frameTextTimer_.isActive())
    frameTextTimer_.start(250 - static_cast<int>(statusClock_.elapsed()));
  if (!thumbnailClock_.isValid() || thumbnailClock_.elapsed() >= 1000) {
    thumbnailClock_.start();
    cameraStrip_->setThumbnail(liveCamera_, image);
  }
  emit frameAccepted();
}

void MainWindow::showLightStates(const QVector<bool>& states) {
  const bool countChanged = states.size() != lightStates_.size();
  lightStates_ = states;
  lightPanel_->setStates(states);
  rebuildLightActions(static_cast<int>(states.size()));
  if (countChanged) retranslate();
  updateLightsStatus();
}

void MainWindow::showSourceError(const QString& message) {
  sourceError_ = message;
  switchPending_ = false;
  updateLiveRegion();
  cameraView_->clear();
  cameraStrip_->setThumbnail(liveCamera_, QImage());
  meter_.reset();
  hasFrame_ = false;
  frameTextsDirty_ = false;
  retranslate();
  statusBar()->showMessage(tr("Camera failed: %1").arg(message));
}

void MainWindow::updateAnalysisActions() {
  analyseAction_->setEnabled(roiTool_->hasRoi() && !analysisRunning_ && connected_ &&
                             sourceError_.isEmpty() && !switchPending_);
  cancelAnalysisAction_->setEnabled(analysisRunning_);
}

void MainWindow::updateIncidentTexts() {
  const bool can = !incidentUser_.isEmpty() && hasAnalysis_ && lastResult_.hasVerdict() && !raising_ &&
                   !raisedThisAnalysis_;
  raiseIncidentAction_->setEnabled(can);
  if (incidentUser_.isEmpty())
    raiseIncidentAction_->setToolTip(tr("Raise incident (Ctrl+R): log in first"));
  else
    raiseIncidentAction_->setToolTip(
        tr("Raise incident (Ctrl+R): store this analysis in the incident log as %1").arg(incidentUser_));
  raiseIncidentAction_->setStatusTip(raiseIncidentAction_->toolTip());
  if (raising_)
    verdictPanel_->setIncidentText(tr("Storing the incident…"));
  else if (raisedThisAnalysis_ && lastIncidentId_ > 0)
    verdictPanel_->setIncidentText(tr("Incident #%1 raised").arg(lastIncidentId_));
  else
    verdictPanel_->setIncidentText(QString());
}

IncidentContext MainWindow::incidentContext() const {
  IncidentContext context;
  context.camera = info_.sourceName;
  return context;
}

void MainWindow::setIncidentUser(const QString& user) {
  incidentUser_ = user;
  updateIncidentTexts();
}

void MainWindow::raiseIncident() {
  if (!raiseIncidentAction_->isEnabled()) return;
  raising_ = true;
  updateIncidentTexts();
  emit incidentRequested(lastResult_, incidentContext());
}

void MainWindow::showIncidentRaised(qint64 id) {
  raising_ = false;
  raisedThisAnalysis_ = true;
  lastIncidentId_ = id;
  updateIncidentTexts();
  statusBar()->showMessage(tr("Incident #%1 raised").arg(id), 10000);
}

void MainWindow::showIncidentFailure(const QString& message) {
  raising_ = false;
  updateIncidentTexts();
  verdictPanel_->setIncidentText(tr("Not raised: %1").arg(message));
  statusBar()->showMessage(tr("Incident not raised: %1").arg(message), 15000);
}

void MainWindow::updateLiveRegion() {
  const bool usable = connected_ && sourceError_.isEmpty() && info_.lightCount >= 2;
  const QRect wanted = liveAction_->isChecked() && usable ? roiTool_->roi() : QRect();
  if (wanted == liveRegion_) return;
  liveRegion_ = wanted;
  if (wanted.isEmpty()) {
    needles_->clear();
    liveMapView_->clear();
    liveMapView_->setCaption(QString());
    mapsMeter_.reset();
    liveMapsShown_ = 0;
  }
  retranslate();
  emit liveRegionChanged(wanted);
}

void MainWindow::showLiveMap(const LiveMap& map) {
  // A map of a region given up meanwhile is dropped (but acknowledged).
  if (!liveRegion_.isEmpty() && map.roi == (liveRegion_ & QRect(QPoint(0, 0), map.frameSize))) {
    liveMapView_->setNormalMap(map.map);
    needles_->setNormalMap(map.map, map.roi.topLeft());
    mapsMeter_.addFrame(widgets::FrameRateMeter::Clock::now());
    ++liveMapsShown_;
    lastSolveMs_ = map.solveMs;
    if (mapTextClock_.isValid() && mapTextClock_.elapsed() < 250) {
      emit liveMapAccepted();
      return;
    }
    mapTextClock_.start();
    const QLocale locale;
    // One map gives no rate yet: a dash rather than "0.0".
    const QString rate = mapsMeter_.fps() > 0
                             ? tr("%1 maps/s").arg(locale.toString(mapsMeter_.fps(), 'f', 1))
                             : tr("— maps/s");
    mapsStatus_->setText(rate);
    liveMapView_->setCaption(tr("Live · region %1 × %2 · %3 % valid · %4 · solve %5 ms")
                                 .arg(map.roi.width())
                                 .arg(map.roi.height())
                                 .arg(locale.toString(100.0 * map.map.validFraction(), 'f', 0))
                                 .arg(rate)
                                 .arg(locale.toString(map.solveMs, 'f', 0)));
  }
  emit liveMapAccepted();
}

void MainWindow::showLiveMapError(const QString& message) {
  statusBar()->showMessage(tr("Live normals: %1").arg(message), 10000);
}

void MainWindow::analyse() {
  if (!roiTool_->hasRoi()) {
    statusBar()->showMessage(tr("Draw a region on the camera first"), 5000);
    return;
  }
  if (switchPending_) {
    statusBar()->showMessage(tr("Another camera is being made live: draw the region on its picture"), 5000);
    return;
  }
  if (analysisRunning_) return;
  emit analysisRequested(roiTool_->roi());
}

void MainWindow::showAnalysisStarted() {
  analysisRunning_ = true;
  analysisProgress_->setValue(0);
  analysisProgress_->show();
  cancelButton_->show();
  verdictPanel_->showPending();
  updateAnalysisActions();
}

void MainWindow::showAnalysisProgress(double fraction, const QString& text) {
  analysisProgress_->setValue(qRound(100.0 * fraction));
  analysisProgress_->setFormat(text);
  statusBar()->showMessage(text);
}

void MainWindow::updateAnalysisTexts() {
  const AnalysisResult& result = lastResult_;
  const QLocale locale;
  normalMapView_->setCaption(
      tr("Region %1 × %2 at (%3, %4) · %5 % valid · capture %6 ms, normals %7 ms")
          .arg(result.roi.width())
          .arg(result.roi.height())
          .arg(result.roi.x())
          .arg(result.roi.y())
          .arg(locale.toString(100.0 * result.validFraction, 'f', 0))
          .arg(locale.toString(result.captureMs, 'f', 0))
          .arg(locale.toString(result.solveMs, 'f', 0)));
  // The verdict panel and its charts retranslate themselves; only this window's own text
  // about a missing profile is set again here.
  if (result.hasVerdict() && profileSetOf(result).isEmpty())
    verdictPanel_->showNoProfile(tr("No profile: too few measured pixels across the item."));
}

void MainWindow::showAnalysisResult(const AnalysisResult& result) {
  analysisRunning_ = false;
  hasAnalysis_ = true;
  lastResult_ = result;
  raisedThisAnalysis_ = false;
  lastAnalysisError_.clear();
  analysisProgress_->hide();
  cancelButton_->hide();
  normalMapView_->setNormalMap(result.map);
  // The charts are built once per result (updateAnalysisTexts() runs on every retranslate).
  if (result.hasVerdict()) {
    verdictPanel_->showVerdict(verdictAccountOf(*result.analysis), distancesOf(result), result.objectTreeProblem);
    const widgets::ProfileSet profiles = profileSetOf(result);
    if (!profiles.isEmpty()) verdictPanel_->setProfiles(profiles);
  }
  updateAnalysisTexts();
  const QLocale locale;
  statusBar()->showMessage(tr("Analysis done: %1 % of the region measured")
                               .arg(locale.toString(100.0 * result.validFraction, 'f', 0)),
                           8000);
  updateAnalysisActions();
  updateIncidentTexts();
  emit analysisShown(true);
}

void MainWindow::showAnalysisFailure(const QString& message, bool cancelled) {
  analysisRunning_ = false;
  analysisProgress_->hide();
  cancelButton_->hide();
  if (!cancelled) {
    hasAnalysis_ = false;
    lastResult_ = {};
    raisedThisAnalysis_ = false;
    updateIncidentTexts();
    lastAnalysisError_ = message;
    normalMapView_->clear();
    normalMapView_->setCaption(QString());
    normalMapView_->setPlaceholder(message);
    verdictPanel_->showFailure(message);
  } else if (!hasAnalysis_) {
    verdictPanel_->clear();
  }
  statusBar()->showMessage(message, 15000);
  updateAnalysisActions();
  emit analysisShown(false);
}

void MainWindow::showLightError(const QString& message) {
  statusBar()->showMessage(tr("Lights: %1").arg(message), 10000);
}

bool MainWindow::restoreSettings(const QSettings& settings) {
  const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
  const QByteArray state = settings.value(kStateKey).toByteArray();
  const bool geometryOk = !geometry.isEmpty() && restoreGeometry(geometry);
  if (!geometryOk) resize(defaultSize());
  const bool stateOk = !state.isEmpty() && restoreState(state, kStateVersion);
  sceneOverlays_->restoreSettings(settings, needlesAction_);
  return geometryOk && stateOk;
}

void MainWindow::saveSettings(QSettings& settings) const {
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState(kStateVersion));
  sceneOverlays_->saveSettings(settings, needlesAction_);
}

QImage MainWindow::screenshot() { return grab().toImage(); }

bool MainWindow::saveScreenshot(const QString& path, QString* error) {
  const QImage image = screenshot();
  QImageWriter writer(path);
  if (writer.format().isEmpty()) writer.setFormat("png");
  if (image.isNull() || !writer.write(image)) {
    if (error)
      *error = tr("cannot write the screenshot to %1: %2")
                   .arg(QDir::toNativeSeparators(path), writer.errorString());
    return false;
  }
  return true;
}

void MainWindow::saveScreenshotInteractively() {
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::PicturesLocation);
  const QString name =
      QStringLiteral("vigil-%1.png")
          .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save screenshot"), QDir(folder).filePath(name), tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  QString error;
  if (saveScreenshot(path, &error))
    statusBar()->showMessage(tr("Screenshot saved to %1").arg(QDir::toNativeSeparators(path)),
                             5000);
  else
    QMessageBox::warning(this, tr("Save screenshot"), error);
}

void MainWindow::about() {
  QMessageBox::about(
      this, tr("About Vigil"),
      tr("<h3>Vigil %1</h3>"
         "<p>The CCTV control room workstation: the live camera, its lights and, soon, "
         "the analyses of what people carry.</p>"
         "<p>Connected to: %2</p>")
          .arg(QString::fromLatin1(vigil::versionString()),
               connected_ ? displayName(info_.sourceName).toHtmlEscaped() : tr("nothing")));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (savesSettingsOnClose_) {
    QSettings settings;
    saveSettings(settings);
  }
  event->accept();
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && fileMenu_) retranslate();
  if (event->type() == QEvent::WindowStateChange && fullScreenAction_) {
    const QSignalBlocker blocker(fullScreenAction_);
    fullScreenAction_->setChecked(isFullScreen());
  }
  QMainWindow::changeEvent(event);
}

}  // namespace vigil::gui
