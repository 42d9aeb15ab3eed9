#pragma once
// The wiring of the workstation, in one place for main() and the GUI tests: the capture
// worker's reports to the main window, the window's requests to the worker and to the
// analysis run. Queued connections only cross threads; nothing here computes.

namespace vigil::gui {

class AnalysisRun;
class IncidentRecorder;
class LiveStation;
class MainWindow;

void connectWorkstation(MainWindow& window, LiveStation& station, AnalysisRun& analysis);
// Raise incident: the window's requests to the recorder, its results and session back.
void connectIncidents(MainWindow& window, IncidentRecorder& recorder);

// Scripted demo: asks the station for its held item, puts the region on it and starts
// Illuminate & analyse (once the camera shows a picture). Without an item, an error in the
// status bar.
void startDemo(MainWindow& window, LiveStation& station);

}  // namespace vigil::gui
