#pragma once
// Illuminate & analyse, as wiring: asks the capture worker for one capture sequence (in the
// capture thread, which owns the camera), then runs the photometric solve (and the verdict,
// when the build has a classifier) on a QtConcurrent worker, and reports back by signals.
// The GUI thread only starts, cancels and receives; nothing here blocks it.

#include "capture_worker.h"
#include "vigil/photometric/normal_map.h"
#include "vigil/widgets/profile_chart.h"

#include <QFutureWatcher>
#include <QMap>
#include <QObject>
#include <QRect>
#include <QString>
#include <QVector>

namespace vigil::gui {

struct AnalysisResult {
  QRect roi;                 // image pixels
  vigil::NormalMap map;      // the maps inside roi (roi-sized)
  double validFraction = 0;  // of roi
  double captureMs = 0;
  double solveMs = 0;
  bool hasVerdict = false;   // false: this build has no classifier
  QString verdict;           // knife, umbrella, uncertain
  QString shape;             // the fitted template: half-cylinder, prism, cuboid
  double confidence = 0;
  QString reason;
  QMap<QString, double> distances;
  // The normals' profile across the item (with a verdict): position t across the item in
  // [-1, 1], the measured N_x / N_z (medians along the item) and each template's (engine name
  // → values) at the same t. Empty without a verdict or without valid pixels on the item.
  QVector<double> profileOffset, profileNx, profileNz;
  QMap<QString, QVector<double>> templateNx, templateNz;
  QString error;             // non-empty: the solve failed (the rest is unset)
  CapturedSet capture;       // the frames analysed (whole pictures), kept for the evidence
};

// The profile of a result as the verdict panel's chart takes it (empty when there is none).
vigil::widgets::ProfileSet profileSetOf(const AnalysisResult& result);

// Whether this build links the engine's classifier.
bool classificationAvailable();

// The analysis of one captured set inside roi (any thread). Never throws: failures come
// back in AnalysisResult::error.
AnalysisResult analyseCapture(const CapturedSet& set, const QRect& roi);

class AnalysisRun : public QObject {
  Q_OBJECT

 public:
  explicit AnalysisRun(CaptureWorker* worker, QObject* parent = nullptr);
  ~AnalysisRun() override;

  bool busy() const { return busy_; }
  // The settle time after each light switch (ms).
  void setSettleMs(int ms) { settleMs_ = ms; }

 public slots:
  // Ignored while busy or for an empty roi.
  void start(const QRect& roi);
  void cancel();

 signals:
  void started();
  // fraction in [0, 1]; text for a person, translated.
  void progress(double fraction, const QString& text);
  void finished(const vigil::gui::AnalysisResult& result);
  // A failure, or a cancellation (cancelled = true); the lights are off either way.
  void failed(const QString& message, bool cancelled);

 private:
  void captured(quint64 id, const vigil::gui::CapturedSet& set);
  void captureFailed(quint64 id, const QString& message, bool cancelled);
  void solved();
  void end();

  CaptureWorker* worker_;
  QFutureWatcher<AnalysisResult> watcher_;
  quint64 id_ = 0;
  quint64 solveId_ = 0;  // id_ of the solve the watcher runs
  bool busy_ = false;
  bool cancelRequested_ = false;
  int settleMs_ = 100;
  QRect roi_;
};

}  // namespace vigil::gui

Q_DECLARE_METATYPE(vigil::gui::AnalysisResult)
