#include "analysis_run.h"

#include "vigil/photometric/photometric_stereo.h"
#ifdef VIGIL_HAVE_CLASSIFY
#include "vigil/classify/verdict.h"
#endif

#include "vigil/widgets/distance_chart.h"

#include <QElapsedTimer>
#include <QLocale>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>
#include <exception>

namespace vigil::gui {

bool classificationAvailable() {
#ifdef VIGIL_HAVE_CLASSIFY
  return true;
#else
  return false;
#endif
}

vigil::widgets::ProfileSet profileSetOf(const AnalysisResult& result) {
  vigil::widgets::ProfileSet set;
  auto points = [&](const QVector<double>& values) {
    QVector<QPointF> p;
    for (qsizetype i = 0; i < values.size() && i < result.profileOffset.size(); ++i)
      p.append(QPointF(result.profileOffset[i], values[i]));
    return p;
  };
  if (result.profileOffset.isEmpty()) return set;
  set.measuredNx = points(result.profileNx);
  set.measuredNz = points(result.profileNz);
  for (auto it = result.templateNx.cbegin(); it != result.templateNx.cend(); ++it)
    set.templateNx.insert(it.key(), points(it.value()));
  for (auto it = result.templateNz.cbegin(); it != result.templateNz.cend(); ++it)
    set.templateNz.insert(it.key(), points(it.value()));
  return set;
}

#ifdef VIGIL_HAVE_CLASSIFY
namespace {

// The verdict's reason in the operator's language, from what decided it and its numbers
// (the engine's own `reason` is English).
QString reasonText(const Verdict& v) {
  const QLocale locale;
  const QString shape = widgets::DistanceChart::displayName(QString::fromLatin1(toString(v.fit.best)));
  const auto d = v.fit.distances.find(v.fit.best);
  const QString distance = locale.toString(d == v.fit.distances.end() ? 0.0 : d->second, 'f', 3);
  const QString curvature = locale.toString(v.fit.curvature, 'f', 2);
  const QString fits = AnalysisRun::tr("%1 fits best (d %2, curvature %3)").arg(shape, distance, curvature);
  switch (v.reasonCode) {
    case VerdictReason::TooFewValid:
      return AnalysisRun::tr("only %1 % of the item's pixels are valid: item in shadow, saturated or too dark")
          .arg(locale.toString(100.0 * v.fit.coveredFraction(), 'f', 0));
    case VerdictReason::AlongBaseline:
      return AnalysisRun::tr("item axis lies along the light baseline (%1 degrees from vertical): curvature not "
                             "observable with these two lights")
          .arg(locale.toString(std::abs(v.item.axisAngleDeg), 'f', 0));
    case VerdictReason::NoTemplateFits:
      return AnalysisRun::tr("no template fits the item (nearest: %1, d %2, curvature %3): the item was not found "
                             "inside the rectangle, or it is another shape")
          .arg(shape, distance, curvature);
    case VerdictReason::Faceted:
      return AnalysisRun::tr("%1: faceted, neither a flat blade nor a rounded canopy").arg(fits);
    case VerdictReason::FlatOnlyTilted: {
      const auto facing = v.fit.untiltedDistances.find(ShapeKind::Cuboid);
      return AnalysisRun::tr("the item looks flat only once tilted by %1 degrees (cuboid d %2, facing the camera %3): "
                             "a tilted blade cannot be told from a curve the lights do not see")
          .arg(locale.toString(v.fit.tiltDeg, 'f', 0), distance,
               locale.toString(facing == v.fit.untiltedDistances.end() ? 0.0 : facing->second, 'f', 3));
    }
    case VerdictReason::TooClose:
      return AnalysisRun::tr("%1, but the templates are too close to tell (confidence %2)")
          .arg(fits, locale.toString(v.confidence, 'f', 2));
    case VerdictReason::Decided:
      return v.fit.best == ShapeKind::Cuboid ? AnalysisRun::tr("%1: flat like a blade").arg(fits)
                                             : AnalysisRun::tr("%1: rounded like a folded umbrella").arg(fits);
  }
  return QString::fromStdString(v.reason);
}

}  // namespace
#endif

AnalysisResult analyseCapture(const CapturedSet& set, const QRect& roi) {
  AnalysisResult result;
  result.roi = roi;
  result.captureMs = set.totalMs;
  result.capture = set;
  try {
    QElapsedTimer timer;
    timer.start();
    PhotometricOptions options = PhotometricOptions::policy();
    options.focalPx = set.focalPx;
    options.nearDistance = set.nearDistance;
    const PhotometricStereo solver(set.lights, options);
    // Solved on the whole frame (near lights are modelled through the full image's
    // pinhole), then cut to the region.
    const NormalMap full = solver.solveImages(set.lit, set.ambient);
    const cv::Rect r = cv::Rect(roi.x(), roi.y(), roi.width(), roi.height()) &
                       cv::Rect(0, 0, full.width(), full.height());
    if (r.width < 1 || r.height < 1) {
      result.error = AnalysisRun::tr("the region lies outside the camera picture");
      return result;
    }
    auto cut = [&r](const cv::Mat& m) { return m.empty() ? cv::Mat() : m(r).clone(); };
    result.map.nx = cut(full.nx);
    result.map.ny = cut(full.ny);
    result.map.nz = cut(full.nz);
    result.map.albedo = cut(full.albedo);
    result.map.mask = cut(full.mask);
    result.map.completed = cut(full.completed);
    result.validFraction = result.map.validFraction();
#ifdef VIGIL_HAVE_CLASSIFY
    const Verdict verdict = classifyRoi(solver, set.lit, set.ambient, r);
    result.hasVerdict = true;
    result.verdict = QString::fromStdString(verdict.verdict);
    result.shape = QString::fromLatin1(toString(verdict.shape));
    result.confidence = verdict.confidence;
    result.reason = reasonText(verdict);
    for (const auto& [name, d] : verdict.distances)
      result.distances.insert(QString::fromStdString(name), d);
    const CrossProfile& profile = verdict.fit.profile;
    auto qvec = [](const std::vector<double>& v) { return QVector<double>(v.begin(), v.end()); };
    result.profileOffset = qvec(profile.offset);
    result.profileNx = qvec(profile.measuredNx);
    result.profileNz = qvec(profile.measuredNz);
    for (const auto& [kind, nx] : profile.templateNx) {
      const QString name = QString::fromLatin1(toString(kind));
      result.templateNx.insert(name, qvec(nx));
      result.templateNz.insert(name, qvec(profile.templateNz.at(kind)));
    }
#endif
    result.solveMs = timer.nsecsElapsed() / 1e6;
  } catch (const std::exception& e) {
    result.error = QString::fromStdString(e.what());
  }
  return result;
}

AnalysisRun::AnalysisRun(CaptureWorker* worker, QObject* parent)
    : QObject(parent), worker_(worker) {
  qRegisterMetaType<vigil::gui::CapturedSet>();
  qRegisterMetaType<vigil::gui::AnalysisResult>();
  connect(worker_, &CaptureWorker::sequenceProgress, this,
          [this](quint64 id, double fraction, const QString&) {
            if (id != id_ || !busy_ || cancelRequested_) return;
            // The capture is the first 80 %; the solve the rest.
            emit progress(0.8 * fraction,
                          tr("Capturing… %1 %").arg(qRound(100.0 * fraction)));
          });
  connect(worker_, &CaptureWorker::sequenceFinished, this, &AnalysisRun::captured);
  connect(worker_, &CaptureWorker::sequenceFailed, this, &AnalysisRun::captureFailed);
  connect(&watcher_, &QFutureWatcher<AnalysisResult>::finished, this, &AnalysisRun::solved);
}

AnalysisRun::~AnalysisRun() {
  if (worker_) worker_->cancelSequence();
  watcher_.waitForFinished();
}

void AnalysisRun::start(const QRect& roi) {
  if (busy_ || roi.isEmpty()) return;
  busy_ = true;
  cancelRequested_ = false;
  roi_ = roi;
  const quint64 id = ++id_;
  emit started();
  emit progress(0.0, tr("Capturing…"));
  const int settle = settleMs_;
  CaptureWorker* worker = worker_;
  QMetaObject::invokeMethod(
      worker_, [worker, id, settle] { worker->runSequence(id, settle); }, Qt::QueuedConnection);
}

void AnalysisRun::cancel() {
  if (!busy_ || cancelRequested_) return;
  cancelRequested_ = true;
  worker_->cancelSequence();
  // A solve already running cannot be interrupted; its result is dropped.
  if (watcher_.isRunning()) {
    end();
    emit failed(tr("Analysis cancelled"), true);
  }
}

void AnalysisRun::captured(quint64 id, const CapturedSet& set) {
  if (id != id_ || !busy_) return;
  if (cancelRequested_) {
    end();
    emit failed(tr("Analysis cancelled"), true);
    return;
  }
  emit progress(0.8, tr("Computing the normals…"));
  solveId_ = id;
  watcher_.setFuture(QtConcurrent::run(analyseCapture, set, roi_));
}

void AnalysisRun::captureFailed(quint64 id, const QString& message, bool cancelled) {
  if (id != id_ || !busy_) return;
  end();
  if (cancelled || cancelRequested_)
    emit failed(tr("Analysis cancelled"), true);
  else
    emit failed(tr("Capture failed: %1").arg(message), false);
}

void AnalysisRun::solved() {
  const AnalysisResult result = watcher_.result();
  if (!busy_ || solveId_ != id_) return;  // cancelled meanwhile
  end();
  if (!result.error.isEmpty()) {
    emit failed(tr("Analysis failed: %1").arg(result.error), false);
    return;
  }
  emit progress(1.0, tr("Done"));
  emit finished(result);
}

void AnalysisRun::end() {
  busy_ = false;
  cancelRequested_ = false;
}

}  // namespace vigil::gui
