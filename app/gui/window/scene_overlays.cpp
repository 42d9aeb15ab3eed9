#include "window/scene_overlays.h"

#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/overlays/cluster_overlay.h"
#include "vigil/widgets/overlays/vp_overlay.h"
#include "vigil/widgets/alarms/zone_alarm_list.h"
#include "vigil/widgets/overlays/zone_overlay.h"

#include <QAction>
#include <QApplication>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QSettings>

namespace vigil::gui {
namespace {

// Zone names that come from the simulated station, shown translated.
const char* const kZoneNames[] = {
    QT_TRANSLATE_NOOP("vigil::gui::SceneOverlays", "yellow band"),
    QT_TRANSLATE_NOOP("vigil::gui::SceneOverlays", "band colour"),
};

const QString kVpKey = QStringLiteral("overlays/vanishingPoints");
const QString kClustersKey = QStringLiteral("overlays/clusters");
const QString kZonesKey = QStringLiteral("overlays/zones");
const QString kNeedlesKey = QStringLiteral("overlays/needles");

QAction* checkable(QObject* parent, const QString& name, const QKeySequence& shortcut, bool on) {
  auto* action = new QAction(parent);
  action->setObjectName(name);
  action->setCheckable(true);
  action->setChecked(on);
  action->setShortcut(shortcut);
  return action;
}

}  // namespace

SceneOverlays::SceneOverlays(widgets::CameraView* view, QWidget* window) : QObject(window) {
  // Drawn in this order over the picture: clusters (a tint) first, then zones, then VPs.
  clusters_ = new widgets::ClusterOverlay(this);
  zones_ = new widgets::ZoneOverlay(this);
  vp_ = new widgets::VpOverlay(this);
  view->addOverlay(clusters_);
  view->addOverlay(zones_);
  view->addOverlay(vp_);
  alarmList_ = new widgets::ZoneAlarmList;
  alarmList_->setObjectName(QStringLiteral("zoneAlarmList"));
  zoneStatus_ = new QLabel(window);
  zoneStatus_->setObjectName(QStringLiteral("zoneStatusField"));

  // Off by default: VPs and clusters are for checking the camera, the zones for the shift.
  vpAction_ = checkable(this, QStringLiteral("vanishingPointsAction"),
                        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V), false);
  clustersAction_ = checkable(this, QStringLiteral("clustersAction"),
                              QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C), false);
  zonesAction_ = checkable(this, QStringLiteral("zonesAction"),
                           QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_D), true);
  refreshAction_ = new QAction(this);
  refreshAction_->setObjectName(QStringLiteral("refreshOverlaysAction"));
  refreshAction_->setShortcut(QKeySequence(Qt::Key_F5));
  vp_->setVisible(false);
  clusters_->setVisible(false);
  connect(vpAction_, &QAction::toggled, this, [this](bool on) {
    vp_->setVisible(on);
    if (on) emit vanishingPointsRequested();
    updateTimer();
  });
  connect(clustersAction_, &QAction::toggled, this, [this](bool on) {
    clusters_->setVisible(on);
    if (on) emit clustersRequested();
    updateTimer();
  });
  connect(zonesAction_, &QAction::toggled, zones_, &widgets::CameraOverlay::setVisible);
  connect(refreshAction_, &QAction::triggered, this, &SceneOverlays::refresh);
  timer_.setInterval(kRefreshMs);
  connect(&timer_, &QTimer::timeout, this, &SceneOverlays::refresh);
  retranslate();
}

QString SceneOverlays::displayZone(const QString& engineName) {
  for (const char* known : kZoneNames)
    if (engineName == QLatin1String(known)) return tr(known);
  return engineName;
}

void SceneOverlays::retranslate() {
  vpAction_->setText(tr("&Vanishing points and horizon"));
  vpAction_->setStatusTip(tr("Show the vanishing points, their support lines and the horizon (found again every few seconds)"));
  clustersAction_->setText(tr("Colour &clusters"));
  clustersAction_->setStatusTip(tr("Tint the picture with its fuzzy C-means colour clusters"));
  zonesAction_->setText(tr("&Danger zones"));
  zonesAction_->setStatusTip(tr("Show the danger zones, red while someone stands in one (the alarms run either way)"));
  refreshAction_->setText(tr("&Refresh vanishing points and clusters"));
  refreshAction_->setStatusTip(tr("Find the vanishing points and colour clusters of the current picture again"));
  updateZoneTexts();
}

void SceneOverlays::restoreSettings(const QSettings& settings, QAction* needles) {
  vpAction_->setChecked(settings.value(kVpKey, vpAction_->isChecked()).toBool());
  clustersAction_->setChecked(settings.value(kClustersKey, clustersAction_->isChecked()).toBool());
  zonesAction_->setChecked(settings.value(kZonesKey, zonesAction_->isChecked()).toBool());
  if (needles) needles->setChecked(settings.value(kNeedlesKey, needles->isChecked()).toBool());
}

void SceneOverlays::saveSettings(QSettings& settings, const QAction* needles) const {
  settings.setValue(kVpKey, vpAction_->isChecked());
  settings.setValue(kClustersKey, clustersAction_->isChecked());
  settings.setValue(kZonesKey, zonesAction_->isChecked());
  if (needles) settings.setValue(kNeedlesKey, needles->isChecked());
}

void SceneOverlays::updateTimer() {
  if (vpAction_->isChecked() || clustersAction_->isChecked())
    timer_.start();
  else
    timer_.stop();
}

void SceneOverlays::refresh() {
  if (!vpAction_->isChecked() && !clustersAction_->isChecked()) {
    emit message(tr("Switch on the vanishing points or the colour clusters first (View > Overlays)"), 5000);
    return;
  }
  if (vpAction_->isChecked()) emit vanishingPointsRequested();
  if (clustersAction_->isChecked()) emit clustersRequested();
}

void SceneOverlays::forgetScene() {
  vp_->clear();
  clusters_->clear();
  zones_->clear();
  lastVpMs_ = lastClustersMs_ = -1;
  hasStatus_ = false;
  lastStatus_ = {};
  updateZoneTexts();
  // A second of the new camera's frames first (the studies forgot the old ones).
  QTimer::singleShot(1000, this, [this] {
    if (vpAction_->isChecked() || clustersAction_->isChecked()) refresh();
  });
}

void SceneOverlays::showVanishingPoints(const VpResult& result, double ms) {
  vp_->setResult(result);
  lastVpMs_ = ms;
  ++vpShown_;
}

void SceneOverlays::showClusters(const segment::FcmResult& result, double ms) {
  clusters_->setResult(result);
  lastClustersMs_ = ms;
  ++clustersShown_;
}

void SceneOverlays::showStudyError(const QString& message) {
  emit this->message(tr("Overlays: %1").arg(message), 8000);
}

void SceneOverlays::showZoneStatus(const ZoneStatus& status) {
  lastStatus_ = status;
  hasStatus_ = true;
  widgets::ZoneDrawing drawing;
  drawing.frameSize = status.frameSize;
  drawing.polygons = status.polygons;
  for (const QString& name : status.names) drawing.names << displayZone(name);
  drawing.occupied = status.occupied;
  drawing.people = status.people;
  drawing.feet = status.feet;
  zones_->setDrawing(drawing);
  updateZoneTexts();
  emit zoneStatusAccepted();
}

void SceneOverlays::showZoneAlarm(const ZoneAlarm& alarm) {
  ++alarmsShown_;
  const QString zone = displayZone(alarm.zone);
  alarmList_->addEntry(alarm.when, zone, alarm.entered, alarm.person);
  if (alarm.entered) {
    QApplication::beep();
    emit message(tr("ALARM %1: person %2 entered %3")
                     .arg(QLocale().toString(alarm.when.time(), QStringLiteral("HH:mm:ss")))
                     .arg(alarm.person)
                     .arg(zone),
                 15000);
  }
}

void SceneOverlays::updateZoneTexts() {
  using State = widgets::ZoneAlarmList::State;
  QStringList occupied;
  for (int i = 0; i < lastStatus_.names.size() && i < lastStatus_.occupied.size(); ++i)
    if (lastStatus_.occupied[i]) occupied << displayZone(lastStatus_.names[i]);
  State state = State::NoZones;
  if (hasStatus_ && !lastStatus_.names.isEmpty())
    state = !lastStatus_.ready ? State::Learning : occupied.isEmpty() ? State::Clear : State::Alarm;
  alarmList_->setState(state, occupied);
  switch (state) {
    case State::NoZones:
      zoneStatus_->setText(tr("Zones: —"));
      zoneStatus_->setStyleSheet(QString());
      break;
    case State::Learning:
      zoneStatus_->setText(tr("Zones: learning"));
      zoneStatus_->setStyleSheet(QString());
      break;
    case State::Clear:
      zoneStatus_->setText(tr("Zones: clear"));
      zoneStatus_->setStyleSheet(QString());
      break;
    case State::Alarm:
      zoneStatus_->setText(tr("Zones: ALARM %1").arg(occupied.join(QStringLiteral(", "))));
      zoneStatus_->setStyleSheet(QStringLiteral("QLabel { background:#c62828; color:white; font-weight:bold; }"));
      break;
  }
}

}  // namespace vigil::gui
