#include "commissioning_window.h"

#include "calibration_tab.h"
#include "camera_lights_tab.h"
#include "station_document.h"
#include "depth_tab.h"
#include "vigil/hw/depth_source.h"
#include "vigil/hw/station/rig.h"
#include "vp_check.h"
#include "zone_editor.h"
#include "zones_file.h"

#include "vigil/widgets/commissioning/line_tool.h"

#include <QEvent>
#include <QFileInfo>

#include <algorithm>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>

namespace vigil::gui {

CommissioningWindow::CommissioningWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
  setObjectName(QStringLiteral("commissioningWindow"));
  tabs_ = new QTabWidget(this);
  zones_ = new ZoneEditor(tabs_);
  vps_ = new VpCheck(tabs_);
  calibration_ = new CalibrationTab(tabs_);
  cameraLights_ = new CameraLightsTab(tabs_);
  tabs_->addTab(cameraLights_, QString());  // the technician's first step
  tabs_->addTab(zones_, QString());
  tabs_->addTab(vps_, QString());
  tabs_->addTab(calibration_, QString());
  depth_ = new DepthTab(tabs_);
  tabs_->addTab(depth_, QString());
  undoButton_ = new QPushButton(this);
  redoButton_ = new QPushButton(this);
  saveButton_ = new QPushButton(this);
  saveButton_->setObjectName(QStringLiteral("saveStation"));
  stationStatus_ = new QLabel(this);
  stationStatus_->setObjectName(QStringLiteral("stationStatus"));
  stationStatus_->setWordWrap(true);
  auto* bar = new QHBoxLayout;
  bar->addWidget(stationStatus_, 1);
  bar->addWidget(undoButton_);
  bar->addWidget(redoButton_);
  bar->addWidget(saveButton_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(tabs_);
  layout->addLayout(bar);
  // The Depth tab checks the planes against the VPs the VP check detected.
  connect(vps_, &VpCheck::detectionReady, depth_, [this] {
    const std::optional<VpResult>& d = vps_->detection();
    if (!d || !d->focal) return;
    Eigen::Matrix3d K;
    K << *d->focal, 0, (d->width - 1) / 2.0, 0, *d->focal, (d->height - 1) / 2.0, 0, 0, 1;
    depth_->setColourCalibration(K, d->vps);
  });
  connect(zones_, &ZoneEditor::saved, this, &CommissioningWindow::zonesSavedInEditor);
  // The calibration works on the VP check's picture and its detection.
  connect(vps_, &VpCheck::detectionReady, this, [this] {
    if (vps_->detection()) calibration_->setPicture(vps_->picture(), vps_->detection()->vps);
  });
  // The point where the technician's lines meet (the check recomputes first: connected first).
  connect(vps_->lineTool(), &widgets::LineTool::linesChanged, this, [this] {
    calibration_->setManualVp(vps_->check() ? std::optional<VanishingPoint>(vps_->check()->manual.vp) : std::nullopt);
  });
  connect(undoButton_, &QPushButton::clicked, this, [this] {
    if (document_) document_->undoStack()->undo();
  });
  connect(redoButton_, &QPushButton::clicked, this, [this] {
    if (document_) document_->undoStack()->redo();
  });
  connect(saveButton_, &QPushButton::clicked, this, &CommissioningWindow::saveStation);
  resize(1400, 850);
  retranslate();
}

void CommissioningWindow::retranslate() {
  tabs_->setTabText(tabs_->indexOf(cameraLights_), tr("&Camera && lights"));
  tabs_->setTabText(tabs_->indexOf(zones_), tr("Danger &zones"));
  tabs_->setTabText(tabs_->indexOf(vps_), tr("&Vanishing points"));
  tabs_->setTabText(tabs_->indexOf(calibration_), tr("Ca&libration"));
  undoButton_->setText(tr("&Undo"));
  redoButton_->setText(tr("&Redo"));
  saveButton_->setText(tr("&Save station"));
  saveButton_->setToolTip(tr("Write the station file; every change goes into the audit trail"));
  tabs_->setTabText(tabs_->indexOf(depth_), tr("&Depth"));
  setWindowTitle(camera_.isEmpty() ? tr("Vigil — commissioning") : tr("Vigil — commissioning %1").arg(camera_));
  updateStationBar();
}

void CommissioningWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void CommissioningWindow::setCamera(const QString& camera, const QString& zonesFile, const QString& checkLog) {
  if (camera == camera_ && zonesFile.isEmpty() && checkLog.isEmpty()) return;
  camera_ = camera;
  zonesFileGiven_ = !zonesFile.isEmpty();
  zones_->setCamera(camera, zonesFile);
  vps_->setCamera(camera, checkLog);
  retranslate();
}

void CommissioningWindow::setStation(StationDocument* document, int camera) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  if (document_) disconnect(document_->undoStack(), nullptr, this, nullptr);
  document_ = document;
  stationCamera_ = document && camera >= 0 && camera < document->cameraCount() ? camera : -1;
  stationMessage_.clear();
  stationError_ = false;
  calibration_->setStation(document, camera);
  cameraLights_->setStation(document, camera);
  // The camera's depth sensor, from the station file, for the Depth tab.
  if (document && camera >= 0 && camera < document->cameraCount()) {
    const hw::CameraConfig& c = document->camera(camera);
    if (!c.depth) {
      depth_->setDepthSourceProblem(tr("This camera has no depth sensor in the station file."));
    } else {
      try {
        depth_->setDepthSource(std::shared_ptr<hw::DepthSource>(hw::openCameraDepth(c)));
      } catch (const std::exception& e) {
        depth_->setDepthSourceProblem(tr("The depth sensor cannot be opened: %1").arg(QString::fromStdString(e.what())));
      }
    }
  }
  if (document_) {
    auto refresh = [this] { updateStationBar(); };
    connect(document_->undoStack(), &QUndoStack::indexChanged, this, refresh);
    connect(document_, &StationDocument::reset, this, refresh);
    connect(document_, &StationDocument::saveFailed, this, [this](const QString& message) {
      stationMessage_ = message;
      stationError_ = true;
      updateStationBar();
    });
  }
  useStationZones();
  updateStationBar();
}

void CommissioningWindow::useStationZones() {
  if (zonesFileGiven_ || !document_ || stationCamera_ < 0) return;
  const hw::CameraConfig& c = document_->camera(stationCamera_);
  const ZonesLocation where = zonesLocation(document_->config(), c);
  const QString name = QString::fromStdString(c.name);
  // Opened again on the same camera and file: the zones being edited stay.
  if (zones_->camera() == name && zones_->filePath() == where.file && zones_->saveFilePath() == where.saveFile) return;
  camera_ = name;
  zones_->setCamera(name, where.file, where.saveFile);
  retranslate();
}

void CommissioningWindow::zonesSavedInEditor(const QString& file) {
  if (!zonesFileGiven_ && document_ && stationCamera_ >= 0) {
    const hw::CameraConfig& c = document_->camera(stationCamera_);
    const ZonesLocation where = zonesLocation(document_->config(), c);
    // The first save of a camera that names no zones file: the station file names it now.
    if (!where.named && !where.toRecord.isEmpty() && QFileInfo(file) == QFileInfo(where.saveFile)) {
      if (document_->recordZonesFile(stationCamera_, where.toRecord.toStdString())) {
        stationMessage_ = tr("The station file now names the zones file %1.").arg(where.toRecord);
        stationError_ = false;
      }
      // A failure is in the bar already (saveFailed); the change waits for Save station.
      updateStationBar();
    }
  }
  emit zonesSaved(camera_, file);
}

void CommissioningWindow::saveStation() {
  if (!document_) return;
  if (document_->save()) {
    stationMessage_ = tr("Saved %1.").arg(document_->path());
    stationError_ = false;
  }
  updateStationBar();
}

void CommissioningWindow::updateStationBar() {
  const bool open = document_ != nullptr;
  undoButton_->setEnabled(open && document_->undoStack()->canUndo());
  redoButton_->setEnabled(open && document_->undoStack()->canRedo());
  saveButton_->setEnabled(open && (document_->isModified() || !document_->unrecorded().empty()));
  undoButton_->setToolTip(open && document_->undoStack()->canUndo() ? tr("Undo %1").arg(document_->undoStack()->undoText())
                                                                    : QString());
  redoButton_->setToolTip(open && document_->undoStack()->canRedo() ? tr("Redo %1").arg(document_->undoStack()->redoText())
                                                                    : QString());
  QString text;
  if (!open) {
    text = tr("No station file open: the calibration cannot be stored.");
  } else {
    // A change finer than the audit's words still counts as one.
    const int changes = std::max(static_cast<int>(document_->changesSinceSave().size()), document_->isModified() ? 1 : 0);
    text = changes ? tr("%n unsaved change(s) to the station.", nullptr, changes) : tr("The station is saved.");
    if (!stationMessage_.isEmpty()) text = stationMessage_ + u' ' + text;
  }
  stationStatus_->setText(text);
  stationStatus_->setStyleSheet(stationError_ ? QStringLiteral("color: #ff6b6b;") : QString());
}

void CommissioningWindow::setTechnician(const QString& name) {
  vps_->setTechnician(name);
  calibration_->setTechnician(name);
}

void CommissioningWindow::showLiveFrame(const QImage& frame) {
  // Each keeps the latest frame for "Take picture"; only the shown tab repaints it.
  zones_->showLiveFrame(frame);
  vps_->showLiveFrame(frame);
  calibration_->showLiveFrame(frame);
}

}  // namespace vigil::gui
