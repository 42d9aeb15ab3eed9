#include "station/capture_worker.h"

#include "vigil/core/error.h"
#include "vigil/core/progress.h"
#include "vigil/hw/capture/capture_sequence.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/hw/camera/camera_probe.h"
#include "vigil/widgets/health/camera_health_table.h"
#include "vigil/widgets/common/image_conversion.h"

#include <QMetaObject>

#include <functional>
#include <QThread>

#include <algorithm>
#include <exception>

namespace vigil::gui {
namespace {

// The sequence's progress, reported to the GUI with the lights' states at every step.
class SequenceProgress : public Progress {
 public:
  SequenceProgress(CaptureWorker* worker, quint64 id, const std::atomic<bool>& cancel,
                   std::function<void()> lightsChanged)
      : worker_(worker), id_(id), cancel_(cancel), lightsChanged_(std::move(lightsChanged)) {}
  void report(double fraction, const std::string& step) override {
    lightsChanged_();
    emit worker_->sequenceProgress(id_, fraction, QString::fromStdString(step));
  }
  bool cancelled() const override { return cancel_.load(); }

 private:
  CaptureWorker* worker_;
  quint64 id_;
  const std::atomic<bool>& cancel_;
  std::function<void()> lightsChanged_;
};

// The camera as the capture sequence sees it, with every frame it receives shown live: the
// operator watches the lights flash and the video does not freeze for the sequence. Stale
// frames are grabbed one by one for that (FrameSource's default grabExposedAfter) instead of
// being skipped unseen.
class ShownCamera : public hw::FrameSource {
 public:
  ShownCamera(hw::FrameSource& camera, std::function<void(const hw::Frame&)> show)
      : camera_(camera), show_(std::move(show)) {}
  // When the last frame came from the camera (before it was shown).
  hw::Clock::time_point lastFrameAt() const { return lastFrameAt_; }
  std::string name() const override { return camera_.name(); }
  double nominalFps() const override { return camera_.nominalFps(); }
  std::optional<hw::Frame> grab(std::chrono::milliseconds timeout) override {
    std::optional<hw::Frame> frame = camera_.grab(timeout);
    if (frame) {
      lastFrameAt_ = hw::Clock::now();
      show_(*frame);
    }
    return frame;
  }

 private:
  hw::FrameSource& camera_;
  std::function<void(const hw::Frame&)> show_;
  hw::Clock::time_point lastFrameAt_{};
};

}  // namespace

RegionAnalysisOptions CapturedSet::analysisOptions(std::optional<cv::Point2d> holderFoot) const {
  RegionAnalysisOptions o;
  o.photometric = PhotometricOptions::policy();
  o.photometric.focalPx = focalPx;
  o.photometric.principalPoint = principalPoint;
  o.photometric.nearDistance = nearDistance;
  o.geometry = geometry;
  if (floor && holderFoot) {
    if (const std::optional<double> depth = floorDepth(*floor, holderFoot->x, holderFoot->y)) {
      o.photometric.nearDistance = *depth;
      o.geometry = GeometrySource::Floor;
    }
  }
  // The item's size in metres for the tree, when the distance is measured.
  if ((o.geometry == GeometrySource::Floor || o.geometry == GeometrySource::LightsAim ||
       o.geometry == GeometrySource::Depth) && focalPx > 0)
    o.metresPerPixel = o.photometric.nearDistance / focalPx;
  // The depth, when the sensor gave a frame, takes over the distance (analyseRegion).
  if (depth) o.depth = &*depth;
  o.depthMissing = depthMissing;
  o.depthMissingDetail = depthMissingDetail;
  return o;
}

LightCapture CapturedSet::lightCapture(GeometrySource used) const {
  LightCapture capture{lit, ambient, lights};
  if (used == GeometrySource::Uncalibrated)
    for (LightSource& l : capture.lights) l = LightSource::distant(l.direction, l.intensity);
  return capture;
}

CaptureWorker::CaptureWorker(hw::StationConfig station, hw::RigDevices devices, QObject* parent)
    : QObject(parent), station_(std::move(station)), devices_(std::move(devices)) {
  if (station_.cameras.empty()) station_ = hw::simulatedStation({});
}

CaptureWorker::~CaptureWorker() { switchAllOff(); }

void CaptureWorker::acknowledgeFrame() {
  int expected = framesInFlight_.load();
  while (expected > 0 && !framesInFlight_.compare_exchange_weak(expected, expected - 1)) {
  }
}

void CaptureWorker::switchAllOff() noexcept {
  if (lights_) lights_->allOff();
}

QVector<bool> CaptureWorker::lightStates() const {
  QVector<bool> states;
  if (lights_)
    for (bool on : lights_->states()) states.push_back(on);
  return states;
}

void CaptureWorker::open() {
  if (openCurrent()) QMetaObject::invokeMethod(this, &CaptureWorker::step, Qt::QueuedConnection);
}

bool CaptureWorker::openCurrent() {
  try {
    rig_ = hw::openRig(liveConfig(), devices_);
    camera_ = &rig_->camera();
    lights_ = rig_->lights();
    if (lights_) lights_->allOff();
  } catch (const std::exception& e) {
    closeCurrent();
    emit failed(QString::fromStdString(e.what()));
    return false;
  }
  const hw::CameraConfig& c = liveConfig();
  rig_->setCameraEventListener([this](const hw::CameraEvent& e) {
    emit cameraEvent(QString::fromStdString(e.camera), QString::fromLatin1(hw::toString(e.kind)),
                     QString::fromStdString(hw::toIso8601Utc(e.atUtc)), QString::fromStdString(e.detail));
  });
  cv::Size size;
  if (c.source.kind == hw::SourceKind::Sim) {
    size = cv::Size(c.source.sim.width, c.source.sim.height);
    streamStart_ = rig_->simulatedClockStart().value_or(hw::Clock::now());
  } else {
    // A real camera tells its size with its first frame; one that does not answer yet is
    // shown offline and reopened on its own (its size comes with its first frame).
    try {
      if (std::optional<hw::Frame> first = camera_->grab(std::chrono::milliseconds(3000))) {
        size = first->image.size();
        streamStart_ = first->exposure;
      }
    } catch (const std::exception&) {
    }
  }
  openDepth();
  announce(size);
  return true;
}

void CaptureWorker::announce(const cv::Size& size) {
  const hw::CameraConfig& c = liveConfig();
  frameSize_ = size;
  widgets::StationInfo info;
  info.sourceName = QString::fromStdString(c.name);
  if (c.source.kind == hw::SourceKind::Sim) {
    info.scene = QString::fromStdString(c.source.sim.scene);
    info.seed = c.source.sim.seed;
  }
  info.frameSize = QSize(frameSize_.width, frameSize_.height);
  info.nominalFps = camera_->nominalFps();
  info.lightCount = lights_ ? lights_->lightCount() : 0;
  info.source = QString::fromStdString(c.source.describe());
  if (c.calibration && !frameSize_.empty()) {
    try {
      const hw::CameraCalibration k = c.calibration->scaledTo(frameSize_.width, frameSize_.height);
      info.calibrated = true;
      info.focalPx = k.focalPx;
      info.cameraHeightM = k.heightM.value_or(0.0);
    } catch (const std::exception&) {
      info.calibrated = false;  // for pictures of another shape: not this camera's any more
    }
  }
  for (const hw::CameraConfig& camera : station_.cameras) info.cameras.push_back(QString::fromStdString(camera.name));
  info.cameraIndex = current_;
  // The lights (all off) before the camera: whoever hears that another camera is live already
  // knows that the lights of the one before went off.
  reportLights();
  emit opened(info);
  emit zonesFound(stationZones());
}

void CaptureWorker::reportHealth() {
  if (!rig_) return;
  const hw::CameraHealth health = rig_->health();
  const widgets::TileHealth tile = widgets::tileHealth(health);
  emit cameraHealth(current_, tile.text, tile.healthy);
  emit cameraHealthRecord(current_, health);
}

bool CaptureWorker::openDepth() {
  depth_.reset();
  depthFailure_ = DepthFallback::None;
  depthProblem_.clear();
  const hw::CameraConfig& c = liveConfig();
  if (!c.depth) return false;
  try {
    if (const auto& k = c.depth->intrinsics) {
      try {
        hw::checkDepthIntrinsics({(*k)[0], (*k)[1], (*k)[2], (*k)[3], static_cast<int>((*k)[4]), static_cast<int>((*k)[5])},
                                 "camera \"" + c.name + "\"'s depth sensor");
      } catch (const std::exception&) {
        depthFailure_ = DepthFallback::BadIntrinsics;
        throw;
      }
    }
    depth_ = hw::openCameraDepth(c, devices_.simClock);
    return true;
  } catch (const std::exception& e) {
    if (depthFailure_ == DepthFallback::None) depthFailure_ = DepthFallback::NoFrame;
    depthProblem_ = std::string("the depth sensor could not be opened: ") + e.what();
    return false;
  }
}

void CaptureWorker::grabDepth(CapturedSet& set) {
  if (!liveConfig().depth) return;
  // A sensor lost at the last sequence (or never opened) is tried again each time.
  if (!depth_ && !openDepth()) {
    set.depthMissing = depthFailure_;
    set.depthMissingDetail = depthProblem_;
    return;
  }
  const auto wait = std::chrono::milliseconds(std::max(300, static_cast<int>(3000.0 / depth_->nominalFps())));
  try {
    const std::optional<hw::DepthFrame> f = depth_->grab(wait);
    if (!f) {
      set.depthMissing = DepthFallback::NoFrame;
      set.depthMissingDetail = "the depth sensor " + depth_->name() + " gave no frame within " +
                               std::to_string(wait.count()) + " ms";
      return;
    }
    DepthImage d;
    d.depthMm = f->depthMm;
    d.cloud = f->cloud;
    d.fx = f->intrinsics.fx, d.fy = f->intrinsics.fy, d.cx = f->intrinsics.cx, d.cy = f->intrinsics.cy;
    d.colourFromDepth = f->colourFromDepth;
    set.depth = std::move(d);
  } catch (const InputError& e) {
    set.depthMissing = DepthFallback::BadFrame;
    set.depthMissingDetail = e.what();
  } catch (const std::exception& e) {
    // Unplugged, ended or failed: let it go; the next sequence opens it again.
    depth_.reset();
    set.depthMissing = DepthFallback::NoFrame;
    set.depthMissingDetail = e.what();
  }
}

void CaptureWorker::closeCurrent() {
  depth_.reset();
  camera_ = nullptr;
  lights_ = nullptr;
  rig_.reset();
}

void CaptureWorker::announceZones() {
  if (rig_) emit zonesFound(stationZones());
}

void CaptureWorker::setCameraConfig(int index, const hw::CameraConfig& camera) {
  if (index < 0 || index >= static_cast<int>(station_.cameras.size())) return;
  hw::CameraConfig& old = station_.cameras[static_cast<std::size_t>(index)];
  // What the rig's devices are made from; placements, timing and calibration are read at
  // each sequence.
  const hw::SimSourceConfig &a = old.source.sim, &b = camera.source.sim;
  const bool simChanged = a.width != b.width || a.height != b.height || a.deliveryDelayFrames != b.deliveryDelayFrames ||
                          a.streamBufferFrames != b.streamBufferFrames || a.depthMount != b.depthMount;
  const bool reopen = old.source.describe() != camera.source.describe() || old.source.kind != camera.source.kind ||
                      old.source.fps != camera.source.fps || simChanged || old.lights.kind != camera.lights.kind ||
                      old.lights.serial != camera.lights.serial || old.lights.relays != camera.lights.relays ||
                      old.watchdogMs != camera.watchdogMs || old.lightCount() != camera.lightCount();
  old = camera;
  if (index != current_ || !rig_) return;
  if (reopen) {
    const bool looping = camera_ != nullptr;
    if (cycling_) stopCycling();
    switchAllOff();
    closeCurrent();
    if (openCurrent() && !looping) QMetaObject::invokeMethod(this, &CaptureWorker::step, Qt::QueuedConnection);
  } else {
    announce(frameSize_);  // the calibration and the rest show at once
  }
}

void CaptureWorker::switchCamera(int index) {
  if (index < 0 || index >= static_cast<int>(station_.cameras.size()) || (index == current_ && camera_)) return;
  const bool looping = camera_ != nullptr;
  if (cycling_) stopCycling();
  switchAllOff();
  closeCurrent();
  current_ = index;
  if (openCurrent() && !looping)
    QMetaObject::invokeMethod(this, &CaptureWorker::step, Qt::QueuedConnection);
}

void CaptureWorker::step() {
  // One grab per event-loop turn: queued light commands and QThread::quit() are handled
  // between two grabs (at most grabTimeout_ apart).
  if (!camera_ || QThread::currentThread()->isInterruptionRequested()) return;
  if (cycling_) {
    stepCycling();
    if (camera_) QMetaObject::invokeMethod(this, &CaptureWorker::step, Qt::QueuedConnection);
    return;
  }
  try {
    if (std::optional<hw::Frame> frame = camera_->grab(grabTimeout_)) {
      deliver(*frame, true);
    } else if (hw::Clock::now() - lastHealth_ > std::chrono::milliseconds(500)) {
      lastHealth_ = hw::Clock::now();
      reportHealth();  // offline: the tile says since when
    }
  } catch (const std::exception& e) {
    closeCurrent();
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  QMetaObject::invokeMethod(this, &CaptureWorker::step, Qt::QueuedConnection);
}

void CaptureWorker::deliver(const hw::Frame& frame, bool ambient) {
  // A camera that came back with another size (or answered for the first time) is
  // announced again.
  if (frame.image.size() != frameSize_) {
    if (frameSize_.empty()) streamStart_ = frame.exposure;
    announce(frame.image.size());
  }
  if (hw::Clock::now() - lastHealth_ > std::chrono::milliseconds(500)) {
    lastHealth_ = hw::Clock::now();
    reportHealth();
  }
  if (ambient && rig_)
    emit sceneFrame(frame.image, std::chrono::duration<double>(frame.exposure - streamStart_).count());
  if (framesInFlight_.load() >= kMaxFramesInFlight) return;
  QImage image = widgets::toQImage(frame.image);
  ++framesInFlight_;
  emit frameReady(
      image, frame.sequence,
      std::chrono::duration_cast<std::chrono::nanoseconds>(frame.exposure.time_since_epoch())
          .count());
}

void CaptureWorker::setLiveCycling(bool on, int settleMs) {
  cycleSettle_ = std::chrono::milliseconds(std::max(0, settleMs));
  if (on == cycling_) return;
  if (on && (!lights_ || lights_->lightCount() < 2)) return;
  if (!on) {
    stopCycling();
    return;
  }
  cycling_ = true;
  phase_ = 0;
  phaseFrames_.assign(static_cast<std::size_t>(lights_->lightCount()) + 1, cv::Mat());
}

void CaptureWorker::stopCycling() {
  cycling_ = false;
  phaseFrames_.clear();
  if (lights_) {
    lights_->allOff();
    reportLights();
  }
}

void CaptureWorker::stepCycling() {
  const int n = lights_->lightCount();
  try {
    // Only the lights whose state changes are switched (each switch is a device command).
    const std::vector<bool> now = lights_->states();
    bool changed = false;
    for (int k = 1; k <= n; ++k) {
      const bool wanted = k == phase_;
      if (k - 1 < static_cast<int>(now.size()) && now[k - 1] == wanted) continue;
      lights_->set(k, wanted);
      changed = true;
    }
    if (changed) reportLights();
  } catch (const std::exception& e) {
    emit lightError(QString::fromStdString(e.what()));
    stopCycling();
    return;
  }
  const hw::Clock::time_point notBefore = hw::Clock::now() + cycleSettle_;
  std::optional<hw::Frame> frame;
  try {
    int discarded = 0;
    frame = camera_->grabExposedAfter(notBefore, grabTimeout_ + cycleSettle_, &discarded);
  } catch (const std::exception& e) {
    stopCycling();
    closeCurrent();
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  if (!frame) return;  // time-out: the same phase again
  deliver(*frame, phase_ == 0);
  phaseFrames_[static_cast<std::size_t>(phase_)] = frame->image;
  phase_ = (phase_ + 1) % (n + 1);
  for (const cv::Mat& m : phaseFrames_)
    if (m.empty()) return;
  CapturedSet set;
  set.ambient = phaseFrames_[0];
  set.lit.assign(phaseFrames_.begin() + 1, phaseFrames_.end());
  describeRig(set);
  emit liveSetReady(set, ++liveSerial_);
}

zones::CameraZones CaptureWorker::stationZones() const {
  zones::CameraZones z;
  z.camera = liveConfig().name;
  z.imageSize = frameSize_;
  const std::vector<cv::Point2d> quad = rig_ ? rig_->simulatedDangerBand() : std::vector<cv::Point2d>();
  if (quad.empty()) return z;
  zones::Zone painted;
  painted.name = "yellow band";  // the name `vigil-cli zones init` gives it
  painted.polygon = zones::clipToImage(quad, z.imageSize);
  if (painted.polygon.size() >= 3) z.zones.push_back(painted);
  return z;
}

void CaptureWorker::describeRig(CapturedSet& set) const {
  const hw::CameraConfig& c = liveConfig();
  set.lights = hw::lightSourcesOf(c);
  const bool calibrated = c.calibration.has_value();
  if (calibrated) {
    const hw::CameraCalibration k = c.calibration->scaledTo(set.ambient.cols, set.ambient.rows);
    set.focalPx = k.focalPx;
    set.principalPoint = cv::Point2d(k.cx, k.cy);
    if (k.heightM) set.floor = FloorCamera{k.focalPx, k.cx, k.cy, k.upCv(), *k.heightM};
  }
  if (calibrated && c.aimDistanceM > 0) {
    set.nearDistance = c.aimDistanceM;
    set.geometry = GeometrySource::LightsAim;
  } else {
    // No calibration, or no aim distance: distant lights, unless the floor under the holder's
    // feet gives the distance (analysisOptions).
    set.geometry = GeometrySource::Uncalibrated;
  }
}

void CaptureWorker::setLight(int light, bool on) {
  if (!lights_) return;
  if (cycling_) {
    emit lightError(tr("the lights are cycling for the live normals: switch Live normals off to "
                       "control them by hand"));
    reportLights();
    return;
  }
  try {
    lights_->set(light, on);
  } catch (const std::exception& e) {
    emit lightError(QString::fromStdString(e.what()));
  }
  reportLights();
}

void CaptureWorker::allOff() {
  if (!lights_) return;
  lights_->allOff();
  reportLights();
}

void CaptureWorker::runSequence(quint64 id, int settleMs, const QRect& region) {
  cancel_.store(false);
  if (!camera_) {
    emit sequenceFailed(id, tr("the camera is not running"), false);
    return;
  }
  if (!lights_) {
    emit sequenceFailed(id, tr("this camera has no lights"), false);
    return;
  }
  // The sequence switches the lights itself: the live cycle starts again after it.
  if (cycling_) {
    std::fill(phaseFrames_.begin(), phaseFrames_.end(), cv::Mat());
    phase_ = 0;
  }
  hw::CaptureOptions options;
  options.lights = lights_->lightCount();
  options.settle = std::chrono::milliseconds(settleMs >= 0 ? settleMs : liveConfig().settleMs);
  options.minRise = liveConfig().minRise;
  if (!region.isEmpty()) options.region = cv::Rect(region.x(), region.y(), region.width(), region.height());
  SequenceProgress progress(this, id, cancel_, [this] { reportLights(); });
  try {
    // Lit frames are not scene frames: the zone watch's background model skips them.
    ShownCamera shown(*camera_, [this](const hw::Frame& frame) { deliver(frame, false); });
    hw::CaptureResult result = hw::runCaptureSequence(shown, *lights_, options, progress);
    CapturedSet set;
    set.ambient = std::move(result.ambient);
    set.lit = std::move(result.lit);
    describeRig(set);
    grabDepth(set);
    set.totalMs = result.totalMs;
    set.lastFrameAt = shown.lastFrameAt();
    reportLights();
    emit sequenceFinished(id, set);
  } catch (const hw::CaptureError& e) {
    reportLights();
    emit sequenceFailed(id, QString::fromStdString(e.what()),
                        e.kind() == hw::CaptureFailure::Cancelled);
  } catch (const std::exception& e) {
    switchAllOff();
    reportLights();
    emit sequenceFailed(id, QString::fromStdString(e.what()), false);
  }
}

void CaptureWorker::findHeldItem() {
  QRect box;
  if (const std::optional<cv::Rect> r = rig_ ? rig_->simulatedHeldItem() : std::nullopt)
    box = QRect(r->x, r->y, r->width, r->height);
  emit heldItemFound(box);
}

void CaptureWorker::reportLights() {
  if (!lights_) return;
  QVector<bool> states;
  try {
    states = lightStates();
  } catch (const std::exception& e) {
    emit lightError(QString::fromStdString(e.what()));
    return;
  }
  emit lightsChanged(states);
}

}  // namespace vigil::gui
