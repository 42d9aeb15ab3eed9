#pragma once
// The camera view's scene overlays and the zone alarms, for the main window: the VP points
// with their support lines and the horizon, the FCM colour clusters, the danger zones (red
// while occupied) and the zone alarm list with its status line. Each overlay has a
// checkable action (View > Overlays, with a shortcut), its state kept in the settings. The
// VPs and clusters are asked for on demand (Refresh, F5) and every kRefreshMs while shown;
// the zone watch reports continuously. Results come from the engine through the workers;
// this only routes them to the widgets.

#include "station/zone_watch.h"
#include "vigil/segment/fuzzy_cmeans.h"
#include "vigil/vp/vp_detector.h"

#include <QObject>
#include <QString>
#include <QTimer>

class QAction;
class QLabel;
class QSettings;

namespace vigil::widgets {
class CameraView;
class ClusterOverlay;
class VpOverlay;
class ZoneAlarmList;
class ZoneOverlay;
}  // namespace vigil::widgets

namespace vigil::gui {

class SceneOverlays : public QObject {
  Q_OBJECT

 public:
  static constexpr int kRefreshMs = 5000;

  SceneOverlays(widgets::CameraView* view, QWidget* window);

  QAction* vanishingPointsAction() const { return vpAction_; }
  QAction* clustersAction() const { return clustersAction_; }
  QAction* zonesAction() const { return zonesAction_; }
  QAction* refreshAction() const { return refreshAction_; }
  widgets::VpOverlay* vpOverlay() const { return vp_; }
  widgets::ClusterOverlay* clusterOverlay() const { return clusters_; }
  widgets::ZoneOverlay* zoneOverlay() const { return zones_; }
  // The alarm list (the window puts it in a dock) and the status bar's zone field.
  widgets::ZoneAlarmList* alarmList() const { return alarmList_; }
  QLabel* zoneStatusLabel() const { return zoneStatus_; }
  quint64 alarmsShown() const { return alarmsShown_; }
  quint64 vpResultsShown() const { return vpShown_; }
  quint64 clusterResultsShown() const { return clustersShown_; }

  // The overlays' states (the needles' action is the window's, kept here too).
  void restoreSettings(const QSettings& settings, QAction* needles);
  void saveSettings(QSettings& settings, const QAction* needles) const;
  // A zone's name as the operator reads it (translated when known).
  static QString displayZone(const QString& engineName);
  void retranslate();

 public slots:
  void showZoneStatus(const vigil::gui::ZoneStatus& status);
  void showZoneAlarm(const vigil::gui::ZoneAlarm& alarm);
  void showVanishingPoints(const vigil::VpResult& result, double ms);
  void showClusters(const vigil::segment::FcmResult& result, double ms);
  void showStudyError(const QString& message);
  // Asks for the shown VP and cluster overlays to be computed again now.
  void refresh();
  // Another camera went live: the VPs, clusters and zones shown belong to the one before.
  // They are cleared, and the VPs and clusters asked for again once its frames arrive.
  void forgetScene();

 signals:
  void vanishingPointsRequested();
  void clustersRequested();
  // showZoneStatus() has shown a status (the watch may send the next one).
  void zoneStatusAccepted();
  void message(const QString& text, int timeoutMs);

 private:
  void updateZoneTexts();
  void updateTimer();

  widgets::VpOverlay* vp_ = nullptr;
  widgets::ClusterOverlay* clusters_ = nullptr;
  widgets::ZoneOverlay* zones_ = nullptr;
  widgets::ZoneAlarmList* alarmList_ = nullptr;
  QLabel* zoneStatus_ = nullptr;
  QAction* vpAction_ = nullptr;
  QAction* clustersAction_ = nullptr;
  QAction* zonesAction_ = nullptr;
  QAction* refreshAction_ = nullptr;
  QTimer timer_;
  ZoneStatus lastStatus_;
  bool hasStatus_ = false;
  double lastVpMs_ = -1, lastClustersMs_ = -1;
  quint64 alarmsShown_ = 0, vpShown_ = 0, clustersShown_ = 0;
};

}  // namespace vigil::gui
