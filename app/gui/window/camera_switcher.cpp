#include "window/camera_switcher.h"

#include "analysis/analysis_controller.h"
#include "window/display_name.h"
#include "window/status_fields.h"
#include "vigil/widgets/camera/camera_strip.h"

#include <QAction>
#include <QDockWidget>
#include <QKeySequence>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>

#include <algorithm>

namespace vigil::gui {

CameraSwitcher::CameraSwitcher(QMainWindow* window, const StatusFields* status,
                               const AnalysisController* analysis)
    : QObject(window), status_(status), analysis_(analysis) {
  strip_ = new widgets::CameraStrip;
  strip_->setObjectName(QStringLiteral("cameraStrip"));
  connect(strip_, &widgets::CameraStrip::cameraRequested, this, &CameraSwitcher::requestCamera);
  dock_ = new QDockWidget(window);
  dock_->setObjectName(QStringLiteral("camerasDock"));
  dock_->setWidget(strip_);
  // Stacked beside the picture by default; side by side when docked above or below it.
  strip_->setOrientation(Qt::Vertical);
  connect(dock_, &QDockWidget::dockLocationChanged, this, [this](Qt::DockWidgetArea area) {
    strip_->setOrientation(area == Qt::TopDockWidgetArea || area == Qt::BottomDockWidgetArea
                               ? Qt::Horizontal : Qt::Vertical);
  });
  menu_ = new QMenu(window);
  menu_->setObjectName(QStringLiteral("camerasMenu"));
  connect(status_, &StatusFields::frameTextsShown, this, &CameraSwitcher::updateHealth);
}

void CameraSwitcher::showCameras(const widgets::StationInfo& info) {
  setSwitchPending(false);
  names_ = info.cameras.isEmpty() ? QStringList{info.sourceName} : info.cameras;
  for (int k = 0; k < names_.size(); ++k) {
    if (k >= strip_->cameraCount()) {
      strip_->addCamera(displayName(names_[k]));
      if (k != info.cameraIndex) strip_->setHealth(k, tr("waiting for a preview"), true);
    } else {
      strip_->setCameraName(k, displayName(names_[k]));
    }
  }
  if (liveCamera_ != info.cameraIndex && liveCamera_ < strip_->cameraCount())
    strip_->setHealth(liveCamera_, tr("preview"), true);
  liveCamera_ = std::clamp(info.cameraIndex, 0, strip_->cameraCount() - 1);
  // Alt+1 … Alt+9 (Ctrl+digit are the lights).
  while (actions_.size() < names_.size()) {
    const int k = static_cast<int>(actions_.size());
    auto* action = new QAction(this);
    action->setCheckable(true);
    if (k < 9) action->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_1 + k)));
    connect(action, &QAction::triggered, this, [this, k] { requestCamera(k); });
    menu_->addAction(action);
    actions_.push_back(action);
  }
  showLiveCamera();
  showActionTexts();
  updateHealth();
}

void CameraSwitcher::requestCamera(int camera) {
  // The strip and the menu go on showing the live camera until the worker reports another.
  showLiveCamera();
  if (camera == liveCamera_ || camera < 0 || camera >= strip_->cameraCount()) return;
  if (analysis_->running()) {
    emit message(tr("An analysis is running: pick the camera again once it has finished"), 5000);
    return;
  }
  if (camera < names_.size()) emit message(tr("Switching to %1…").arg(displayName(names_[camera])), 3000);
  // Until the new camera is live, the region still lies on the old one's picture.
  setSwitchPending(true);
  emit cameraSwitchRequested(camera);
}

void CameraSwitcher::showSwitchRefused(const QString& reason) {
  setSwitchPending(false);
  showLiveCamera();
  emit message(tr("The camera stays: %1").arg(reason), 8000);
}

void CameraSwitcher::showPreview(int camera, const QImage& image) {
  if (camera < 0 || camera >= strip_->cameraCount() || camera == liveCamera_) return;
  strip_->setThumbnail(camera, image);
  if (offline_.contains(camera)) return;
  strip_->setHealth(camera, image.isNull() ? tr("no preview") : tr("preview"), !image.isNull());
}

void CameraSwitcher::showCameraHealth(int camera, const QString& text, bool healthy) {
  if (camera < 0 || camera >= strip_->cameraCount()) return;
  if (healthy) {
    if (offline_.remove(camera) && camera == liveCamera_) updateHealth();
    return;
  }
  offline_[camera] = text;
  strip_->setHealth(camera, text, false);
}

void CameraSwitcher::showLiveFrame(const QImage& image) {
  if (thumbnailClock_.isValid() && thumbnailClock_.elapsed() < 1000) return;
  thumbnailClock_.start();
  strip_->setThumbnail(liveCamera_, image);
}

void CameraSwitcher::showSourceFailed() {
  setSwitchPending(false);
  strip_->setThumbnail(liveCamera_, QImage());
  updateHealth();
}

void CameraSwitcher::retranslate() {
  menu_->setTitle(tr("Live c&amera"));
  dock_->setWindowTitle(tr("Cameras"));
  dock_->toggleViewAction()->setText(tr("&Cameras strip"));
  showActionTexts();
  updateHealth();
}

void CameraSwitcher::setSwitchPending(bool pending) {
  if (pending == switchPending_) return;
  switchPending_ = pending;
  emit switchPendingChanged();
}

void CameraSwitcher::showLiveCamera() {
  strip_->setCurrent(liveCamera_);
  for (int k = 0; k < actions_.size(); ++k) actions_[k]->setChecked(k == liveCamera_);
}

void CameraSwitcher::showActionTexts() {
  for (int k = 0; k < actions_.size() && k < names_.size(); ++k)
    actions_[k]->setText(tr("Camera &%1: %2").arg(k + 1).arg(displayName(names_[k])));
}

void CameraSwitcher::updateHealth() const {
  if (strip_->cameraCount() == 0) return;
  const QLocale locale;
  if (offline_.contains(liveCamera_))
    strip_->setHealth(liveCamera_, offline_.value(liveCamera_), false);
  else if (!status_->sourceError().isEmpty())
    strip_->setHealth(liveCamera_, tr("failed: %1").arg(status_->sourceError()), false);
  else if (!status_->connected())
    strip_->setHealth(liveCamera_, tr("connecting…"), true);
  else if (!status_->hasFrame())
    strip_->setHealth(liveCamera_, tr("no picture yet"), true);
  else
    strip_->setHealth(liveCamera_, tr("OK · %1 fps").arg(locale.toString(status_->fps(), 'f', 1)), true);
}

}  // namespace vigil::gui
