#include "workstation.h"

#include "analysis/analysis_run.h"
#include "analysis/incident_recorder.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/tools/roi_tool.h"

#include <QMetaObject>
#include <QStatusBar>


namespace vigil::gui {

void connectWorkstation(MainWindow& window, LiveStation& station, AnalysisRun& analysis) {
  CaptureWorker* worker = station.worker();
  QObject::connect(worker, &CaptureWorker::opened, &window, &MainWindow::showStation);
  QObject::connect(worker, &CaptureWorker::frameReady, &window, &MainWindow::showFrame);
  QObject::connect(worker, &CaptureWorker::lightsChanged, &window, &MainWindow::showLightStates);
  QObject::connect(worker, &CaptureWorker::failed, &window, &MainWindow::showSourceError);
  QObject::connect(worker, &CaptureWorker::lightError, &window, &MainWindow::showLightError);
  QObject::connect(&window, &MainWindow::frameAccepted, &station, &LiveStation::acknowledgeFrame);
  QObject::connect(&window, &MainWindow::lightToggleRequested, &station, &LiveStation::setLight);
  QObject::connect(&window, &MainWindow::allLightsOffRequested, &station, &LiveStation::allOff);
  QObject::connect(station.previews(), &CameraPreviews::previewReady, &window, &MainWindow::showPreview);
  QObject::connect(station.previews(), &CameraPreviews::cameraHealth, &window, &MainWindow::showCameraHealth);
  QObject::connect(station.worker(), &CaptureWorker::cameraHealth, &window, &MainWindow::showCameraHealth);
  QObject::connect(station.worker(), &CaptureWorker::cameraHealthRecord, &window, &MainWindow::showCameraHealthRecord);
  QObject::connect(station.previews(), &CameraPreviews::cameraHealthRecord, &window,
                   &MainWindow::showCameraHealthRecord);
  QObject::connect(&window, &MainWindow::cameraSwitchRequested, &station, &LiveStation::switchCamera);
  QObject::connect(&station, &LiveStation::switchRefused, &window, &MainWindow::showCameraSwitchRefused);
  QObject::connect(&station, &LiveStation::zonesChosen, &window, &MainWindow::showZonesChoice);
  LiveMapsWorker* maps = station.mapsWorker();
  QObject::connect(maps, &LiveMapsWorker::mapReady, &window, &MainWindow::showLiveMap);
  QObject::connect(maps, &LiveMapsWorker::failed, &window, &MainWindow::showLiveMapError);
  QObject::connect(&window, &MainWindow::liveMapAccepted, &station, &LiveStation::acknowledgeMap);
  QObject::connect(&window, &MainWindow::liveRegionChanged, &station, &LiveStation::setLiveRegion);

  // The scene overlays: the zone watch reports on its own, VPs and clusters when asked.
  SceneOverlays* overlays = window.sceneOverlays();
  ZoneWatch* zones = station.zoneWatch();
  QObject::connect(zones, &ZoneWatch::statusChanged, overlays, &SceneOverlays::showZoneStatus);
  // The people seen give the holder's foot, hence the item's distance on a calibrated floor.
  QObject::connect(zones, &ZoneWatch::statusChanged, &analysis, [&analysis](const ZoneStatus& status) {
    analysis.setPeople(status.people, status.feet, status.frameSize);
  });
  QObject::connect(zones, &ZoneWatch::alarm, overlays, &SceneOverlays::showZoneAlarm);
  QObject::connect(zones, &ZoneWatch::failed, overlays, &SceneOverlays::showStudyError);
  QObject::connect(overlays, &SceneOverlays::zoneStatusAccepted, zones,
                   [zones] { zones->acknowledgeStatus(); }, Qt::DirectConnection);
  FrameStudies* studies = station.frameStudies();
  QObject::connect(studies, &FrameStudies::vanishingPointsFound, overlays,
                   &SceneOverlays::showVanishingPoints);
  QObject::connect(studies, &FrameStudies::clustersFound, overlays, &SceneOverlays::showClusters);
  QObject::connect(studies, &FrameStudies::failed, overlays, &SceneOverlays::showStudyError);
  QObject::connect(overlays, &SceneOverlays::vanishingPointsRequested, studies,
                   [studies] { studies->requestVanishingPoints(); }, Qt::DirectConnection);
  QObject::connect(overlays, &SceneOverlays::clustersRequested, studies,
                   [studies] { studies->requestClusters(); }, Qt::DirectConnection);

  QObject::connect(&window, &MainWindow::analysisRequested, &analysis, &AnalysisRun::start);
  QObject::connect(&window, &MainWindow::analysisCancelRequested, &analysis,
                   &AnalysisRun::cancel);
  QObject::connect(&analysis, &AnalysisRun::started, &window, &MainWindow::showAnalysisStarted);
  QObject::connect(&analysis, &AnalysisRun::progress, &window, &MainWindow::showAnalysisProgress);
  QObject::connect(&analysis, &AnalysisRun::finished, &window, &MainWindow::showAnalysisResult);
  QObject::connect(&analysis, &AnalysisRun::failed, &window, &MainWindow::showAnalysisFailure);
}

void connectIncidents(MainWindow& window, IncidentRecorder& recorder) {
  QObject::connect(&window, &MainWindow::incidentRequested, &recorder, &IncidentRecorder::raise);
  QObject::connect(&recorder, &IncidentRecorder::raised, &window, &MainWindow::showIncidentRaised);
  QObject::connect(&recorder, &IncidentRecorder::failed, &window, &MainWindow::showIncidentFailure);
  QObject::connect(&recorder, &IncidentRecorder::spooled, &window, [&window](qint64 spoolId) {
    window.statusBar()->showMessage(
        IncidentRecorder::tr("Offline: the incident server cannot be reached; incident kept as #%1 in the local "
                             "spool, forwarded at the next login with the server back.")
            .arg(spoolId),
        30000);
  });
  auto session = [&window, &recorder] {
    window.setIncidentUser(recorder.hasSession() ? recorder.userName() : QString());
  };
  QObject::connect(&recorder, &IncidentRecorder::sessionChanged, &window, session);
  session();
}

void startDemo(MainWindow& window, LiveStation& station) {
  CaptureWorker* worker = station.worker();
  auto* connection = new QMetaObject::Connection;
  *connection = QObject::connect(
      worker, &CaptureWorker::heldItemFound, &window, [&window, connection](const QRect& box) {
        QObject::disconnect(*connection);
        delete connection;
        if (box.isEmpty()) {
          window.showNothingToAnalyse(MainWindow::tr("The simulated scene holds no item to analyse"));
          return;
        }
        const QSize frame = window.cameraView()->image().size();
        const cv::Rect r = operatorRectangle(cv::Rect(box.x(), box.y(), box.width(), box.height()),
                                             cv::Size(frame.width(), frame.height()));
        window.roiTool()->setRoi(QRect(r.x, r.y, r.width, r.height));
        window.analyse();
      });
  QMetaObject::invokeMethod(worker, &CaptureWorker::findHeldItem, Qt::QueuedConnection);
}

}  // namespace vigil::gui
