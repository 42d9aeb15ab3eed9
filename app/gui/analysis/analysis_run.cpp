#include "analysis/analysis_run.h"

#include "vigil/calib/item_distance.h"

#include "resource_dir.h"
#include "vigil/classify/object_classifier.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace vigil::gui {
namespace {

// A finished capture on its way from the worker's thread to the GUI thread's AnalysisRun.
class CapturedEvent : public QEvent {
 public:
  CapturedEvent(quint64 id, CapturedSet set) : QEvent(type()), id(id), set(std::move(set)) {}
  static QEvent::Type type() {
    static const auto t = static_cast<QEvent::Type>(QEvent::registerEventType());
    return t;
  }
  const quint64 id;
  const CapturedSet set;
};

}  // namespace

vigil::widgets::ProfileSet profileSetOf(const AnalysisResult& result) {
  vigil::widgets::ProfileSet set;
  if (!result.analysis) return set;
  const CrossProfile& profile = result.analysis->fit.profile;
  auto points = [&](const std::vector<double>& values) {
    QVector<QPointF> p;
    for (std::size_t i = 0; i < values.size() && i < profile.offset.size(); ++i)
      p.append(QPointF(profile.offset[i], values[i]));
    return p;
  };
  if (profile.offset.empty()) return set;
  set.measuredNx = points(profile.measuredNx);
  set.measuredNz = points(profile.measuredNz);
  for (const auto& [kind, nx] : profile.templateNx) {
    const QString name = QString::fromLatin1(toString(kind));
    set.templateNx.insert(name, points(nx));
    set.templateNz.insert(name, points(profile.templateNz.at(kind)));
  }
  return set;
}

QMap<QString, double> distancesOf(const AnalysisResult& result) {
  QMap<QString, double> out;
  if (!result.analysis) return out;
  for (const auto& [kind, d] : result.analysis->fit.distances) out.insert(QString::fromLatin1(toString(kind)), d);
  return out;
}

std::shared_ptr<const ObjectClassifier> loadObjectTree(QString* problem) {
  QString path = qEnvironmentVariable("VIGIL_OBJECT_TREE");
  try {
    if (path.isEmpty()) path = QString::fromStdString(app::findResource("object_tree.yml"));
    return std::make_shared<const ObjectClassifier>(ObjectClassifier::load(path.toStdString()));
  } catch (const std::exception& e) {
    if (problem) *problem = AnalysisRun::tr("no usable object tree: %1").arg(QString::fromStdString(e.what()));
    return nullptr;
  }
}

AnalysisResult analyseCapture(const CapturedSet& set, const QRect& roi, const ObjectClassifier* tree,
                              Progress& progress, std::optional<cv::Point2d> holderFoot) {
  AnalysisResult result;
  result.roi = roi;
  result.captureMs = set.totalMs;
  result.capture = set;
  try {
    QElapsedTimer timer;
    timer.start();
    const cv::Rect r = cv::Rect(roi.x(), roi.y(), roi.width(), roi.height()) &
                       cv::Rect(0, 0, set.ambient.cols, set.ambient.rows);
    if (r.width < 1 || r.height < 1) {
      result.error = AnalysisRun::tr("the region lies outside the camera picture");
      return result;
    }
    RegionAnalysisOptions options = set.analysisOptions(holderFoot);
    options.classifier = tree;
    auto analysis = std::make_shared<RegionAnalysis>(
        analyseRegion(set.lightCapture(options.geometry), r, options, progress));
    result.map = analysis->regionNormals();
    result.validFraction = result.map.validFraction();
    result.analysis = std::move(analysis);
    result.solveMs = timer.nsecsElapsed() / 1e6;
  } catch (const Cancelled&) {
    result.error = AnalysisRun::tr("cancelled");
  } catch (const std::exception& e) {
    result.error = QString::fromStdString(e.what());
  }
  return result;
}

AnalysisRun::AnalysisRun(CaptureWorker* worker, QObject* parent)
    : QObject(parent), worker_(worker), tree_(loadObjectTree(&treeProblem_)) {
  qRegisterMetaType<vigil::gui::CapturedSet>();
  qRegisterMetaType<vigil::gui::AnalysisResult>();
  connect(worker_, &CaptureWorker::sequenceProgress, this,
          [this](quint64 id, double fraction, const QString&) {
            if (id != id_ || !busy_ || cancelRequested_ || solveId_ == id) return;
            // Said after what is queued now (the status line repaints the whole window at
            // once): the finished capture, queued meanwhile, goes to the solve first, and
            // the sequence's last steps, stale by then, are not said at all.
            const bool queued = captureFraction_ >= 0;
            captureFraction_ = fraction;
            if (!queued) QMetaObject::invokeMethod(this, &AnalysisRun::showCaptureProgress, Qt::QueuedConnection);
          });
  // The capture goes to the solve ahead of what the GUI thread has queued meanwhile (the last
  // light frame's picture, the sequence's last progress and light states, each of which
  // repaints): a posted event of high priority, sent from the worker's thread.
  handOff_->run = this;
  connect(
      worker_, &CaptureWorker::sequenceFinished, this,
      [handOff = handOff_](quint64 id, const CapturedSet& set) {
        const std::lock_guard<std::mutex> lock(handOff->lock);
        if (handOff->run)
          QCoreApplication::postEvent(handOff->run, new CapturedEvent(id, set), Qt::HighEventPriority);
      },
      Qt::DirectConnection);
  connect(worker_, &CaptureWorker::sequenceFailed, this, &AnalysisRun::captureFailed);
  connect(&watcher_, &QFutureWatcher<AnalysisResult>::finished, this, &AnalysisRun::solved);
}

AnalysisRun::~AnalysisRun() {
  {
    const std::lock_guard<std::mutex> lock(handOff_->lock);
    handOff_->run = nullptr;
  }
  if (worker_) worker_->cancelSequence();
  watcher_.waitForFinished();
}

void AnalysisRun::start(const QRect& roi) {
  if (busy_ || roi.isEmpty()) return;
  busy_ = true;
  cancelRequested_ = false;
  captureFraction_ = -1;  // a previous run's, not said
  roi_ = roi;
  const quint64 id = ++id_;
  emit started();
  emit progress(0.0, tr("Capturing…"));
  const int settle = settleMs_;
  CaptureWorker* worker = worker_;
  // The rectangle goes with the sequence: each light frame must show its light there.
  QMetaObject::invokeMethod(
      worker_, [worker, id, settle, roi] { worker->runSequence(id, settle, roi); }, Qt::QueuedConnection);
}

void AnalysisRun::cancel() {
  if (!busy_ || cancelRequested_) return;
  cancelRequested_ = true;
  worker_->cancelSequence();
  // A running analysis stops at its next stage; its result is dropped.
  if (watcher_.isRunning()) {
    if (solveProgress_) solveProgress_->cancel();
    fail(tr("Analysis cancelled"), true);
  }
}

void AnalysisRun::showCaptureProgress() {
  const double fraction = captureFraction_;
  captureFraction_ = -1;
  if (fraction < 0 || !busy_ || cancelRequested_ || solveId_ == id_) return;
  // The capture is the first 80 %; the solve the rest.
  emit progress(0.8 * fraction, tr("Capturing… %1 %").arg(qRound(100.0 * fraction)));
}

bool AnalysisRun::event(QEvent* event) {
  if (event->type() == CapturedEvent::type()) {
    const auto* e = static_cast<const CapturedEvent*>(event);
    captured(e->id, e->set);
    return true;
  }
  return QObject::event(event);
}

void AnalysisRun::captured(quint64 id, const CapturedSet& set) {
  if (id != id_ || !busy_) return;
  if (cancelRequested_) {
    fail(tr("Analysis cancelled"), true);
    return;
  }
  solveId_ = id;
  solveProgress_ = std::make_shared<CancellableProgress>();
  const auto progress = solveProgress_;
  const auto tree = tree_;
  const QString treeProblem = treeProblem_;
  const QRect roi = roi_;
  // The holder's foot among the people seen now, in the capture's pixels.
  std::vector<cv::Rect> boxes;
  std::vector<cv::Point2d> feet;
  const double sx = peopleFrame_.width() > 0 ? double(set.ambient.cols) / peopleFrame_.width() : 1.0;
  const double sy = peopleFrame_.height() > 0 ? double(set.ambient.rows) / peopleFrame_.height() : 1.0;
  for (int k = 0; k < people_.size() && k < feet_.size(); ++k) {
    const QRect& b = people_[k];
    boxes.emplace_back(qRound(b.x() * sx), qRound(b.y() * sy), qRound(b.width() * sx), qRound(b.height() * sy));
    feet.emplace_back(feet_[k].x() * sx, feet_[k].y() * sy);
  }
  const std::optional<cv::Point2d> foot =
      holderFoot(boxes, feet, cv::Rect(roi.x(), roi.y(), roi.width(), roi.height()));
  watcher_.setFuture(QtConcurrent::run([set, roi, tree, treeProblem, progress, foot] {
    AnalysisResult r = analyseCapture(set, roi, tree.get(), *progress, foot);
    r.objectTreeProblem = treeProblem;
    return r;
  }));
  // Said once the solve runs: the progress bar and status line repaint at once.
  emit this->progress(0.8, tr("Computing the normals…"));
}

void AnalysisRun::setPeople(const QVector<QRect>& people, const QVector<QPointF>& feet, const QSize& frameSize) {
  people_ = people;
  feet_ = feet;
  peopleFrame_ = frameSize;
}

void AnalysisRun::captureFailed(quint64 id, const QString& message, bool cancelled) {
  if (id != id_ || !busy_) return;
  if (cancelled || cancelRequested_)
    fail(tr("Analysis cancelled"), true);
  else
    fail(tr("Capture failed: %1").arg(message), false);
}

void AnalysisRun::solved() {
  const AnalysisResult result = watcher_.result();
  if (!busy_ || solveId_ != id_) return;  // cancelled meanwhile
  if (!result.error.isEmpty()) {
    fail(tr("Analysis failed: %1").arg(result.error), false);
    return;
  }
  emit progress(1.0, tr("Done"));  // still busy: the window shows a running analysis
  busy_ = false;
  cancelRequested_ = false;
  emit finished(result);
}

void AnalysisRun::fail(const QString& message, bool cancelled) {
  busy_ = false;
  cancelRequested_ = false;
  emit failed(message, cancelled);
}

}  // namespace vigil::gui
