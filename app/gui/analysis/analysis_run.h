#pragma once
// Illuminate & analyse, as wiring: asks the capture worker for one capture sequence (in the
// capture thread, which owns the camera), then runs the engine's region analysis (one solve,
// the verdict, the object class) on a QtConcurrent worker, and reports back by signals.
// The GUI thread only starts, cancels and receives; nothing here blocks it.

#include "station/capture_worker.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/core/progress.h"
#include "vigil/photometric/normal_map.h"
#include "vigil/widgets/analysis/profile_chart.h"

#include <QFutureWatcher>
#include <QMap>
#include <QObject>
#include <QRect>
#include <optional>
#include <QString>
#include <QVector>

#include <memory>
#include <mutex>

class QEvent;

namespace vigil::gui {

struct AnalysisResult {
  QRect roi;                 // image pixels
  // The engine's analysis (normals, item, fit, verdict, object class), carried unchanged to
  // the widgets; null when the analysis failed.
  std::shared_ptr<const vigil::RegionAnalysis> analysis;
  vigil::NormalMap map;      // analysis->regionNormals(): the maps the verdict used, roi-sized
  double validFraction = 0;  // of roi
  double captureMs = 0;
  double solveMs = 0;
  QString objectTreeProblem; // why there is no object class (no model file, ...), else empty
  QString error;             // non-empty: the analysis failed (the rest is unset)
  CapturedSet capture;       // the frames analysed (whole pictures), kept for the evidence

  bool hasVerdict() const { return analysis != nullptr; }
};

// The profile of a result as the verdict panel's chart takes it (empty when there is none).
vigil::widgets::ProfileSet profileSetOf(const AnalysisResult& result);
// The template distances keyed by engine name, as the verdict panel takes them.
QMap<QString, double> distancesOf(const AnalysisResult& result);

// The object tree the workstation classifies with: VIGIL_OBJECT_TREE when set, else the
// installed object_tree.yml (app/common resource_dir.h). Null with the reason in `problem`.
std::shared_ptr<const vigil::ObjectClassifier> loadObjectTree(QString* problem);

// The analysis of one captured set inside roi (any thread). Never throws: failures come
// back in AnalysisResult::error ("cancelled" when progress was cancelled).
// `holderFoot`: the foot point of the person holding the item, when the station saw one (it
// gives the distance through the calibrated floor).
AnalysisResult analyseCapture(const CapturedSet& set, const QRect& roi, const vigil::ObjectClassifier* tree,
                              vigil::Progress& progress, std::optional<cv::Point2d> holderFoot = std::nullopt);

class AnalysisRun : public QObject {
  Q_OBJECT

 public:
  explicit AnalysisRun(CaptureWorker* worker, QObject* parent = nullptr);
  ~AnalysisRun() override;

  // Between started() and finished() / failed(): busy() changes only with those signals,
  // which the window's running flag follows (AnalysisController::running()).
  bool busy() const { return busy_; }
  // Why analyses have no object class (empty when the tree loaded).
  QString objectTreeProblem() const { return treeProblem_; }
  // The settle time after each light switch (ms); -1 (the default): the camera's own, from
  // its commissioning.
  void setSettleMs(int ms) { settleMs_ = ms; }

 public slots:
  // Ignored while busy or for an empty roi.
  void start(const QRect& roi);
  // The people the zone watch sees now (boxes and foot points in a frame of `frameSize`):
  // the analysis takes the holder's foot from them.
  void setPeople(const QVector<QRect>& people, const QVector<QPointF>& feet, const QSize& frameSize);
  void cancel();

 signals:
  void started();
  // fraction in [0, 1]; text for a person, translated.
  void progress(double fraction, const QString& text);
  void finished(const vigil::gui::AnalysisResult& result);
  // A failure, or a cancellation (cancelled = true); the lights are off either way.
  void failed(const QString& message, bool cancelled);

 protected:
  bool event(QEvent* event) override;

 private:
  // The worker's thread posts each finished capture here at high priority; the destructor
  // clears `run` under the lock, so no capture is posted to a destroyed AnalysisRun.
  struct HandOff {
    std::mutex lock;
    AnalysisRun* run = nullptr;
  };
  void captured(quint64 id, const vigil::gui::CapturedSet& set);
  void showCaptureProgress();
  void captureFailed(quint64 id, const QString& message, bool cancelled);
  void solved();
  // Not busy any more, and says so with failed() (solved() does the same with finished()).
  void fail(const QString& message, bool cancelled);

  CaptureWorker* worker_;
  std::shared_ptr<HandOff> handOff_ = std::make_shared<HandOff>();
  QFutureWatcher<AnalysisResult> watcher_;
  quint64 id_ = 0;
  quint64 solveId_ = 0;  // id_ of the solve the watcher runs
  bool busy_ = false;
  bool cancelRequested_ = false;
  double captureFraction_ = -1;  // the capture's progress to say next; < 0: none queued
  std::shared_ptr<vigil::CancellableProgress> solveProgress_;  // the running solve's
  // Before tree_: its initializer writes the reason into it (a workstation without its
  // object tree crashed here instead of saying so; the soak's copy outside the build found it).
  QString treeProblem_;
  std::shared_ptr<const vigil::ObjectClassifier> tree_;
  int settleMs_ = -1;
  QRect roi_;
  QVector<QRect> people_;
  QVector<QPointF> feet_;
  QSize peopleFrame_;
};

}  // namespace vigil::gui

Q_DECLARE_METATYPE(vigil::gui::AnalysisResult)
