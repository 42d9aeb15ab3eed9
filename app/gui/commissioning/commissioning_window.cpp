#include "commissioning_window.h"

#include "depth_tab.h"
#include "vp_check.h"
#include "zone_editor.h"

#include <QEvent>
#include <QTabWidget>
#include <QVBoxLayout>

namespace vigil::gui {

CommissioningWindow::CommissioningWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
  setObjectName(QStringLiteral("commissioningWindow"));
  tabs_ = new QTabWidget(this);
  zones_ = new ZoneEditor(tabs_);
  vps_ = new VpCheck(tabs_);
  tabs_->addTab(zones_, QString());
  tabs_->addTab(vps_, QString());
  depth_ = new DepthTab(tabs_);
  tabs_->addTab(depth_, QString());
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(tabs_);
  // The Depth tab checks the planes against the VPs the VP check detected.
  connect(vps_, &VpCheck::detectionReady, depth_, [this] {
    const std::optional<VpResult>& d = vps_->detection();
    if (!d || !d->focal) return;
    Eigen::Matrix3d K;
    K << *d->focal, 0, (d->width - 1) / 2.0, 0, *d->focal, (d->height - 1) / 2.0, 0, 0, 1;
    depth_->setColourCalibration(K, d->vps);
  });
  connect(zones_, &ZoneEditor::saved, this, [this](const QString& file) { emit zonesSaved(camera_, file); });
  resize(1400, 850);
  retranslate();
}

void CommissioningWindow::retranslate() {
  tabs_->setTabText(0, tr("Danger &zones"));
  tabs_->setTabText(1, tr("&Vanishing points"));
  tabs_->setTabText(2, tr("&Depth"));
  setWindowTitle(camera_.isEmpty() ? tr("Vigil — commissioning") : tr("Vigil — commissioning %1").arg(camera_));
}

void CommissioningWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void CommissioningWindow::setCamera(const QString& camera, const QString& zonesFile, const QString& checkLog) {
  if (camera == camera_ && zonesFile.isEmpty() && checkLog.isEmpty()) return;
  camera_ = camera;
  zones_->setCamera(camera, zonesFile);
  vps_->setCamera(camera, checkLog);
  retranslate();
}

void CommissioningWindow::setTechnician(const QString& name) { vps_->setTechnician(name); }

void CommissioningWindow::showLiveFrame(const QImage& frame) {
  // Both keep the latest frame for "Take picture"; only the shown tab repaints it.
  zones_->showLiveFrame(frame);
  vps_->showLiveFrame(frame);
}

}  // namespace vigil::gui
