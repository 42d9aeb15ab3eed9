#include "analysis/analysis_controller.h"

#include "window/camera_switcher.h"
#include "window/status_fields.h"
#include "vigil/record/analysis_record.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/analysis/normal_map_view.h"
#include "vigil/widgets/tools/roi_tool.h"
#include "vigil/widgets/analysis/verdict_panel.h"

#include <QAction>
#include <QKeySequence>
#include <QLocale>
#include <QMainWindow>
#include <QProgressBar>
#include <QToolButton>

namespace vigil::gui {

AnalysisController::AnalysisController(QMainWindow* window, widgets::CameraView* view,
                                       widgets::RoiTool* roiTool, widgets::NormalMapView* maps,
                                       widgets::VerdictPanel* verdict, const StatusFields* status)
    : QObject(window), roiTool_(roiTool), maps_(maps), verdict_(verdict), status_(status) {
  analyseAction_ = new QAction(this);
  analyseAction_->setObjectName(QStringLiteral("analyseAction"));
  analyseAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  analyseAction_->setEnabled(false);
  connect(analyseAction_, &QAction::triggered, this, &AnalysisController::analyse);
  // Space too, but only on the camera picture: elsewhere Space presses the focused button.
  auto* analyseOnSpace = new QAction(this);
  analyseOnSpace->setShortcut(QKeySequence(Qt::Key_Space));
  analyseOnSpace->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  view->addAction(analyseOnSpace);
  connect(analyseOnSpace, &QAction::triggered, this, [this] {
    if (analyseAction_->isEnabled()) analyse();
  });

  raiseAction_ = new QAction(this);
  raiseAction_->setObjectName(QStringLiteral("raiseIncidentAction"));
  raiseAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  raiseAction_->setEnabled(false);
  connect(raiseAction_, &QAction::triggered, this, &AnalysisController::raiseIncident);
  verdict_->setRaiseAction(raiseAction_);

  cancelAction_ = new QAction(this);
  cancelAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Period));
  cancelAction_->setEnabled(false);
  connect(cancelAction_, &QAction::triggered, this, &AnalysisController::analysisCancelRequested);

  progress_ = new QProgressBar(window);
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->hide();
  cancelButton_ = new QToolButton(window);
  cancelButton_->setDefaultAction(cancelAction_);
  cancelButton_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  cancelButton_->hide();
}

void AnalysisController::setCameraSwitcher(const CameraSwitcher* cameras) {
  cameras_ = cameras;
  connect(cameras_, &CameraSwitcher::switchPendingChanged, this, &AnalysisController::updateActions);
  updateActions();
}

void AnalysisController::updateActions() {
  const bool switching = cameras_ && cameras_->switchPending();
  analyseAction_->setEnabled(roiTool_->hasRoi() && !running_ && status_->sourceUsable() && !switching);
  cancelAction_->setEnabled(running_);
  raiseAction_->setEnabled(!incidentUser_.isEmpty() && hasAnalysis_ && lastResult_.hasVerdict() &&
                           !raising_ && !raisedThisAnalysis_);
}

void AnalysisController::retranslate() {
  analyseAction_->setText(tr("&Illuminate && analyse"));
  analyseAction_->setToolTip(tr("Illuminate && analyse (Ctrl+I, or Space on the camera picture): cycle the lights and compute the normals in the region"));
  analyseAction_->setStatusTip(tr("Cycle the lights and compute the normals inside the region"));
  cancelAction_->setText(tr("&Cancel analysis"));
  raiseAction_->setText(tr("&Raise incident"));
  updateIncidentTexts();
  if (hasAnalysis_) updateAnalysisTexts();
  else if (!lastError_.isEmpty()) maps_->setPlaceholder(lastError_);
}

void AnalysisController::analyse() {
  if (!roiTool_->hasRoi()) {
    emit message(tr("Draw a region on the camera first"), 5000);
    return;
  }
  if (cameras_ && cameras_->switchPending()) {
    emit message(tr("Another camera is being made live: draw the region on its picture"), 5000);
    return;
  }
  if (running_) return;
  emit analysisRequested(roiTool_->roi());
}

void AnalysisController::showStarted() {
  running_ = true;
  progress_->setValue(0);
  progress_->show();
  cancelButton_->show();
  verdict_->showPending();
  updateActions();
}

void AnalysisController::showProgress(double fraction, const QString& text) {
  // At 100 % the result follows at once (showResult, showFailure hide the bar and say their
  // own message): the bar and the status line, which both repaint the whole window
  // synchronously (QProgressBar, QStatusBar), would only delay it.
  if (fraction >= 1.0) return;
  progress_->setValue(qRound(100.0 * fraction));
  progress_->setFormat(text);
  emit message(text, 0);
}

void AnalysisController::updateAnalysisTexts() {
  const AnalysisResult& result = lastResult_;
  const QLocale locale;
  maps_->setCaption(tr("Region %1 × %2 at (%3, %4) · %5 % valid · capture %6 ms, normals %7 ms")
                        .arg(result.roi.width())
                        .arg(result.roi.height())
                        .arg(result.roi.x())
                        .arg(result.roi.y())
                        .arg(locale.toString(100.0 * result.validFraction, 'f', 0))
                        .arg(locale.toString(result.captureMs, 'f', 0))
                        .arg(locale.toString(result.solveMs, 'f', 0)));
  // The verdict panel and its charts retranslate themselves; only the text about a missing
  // profile is set again here.
  if (result.hasVerdict() && profileSetOf(result).isEmpty())
    verdict_->showNoProfile(tr("No profile: too few measured pixels across the item."));
}

void AnalysisController::showResult(const AnalysisResult& result) {
  running_ = false;
  hasAnalysis_ = true;
  lastResult_ = result;
  raisedThisAnalysis_ = false;
  incidentFailure_.clear();
  lastError_.clear();
  progress_->hide();
  cancelButton_->hide();
  maps_->setNormalMap(result.map);
  // The charts are built once per result (updateAnalysisTexts() runs on every retranslate).
  if (result.hasVerdict()) {
    verdict_->showVerdict(verdictAccountOf(*result.analysis), distancesOf(result), result.objectTreeProblem);
    const widgets::ProfileSet profiles = profileSetOf(result);
    if (!profiles.isEmpty()) verdict_->setProfiles(profiles);
  }
  updateAnalysisTexts();
  const QLocale locale;
  emit message(tr("Analysis done: %1 % of the region measured")
                   .arg(locale.toString(100.0 * result.validFraction, 'f', 0)),
               8000);
  updateActions();
  updateIncidentTexts();
  emit analysisShown(true);
}

void AnalysisController::showFailure(const QString& message, bool cancelled) {
  running_ = false;
  progress_->hide();
  cancelButton_->hide();
  if (!cancelled) showFailedAnalysis(message);
  else if (!hasAnalysis_) verdict_->clear();
  emit this->message(message, 15000);
  updateActions();
  emit analysisShown(false);
}

void AnalysisController::showNothingToAnalyse(const QString& message) {
  if (!running_) showFailedAnalysis(message);
  emit this->message(message, 15000);
  updateActions();
  emit analysisShown(false);
}

void AnalysisController::showFailedAnalysis(const QString& message) {
  hasAnalysis_ = false;
  lastResult_ = {};
  raisedThisAnalysis_ = false;
  incidentFailure_.clear();
  lastError_ = message;
  maps_->clear();
  maps_->setCaption(QString());
  maps_->setPlaceholder(message);
  verdict_->showFailure(message);
  updateIncidentTexts();
}

void AnalysisController::setIncidentUser(const QString& user) {
  incidentUser_ = user;
  updateActions();
  updateIncidentTexts();
}

void AnalysisController::raiseIncident() {
  if (!raiseAction_->isEnabled()) return;
  raising_ = true;
  incidentFailure_.clear();
  updateActions();
  updateIncidentTexts();
  IncidentContext context;
  context.camera = status_->sourceName();
  emit incidentRequested(lastResult_, context);
}

void AnalysisController::showIncidentRaised(qint64 id) {
  raising_ = false;
  raisedThisAnalysis_ = true;
  lastIncidentId_ = id;
  updateActions();
  updateIncidentTexts();
  emit message(tr("Incident #%1 raised").arg(id), 10000);
}

void AnalysisController::showIncidentFailure(const QString& message) {
  raising_ = false;
  incidentFailure_ = message;
  updateActions();
  updateIncidentTexts();
  emit this->message(tr("Incident not raised: %1").arg(message), 15000);
}

void AnalysisController::updateIncidentTexts() {
  if (incidentUser_.isEmpty())
    raiseAction_->setToolTip(tr("Raise incident (Ctrl+R): log in first"));
  else
    raiseAction_->setToolTip(
        tr("Raise incident (Ctrl+R): store this analysis in the incident log as %1").arg(incidentUser_));
  raiseAction_->setStatusTip(raiseAction_->toolTip());
  if (raising_)
    verdict_->setIncidentText(tr("Storing the incident…"));
  else if (raisedThisAnalysis_ && lastIncidentId_ > 0)
    verdict_->setIncidentText(tr("Incident #%1 raised").arg(lastIncidentId_));
  else if (!incidentFailure_.isEmpty())
    verdict_->setIncidentText(tr("Not raised: %1").arg(incidentFailure_));
  else
    verdict_->setIncidentText(QString());
}

}  // namespace vigil::gui
