#include "window/live_normals_dock.h"

#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/overlays/needle_overlay.h"
#include "vigil/widgets/analysis/normal_map_view.h"

#include <QAction>
#include <QDockWidget>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QMainWindow>

namespace vigil::gui {

LiveNormalsDock::LiveNormalsDock(QMainWindow* window, widgets::CameraView* view) : QObject(window) {
  needles_ = new widgets::NeedleOverlay(this);
  view->addOverlay(needles_);
  mapView_ = new widgets::NormalMapView;
  mapView_->setObjectName(QStringLiteral("liveMapView"));
  dock_ = new QDockWidget(window);
  dock_->setObjectName(QStringLiteral("liveDock"));
  dock_->setWidget(mapView_);
  status_ = new QLabel(window);

  liveAction_ = new QAction(this);
  liveAction_->setObjectName(QStringLiteral("liveAction"));
  liveAction_->setCheckable(true);
  liveAction_->setChecked(true);
  liveAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  connect(liveAction_, &QAction::toggled, this, &LiveNormalsDock::updateRegion);
  needlesAction_ = new QAction(this);
  needlesAction_->setCheckable(true);
  needlesAction_->setChecked(true);
  needlesAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
  connect(needlesAction_, &QAction::toggled, needles_, &widgets::CameraOverlay::setVisible);
}

void LiveNormalsDock::setRegion(const QRect& roi, bool lightsCanCycle) {
  roi_ = roi;
  lightsCanCycle_ = lightsCanCycle;
  updateRegion();
}

void LiveNormalsDock::updateRegion() {
  const QRect wanted = liveAction_->isChecked() && lightsCanCycle_ ? roi_ : QRect();
  if (wanted == liveRegion_) return;
  liveRegion_ = wanted;
  if (wanted.isEmpty()) {
    needles_->clear();
    mapView_->clear();
    mapView_->setCaption(QString());
    meter_.reset();
    mapsShown_ = 0;
  }
  showRegionTexts();
  emit liveRegionChanged(wanted);
}

void LiveNormalsDock::showMap(const LiveMap& map) {
  // A map of a region given up meanwhile is dropped (but acknowledged).
  if (!liveRegion_.isEmpty() && map.roi == (liveRegion_ & QRect(QPoint(0, 0), map.frameSize))) {
    mapView_->setNormalMap(map.map);
    needles_->setNormalMap(map.map, map.roi.topLeft());
    meter_.addFrame(widgets::FrameRateMeter::Clock::now());
    ++mapsShown_;
    if (textClock_.isValid() && textClock_.elapsed() < 250) {
      emit mapAccepted();
      return;
    }
    textClock_.start();
    const QLocale locale;
    // One map gives no rate yet: a dash rather than "0.0".
    const QString rate = meter_.fps() > 0 ? tr("%1 maps/s").arg(locale.toString(meter_.fps(), 'f', 1))
                                          : tr("— maps/s");
    status_->setText(rate);
    mapView_->setCaption(tr("Live · region %1 × %2 · %3 % valid · %4 · solve %5 ms")
                             .arg(map.roi.width())
                             .arg(map.roi.height())
                             .arg(locale.toString(100.0 * map.map.validFraction(), 'f', 0))
                             .arg(rate)
                             .arg(locale.toString(map.solveMs, 'f', 0)));
  }
  emit mapAccepted();
}

void LiveNormalsDock::showError(const QString& message) {
  emit this->message(tr("Live normals: %1").arg(message), 10000);
}

void LiveNormalsDock::retranslate() {
  dock_->setWindowTitle(tr("Live normals"));
  dock_->toggleViewAction()->setText(tr("L&ive normals panel"));
  liveAction_->setText(tr("&Live normals"));
  liveAction_->setToolTip(tr("Live normals (Ctrl+L): cycle the lights while a region is set and show its normal maps live"));
  liveAction_->setStatusTip(tr("Cycle the lights and show the region's normals live"));
  needlesAction_->setText(tr("&Needles of the live normals"));
  showRegionTexts();
}

void LiveNormalsDock::showRegionTexts() {
  if (!mapsShown_ || liveRegion_.isEmpty())
    mapView_->setPlaceholder(liveRegion_.isEmpty()
                                 ? tr("Live normals: draw a region on the camera (Live normals on, Ctrl+L).")
                                 : tr("Live normals: cycling the lights…"));
  const QLocale locale;
  status_->setText(mapsShown_ && !liveRegion_.isEmpty()
                       ? tr("%1 maps/s").arg(locale.toString(meter_.fps(), 'f', 1))
                       : tr("— maps/s"));
}

}  // namespace vigil::gui
