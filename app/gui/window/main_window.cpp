#include "window/main_window.h"

#include "window/display_name.h"
#include "vigil/core/version.h"
#include "vigil/widgets/camera/camera_strip.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/station/light_panel.h"
#include "vigil/widgets/analysis/normal_map_view.h"
#include "vigil/widgets/tools/roi_tool.h"
#include "vigil/widgets/analysis/verdict_panel.h"
#include "vigil/widgets/alarms/zone_alarm_list.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QScrollArea>
#include <QFileDialog>
#include <QImageWriter>
#include <QKeySequence>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QSettings>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

namespace vigil::gui {

const QString MainWindow::kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString MainWindow::kStateKey = QStringLiteral("mainWindow/state");

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  cameraView_ = new widgets::CameraView(this);
  cameraView_->setObjectName(QStringLiteral("cameraView"));
  setCentralWidget(cameraView_);
  roiTool_ = new widgets::RoiTool(cameraView_, this);
  connect(roiTool_, &widgets::RoiTool::messageEmitted, this,
          [this](const QString& message) { showMessage(message, 5000); });
  // The needles go over the picture first, the scene overlays over them.
  liveNormals_ = new LiveNormalsDock(this, cameraView_);
  sceneOverlays_ = new SceneOverlays(cameraView_, this);
  connect(sceneOverlays_, &SceneOverlays::message, this, &MainWindow::showMessage);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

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
  // Scrolled: its rows (source, calibration...) never make the window's minimum taller.
  auto* stationScroll = new QScrollArea;
  stationScroll->setWidgetResizable(true);
  stationScroll->setFrameShape(QFrame::NoFrame);
  stationScroll->setWidget(stationPanel_);
  stationDock_->setWidget(stationScroll);
  splitDockWidget(lightsDock_, stationDock_, Qt::Vertical);
  // The zone alarms share the station's place, in front: a night shift watches them.
  alarmsDock_ = new QDockWidget(this);
  alarmsDock_->setObjectName(QStringLiteral("alarmsDock"));
  alarmsDock_->setWidget(sceneOverlays_->alarmList());

  normalMapView_ = new widgets::NormalMapView;
  mapsDock_ = new QDockWidget(this);
  mapsDock_->setObjectName(QStringLiteral("mapsDock"));
  mapsDock_->setWidget(normalMapView_);

  // The rooms: the status fields first (the others read the live source from them).
  status_ = new StatusFields(this);
  analysis_ = new AnalysisController(this, cameraView_, roiTool_, normalMapView_, verdictPanel_, status_);
  cameras_ = new CameraSwitcher(this, status_, analysis_);
  analysis_->setCameraSwitcher(cameras_);
  connect(roiTool_, &widgets::RoiTool::roiChanged, this, [this] {
    analysis_->updateActions();
    updateLiveRegion();
  });
  connect(analysis_, &AnalysisController::message, this, &MainWindow::showMessage);
  connect(analysis_, &AnalysisController::analysisRequested, this, &MainWindow::analysisRequested);
  connect(analysis_, &AnalysisController::analysisCancelRequested, this,
          &MainWindow::analysisCancelRequested);
  connect(analysis_, &AnalysisController::analysisShown, this, &MainWindow::analysisShown);
  connect(analysis_, &AnalysisController::incidentRequested, this, &MainWindow::incidentRequested);
  connect(cameras_, &CameraSwitcher::message, this, &MainWindow::showMessage);
  connect(cameras_, &CameraSwitcher::cameraSwitchRequested, this, &MainWindow::cameraSwitchRequested);
  connect(liveNormals_, &LiveNormalsDock::message, this, &MainWindow::showMessage);
  connect(liveNormals_, &LiveNormalsDock::liveRegionChanged, this, &MainWindow::liveRegionChanged);
  connect(liveNormals_, &LiveNormalsDock::mapAccepted, this, &MainWindow::liveMapAccepted);

  // The cameras' strip: stacked beside the picture by default, where a 4:3 picture leaves
  // room on a wide screen. The station's details share a tab with the zone alarms, which
  // stay in front: the night shift watches the alarms.
  addDockWidget(Qt::LeftDockWidgetArea, cameras_->dock());
  tabifyDockWidget(stationDock_, alarmsDock_);
  // Every camera's health beside them (a camera going dark can be tampering).
  healthTable_ = new widgets::CameraHealthTable;
  healthDock_ = new QDockWidget(this);
  healthDock_->setObjectName(QStringLiteral("cameraHealthDock"));
  healthDock_->setWidget(healthTable_);
  tabifyDockWidget(alarmsDock_, healthDock_);
  healthRefresh_.setSingleShot(true);
  healthRefresh_.setInterval(1000);
  connect(&healthRefresh_, &QTimer::timeout, this, [this] { healthTable_->showHealth(healths_); });
  connect(healthDock_, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible) healthTable_->showHealth(healths_);
  });
  alarmsDock_->raise();

  addDockWidget(Qt::BottomDockWidgetArea, liveNormals_->dock());
  splitDockWidget(liveNormals_->dock(), mapsDock_, Qt::Horizontal);
  // The analysed region in 3D beside its maps.
  cloudDock_ = new AnalysisCloudDock(this);
  splitDockWidget(mapsDock_, cloudDock_->dock(), Qt::Horizontal);

  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  resizeDocks({verdictDock_}, {470}, Qt::Horizontal);  // room for the profile legend
  resizeDocks({verdictDock_, lightsDock_, stationDock_}, {560, 120, 200}, Qt::Vertical);
  resizeDocks({liveNormals_->dock(), mapsDock_, cloudDock_->dock()}, {420, 420, 360}, Qt::Horizontal);
  resizeDocks({liveNormals_->dock()}, {280}, Qt::Vertical);
}

void MainWindow::createActions() {
  openStationAction_ = new QAction(this);
  openStationAction_->setShortcut(QKeySequence::Open);
  connect(openStationAction_, &QAction::triggered, this, &MainWindow::openStationRequested);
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


  aboutAction_ = new QAction(this);
  aboutAction_->setMenuRole(QAction::AboutRole);
  connect(aboutAction_, &QAction::triggered, this, &MainWindow::about);
  aboutQtAction_ = new QAction(this);
  aboutQtAction_->setMenuRole(QAction::AboutQtRole);
  connect(aboutQtAction_, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus() {
  fileMenu_ = menuBar()->addMenu(QString());
  fileMenu_->addAction(openStationAction_);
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
  viewMenu_->addAction(healthDock_->toggleViewAction());
  viewMenu_->addAction(mapsDock_->toggleViewAction());
  viewMenu_->addAction(cloudDock_->dock()->toggleViewAction());
  viewMenu_->addAction(verdictDock_->toggleViewAction());
  viewMenu_->addAction(liveNormals_->dock()->toggleViewAction());
  viewMenu_->addAction(alarmsDock_->toggleViewAction());
  viewMenu_->addAction(cameras_->dock()->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addMenu(cameras_->menu());
  overlaysMenu_ = viewMenu_->addMenu(QString());
  overlaysMenu_->setObjectName(QStringLiteral("overlaysMenu"));
  overlaysMenu_->addAction(liveNormals_->needlesAction());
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
  analysisMenu_->addAction(analyseAction());
  analysisMenu_->addAction(cancelAnalysisAction());
  analysisMenu_->addAction(raiseIncidentAction());
  analysisMenu_->addSeparator();
  analysisMenu_->addAction(liveAction());

  operatorToolBar_ = addToolBar(QString());
  operatorToolBar_->setObjectName(QStringLiteral("operatorToolBar"));
  operatorToolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  operatorToolBar_->addAction(analyseAction());
  operatorToolBar_->addAction(cancelAnalysisAction());
  operatorToolBar_->addAction(raiseIncidentAction());
  operatorToolBar_->addAction(liveAction());
  operatorToolBar_->addSeparator();
  operatorToolBar_->addAction(undoAction_);
  operatorToolBar_->addAction(redoAction_);

  helpMenu_ = menuBar()->addMenu(QString());
  helpMenu_->addAction(aboutAction_);
  helpMenu_->addAction(aboutQtAction_);
}

void MainWindow::createStatusBar() {
  statusBar()->addPermanentWidget(analysis_->progressBar());
  statusBar()->addPermanentWidget(analysis_->cancelButton());
  for (QLabel* label : {sceneOverlays_->zoneStatusLabel(), status_->sourceLabel(), status_->fpsLabel(),
                        liveNormals_->statusLabel(), status_->frameLabel(), status_->lightsLabel()}) {
    label->setContentsMargins(6, 0, 6, 0);
    statusBar()->addPermanentWidget(label);
  }
}

void MainWindow::showMessage(const QString& text, int timeoutMs) { statusBar()->showMessage(text, timeoutMs); }

void MainWindow::retranslate() {
  textSize_->retranslate();
  fileMenu_->setTitle(tr("&File"));
  editMenu_->setTitle(tr("&Edit"));
  viewMenu_->setTitle(tr("&View"));
  analysisMenu_->setTitle(tr("&Analysis"));
  lightsMenu_->setTitle(tr("&Lights"));
  helpMenu_->setTitle(tr("&Help"));

  openStationAction_->setText(tr("&Open station…"));
  openStationAction_->setStatusTip(tr("Open another station configuration (its cameras, lights and calibration)"));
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
  operatorToolBar_->setWindowTitle(tr("Operator"));
  mapsDock_->setWindowTitle(tr("Analysis maps"));
  overlaysMenu_->setTitle(tr("&Overlays"));
  sceneOverlays_->retranslate();
  alarmsDock_->setWindowTitle(tr("Zone alarms"));
  alarmsDock_->toggleViewAction()->setText(tr("&Zone alarms panel"));
  verdictDock_->setWindowTitle(tr("Verdict"));
  mapsDock_->toggleViewAction()->setText(tr("A&nalysis maps panel"));
  verdictDock_->toggleViewAction()->setText(tr("&Verdict panel"));
  aboutAction_->setText(tr("&About Vigil"));
  aboutQtAction_->setText(tr("About &Qt"));

  lightsDock_->setWindowTitle(tr("Lights"));
  stationDock_->setWindowTitle(tr("Station"));
  healthDock_->setWindowTitle(tr("Camera health"));
  lightsDock_->toggleViewAction()->setText(tr("&Lights panel"));
  stationDock_->toggleViewAction()->setText(tr("&Station panel"));
  healthDock_->toggleViewAction()->setText(tr("Camera &health panel"));
  for (int k = 0; k < lightActions_.size(); ++k) lightActions_[k]->setText(tr("Light &%1").arg(k + 1));
  updateTitle();

  analysis_->retranslate();
  liveNormals_->retranslate();
  cloudDock_->retranslate();
  cameras_->retranslate();
  status_->retranslate();
}

void MainWindow::requestCamera(int camera) { cameras_->requestCamera(camera); }

void MainWindow::showCameraSwitchRefused(const QString& reason) { cameras_->showSwitchRefused(reason); }

void MainWindow::showZonesChoice(const QString&, const QString& summary, const QString& problem) {
  stationPanel_->setZonesText(summary, !problem.isEmpty());
  if (!problem.isEmpty()) showMessage(problem, 0);
}

void MainWindow::showPreview(int camera, const QImage& image) { cameras_->showPreview(camera, image); }

void MainWindow::showCameraHealthRecord(int camera, const hw::CameraHealth& health) {
  if (camera < 0 || camera > 64) return;
  if (static_cast<int>(healths_.size()) <= camera) healths_.resize(static_cast<std::size_t>(camera) + 1);
  healths_[static_cast<std::size_t>(camera)] = health;
  // Shown once a second, and only while the dock is in view: with sixteen cameras the
  // records arrive thirty times a second, and a table rebuilt for each would cost the GUI
  // thread a layout every time.
  if (healthDock_->isVisible() && !healthRefresh_.isActive()) healthRefresh_.start();
}

void MainWindow::showCameraHealth(int camera, const QString& text, bool healthy) {
  cameras_->showCameraHealth(camera, text, healthy);
}

void MainWindow::updateTitle() {
  if (status_->connected())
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

QString MainWindow::statusText(const QString& key) const {
  if (key == QLatin1String("maps")) return liveNormals_->statusLabel()->text();
  return status_->text(key);
}

void MainWindow::showStation(const widgets::StationInfo& info) {
  const bool otherCamera = status_->connected() && info.sourceName != info_.sourceName;
  info_ = info;
  status_->showConnected(info.sourceName, info.calibrated);
  if (otherCamera) {
    // The region, the live maps and the overlays belong to the camera before.
    roiTool_->clearRoi();
    cloudDock_->clear();
    sceneOverlays_->forgetScene();
    status_->forgetFrames();
  }
  roiTool_->setCameraId(info.sourceName);
  widgets::StationInfo shown = info;
  shown.sourceName = displayName(info.sourceName);
  shown.scene = displayName(info.scene);
  stationPanel_->setInfo(shown);
  cameras_->showCameras(info);
  showMessage(tr("Connected to %1").arg(shown.sourceName), 5000);
  updateTitle();
  analysis_->updateActions();
  updateLiveRegion();
}

void MainWindow::showFrame(const QImage& image, quint64 sequence, qint64 exposureNs) {
  cameraView_->setImage(image);
  status_->addFrame(sequence, exposureNs);
  cameras_->showLiveFrame(image);
  emit frameAccepted();
}

void MainWindow::showLightStates(const QVector<bool>& states) {
  lightStates_ = states;
  lightPanel_->setStates(states);
  rebuildLightActions(static_cast<int>(states.size()));
  status_->showLightStates(states);
}

void MainWindow::showSourceError(const QString& message) {
  status_->showSourceFailed(message);
  cameras_->showSourceFailed();
  updateLiveRegion();
  analysis_->updateActions();
  cameraView_->clear();
  showMessage(tr("Camera failed: %1").arg(message), 0);
}

void MainWindow::setIncidentUser(const QString& user) { analysis_->setIncidentUser(user); }

void MainWindow::raiseIncident() { analysis_->raiseIncident(); }

void MainWindow::showIncidentRaised(qint64 id) { analysis_->showIncidentRaised(id); }

void MainWindow::showIncidentFailure(const QString& message) { analysis_->showIncidentFailure(message); }

void MainWindow::updateLiveRegion() {
  liveNormals_->setRegion(roiTool_->roi(), status_->sourceUsable() && info_.lightCount >= 2);
}

void MainWindow::showLiveMap(const LiveMap& map) { liveNormals_->showMap(map); }

void MainWindow::showLiveMapError(const QString& message) { liveNormals_->showError(message); }

void MainWindow::analyse() { analysis_->analyse(); }

void MainWindow::showAnalysisStarted() { analysis_->showStarted(); }

void MainWindow::showAnalysisProgress(double fraction, const QString& text) {
  analysis_->showProgress(fraction, text);
}

void MainWindow::showAnalysisResult(const AnalysisResult& result) {
  analysis_->showResult(result);
  cloudDock_->showResult(result);
}

void MainWindow::showAnalysisFailure(const QString& message, bool cancelled) {
  analysis_->showFailure(message, cancelled);
}

void MainWindow::showNothingToAnalyse(const QString& message) { analysis_->showNothingToAnalyse(message); }

void MainWindow::showLightError(const QString& message) {
  showMessage(tr("Lights: %1").arg(message), 10000);
}

bool MainWindow::restoreSettings(const QSettings& settings) {
  const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
  const QByteArray state = settings.value(kStateKey).toByteArray();
  const bool geometryOk = !geometry.isEmpty() && restoreGeometry(geometry);
  if (!geometryOk) resize(defaultSize());
  const bool stateOk = !state.isEmpty() && restoreState(state, kStateVersion);
  sceneOverlays_->restoreSettings(settings, liveNormals_->needlesAction());
  return geometryOk && stateOk;
}

void MainWindow::saveSettings(QSettings& settings) const {
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState(kStateVersion));
  sceneOverlays_->saveSettings(settings, liveNormals_->needlesAction());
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
               status_->connected() ? displayName(info_.sourceName).toHtmlEscaped() : tr("nothing")));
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
