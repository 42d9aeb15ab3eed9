#pragma once
// `vigil --screenshot FILE`: once the camera view has shown enough frames, saves the whole
// window to FILE and reports an exit code (0 saved, 1 no frame in time or source failed,
// 2 FILE cannot be written). Every failure is one line on stderr.
// With --demo it then asks for the demo (demoRequested: region on the held item, Illuminate
// & analyse) and saves once the result is shown (analysisShown) and, with live normals on,
// a few live maps have come; a failed analysis is still saved, with exit code 1.

#include <QObject>
#include <QString>
#include <QTimer>

namespace vigil::gui {

class MainWindow;

class ScreenshotRun : public QObject {
  Q_OBJECT

 public:
  // The narrowest screenshot the run accepts; the window is widened to it if needed.
  static constexpr int kMinimumWidth = 1024;

  ScreenshotRun(MainWindow* window, QString path, int framesWanted, int timeoutSeconds,
                QObject* parent = nullptr);

  // Checks before starting that FILE can be written (its folder exists and is writable,
  // its suffix names an image format Qt can write). Returns an empty string when it can,
  // else the reason.
  static QString checkTarget(const QString& path);

  // Widens the window if needed and starts watching the camera view and the clock.
  void start();
  void setDemo(bool demo) { demo_ = demo; }
  // With --raise: the picture waits for the incident too (incidentDone).
  void setWaitForIncident(bool wait) { waitIncident_ = wait; }

 public slots:
  void sourceFailed(const QString& message);
  // The window shows the analysis result (or its failure).
  void analysisShown(bool succeeded);
  // The raised incident is in the log (or not: the run then ends with exit code 1).
  void incidentDone(bool stored);

 signals:
  void finished(int exitCode);
  void demoRequested();

 private:
  void frameShown(quint64 count);
  void timedOut();
  void save();
  // The shown frame's mean grey level (sampled); the live normals' light cycle shows the
  // ambient frame, much darker, between the lit ones.
  double shownBrightness() const;
  // Keeps the brightest so far; true when the shown frame is a lit one.
  bool isLitFrame();
  void finish(int exitCode, const QString& error);

  MainWindow* window_;
  QString path_;
  int framesWanted_;
  int timeoutSeconds_;
  QTimer timeout_;
  bool done_ = false;
  bool demo_ = false;
  bool demoStarted_ = false;
  bool analysisDone_ = false;
  bool analysisOk_ = false;
  bool waitIncident_ = false;
  bool incidentDone_ = false;
  bool incidentOk_ = false;
  int framesAfterAnalysis_ = 0;
  static constexpr int kFramesAfterAnalysis = 3;
  // With live normals on, the picture waits for a few live maps too (at most this many
  // frames: a rig that cannot cycle its lights still gets its screenshot).
  static constexpr quint64 kLiveMapsWanted = 3;
  static constexpr int kMaxFramesForLiveMaps = 90;
  // With the light cycle on, the picture is of a lit frame: one at least this share as bright
  // as the brightest of the frames seen after the result.
  static constexpr double kLitShare = 0.9;
  double brightest_ = 0.0;
};

}  // namespace vigil::gui
