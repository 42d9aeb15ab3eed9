#pragma once
// The analysis and its verdict as the window shows them: Illuminate & analyse, Cancel and
// Raise incident with when each can be used, the progress bar and its Cancel button, the
// analysis maps' caption and the verdict panel, and the incident being raised. It turns the
// operator's requests into signals and shows what AnalysisRun and IncidentRecorder report.
//
// running() is AnalysisRun::busy() as that reports it: it changes only in
// showStarted() / showResult() / showFailure(), the slots of AnalysisRun's started /
// finished / failed, and AnalysisRun emits exactly one of them at each change of busy().

#include "analysis/analysis_run.h"
#include "analysis/incident_recorder.h"

#include <QObject>
#include <QRect>
#include <QString>

class QAction;
class QMainWindow;
class QProgressBar;
class QToolButton;

namespace vigil::widgets {
class CameraView;
class NormalMapView;
class RoiTool;
class VerdictPanel;
}  // namespace vigil::widgets

namespace vigil::gui {

class CameraSwitcher;
class StatusFields;

class AnalysisController : public QObject {
  Q_OBJECT

 public:
  // The widgets are the window's; the progress bar and its button are made here for the
  // window's status bar.
  AnalysisController(QMainWindow* window, widgets::CameraView* view, widgets::RoiTool* roiTool,
                     widgets::NormalMapView* maps, widgets::VerdictPanel* verdict,
                     const StatusFields* status);
  // No analysis starts while another camera is being made live.
  void setCameraSwitcher(const CameraSwitcher* cameras);

  QAction* analyseAction() const { return analyseAction_; }
  QAction* cancelAction() const { return cancelAction_; }
  QAction* raiseIncidentAction() const { return raiseAction_; }
  QProgressBar* progressBar() const { return progress_; }
  QToolButton* cancelButton() const { return cancelButton_; }
  bool running() const { return running_; }
  qint64 lastIncidentId() const { return lastIncidentId_; }

  // Which actions can be used now (the region, the camera, the analysis, the user).
  void updateActions();
  void retranslate();

 public slots:
  void analyse();
  void showStarted();
  void showProgress(double fraction, const QString& text);
  void showResult(const vigil::gui::AnalysisResult& result);
  void showFailure(const QString& message, bool cancelled);
  // Nothing could be analysed (no analysis ran): shown like a failure when none is running.
  void showNothingToAnalyse(const QString& message);
  void setIncidentUser(const QString& user);
  void raiseIncident();
  void showIncidentRaised(qint64 id);
  void showIncidentFailure(const QString& message);

 signals:
  void analysisRequested(const QRect& imageRoi);
  void analysisCancelRequested();
  void analysisShown(bool succeeded);
  void incidentRequested(const vigil::gui::AnalysisResult& result,
                         const vigil::gui::IncidentContext& context);
  // For the status bar (timeout 0: until the next message).
  void message(const QString& text, int timeoutMs);

 private:
  void showFailedAnalysis(const QString& message);
  void updateAnalysisTexts();  // the maps' caption of lastResult_
  void updateIncidentTexts();

  widgets::RoiTool* roiTool_;
  widgets::NormalMapView* maps_;
  widgets::VerdictPanel* verdict_;
  const StatusFields* status_;
  const CameraSwitcher* cameras_ = nullptr;
  QAction* analyseAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QAction* raiseAction_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancelButton_ = nullptr;
  bool running_ = false;
  bool hasAnalysis_ = false;
  QString lastError_;
  AnalysisResult lastResult_;
  QString incidentUser_;
  bool raising_ = false;
  bool raisedThisAnalysis_ = false;
  qint64 lastIncidentId_ = 0;
  QString incidentFailure_;  // why the last raise failed (empty: it did not)
};

}  // namespace vigil::gui
