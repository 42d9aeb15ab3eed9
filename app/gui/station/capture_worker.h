#pragma once
// The capture worker: lives in its own QThread, opens the station's rigs (hw::openRig, from
// the station configuration: simulated, USB, stream, file or folder cameras), loops on
// FrameSource::grab() and sends each frame to the GUI as a QImage by a queued signal. Light
// commands arrive as queued slot calls between two grabs, so the GUI thread never waits on
// a device. The station has several cameras (platforms), each with its own rig: one is live
// at a time (frames, lights, analyses) and switchCamera() makes another one live; the others
// are previewed by CameraPreviews.

#include "vigil/classify/region_analysis.h"
#include "vigil/core/light.h"
#include "vigil/hw/depth_source.h"
#include "vigil/hw/frame_source.h"
#include "vigil/hw/light_controller.h"
#include "vigil/calib/item_distance.h"
#include "vigil/hw/station/rig.h"
#include "vigil/hw/station/station_config.h"
#include "vigil/widgets/station/station_panel.h"
#include "vigil/zones/zone.h"

#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QRect>
#include <QString>
#include <QVector>

#include <atomic>
#include <chrono>
#include <memory>
#include <vector>

namespace vigil::gui {

// What one capture sequence brought back: the ambient frame, one frame per light, and the
// rig's lights and camera as the photometric solve needs them.
// The geometry comes from the camera's commissioning (the station configuration), never from
// a simulator's truth: the calibration gives the focal length and principal point, the floor
// under the holder's feet or the lights' aim distance gives the item's distance; without a
// calibration the lights are taken as distant and the verdict says "uncalibrated".
struct CapturedSet {
  cv::Mat ambient;
  std::vector<cv::Mat> lit;
  std::vector<LightSource> lights;  // as commissioned (near lights at their positions)
  double focalPx = 0;          // the camera's focal length, pixels (0: the image width)
  std::optional<cv::Point2d> principalPoint;  // empty: the frame's centre
  double nearDistance = 2.0;   // near lights: the target plane's distance (m)
  vigil::GeometrySource geometry = vigil::GeometrySource::Given;
  std::optional<vigil::FloorCamera> floor;    // calibrated with a camera height
  double totalMs = 0;
  // When the capture worker received the sequence's last frame (the last light's), on the
  // steady clock: where the analysis after the capture starts (tests/bench measures from it).
  hw::Clock::time_point lastFrameAt{};
  // The camera's depth sensor's frame taken right after the light frames (none without a
  // sensor); when the sensor has one but gave none (unplugged, stopped, a bad frame), why:
  // the analysis goes on without depth and says so.
  std::optional<vigil::DepthImage> depth;
  vigil::DepthFallback depthMissing = vigil::DepthFallback::None;
  std::string depthMissingDetail;

  // The capture with the lights the solve uses under `geometry`: distant ones (the
  // directions at the aim) when it is Uncalibrated, the commissioned ones otherwise.
  vigil::LightCapture lightCapture(vigil::GeometrySource used) const;
  vigil::LightCapture lightCapture() const { return lightCapture(geometry); }
  // The one set of options the analysis and the live maps solve this set with (the solve
  // policy and this rig's geometry), so that both show the same normals. `holderFoot`: the
  // foot point (image pixels) of the person holding the item, when the station sees one;
  // with a floor it gives the item's distance. With a depth frame the depth gives it instead
  // (the options point into this set: keep it alive while they are used).
  vigil::RegionAnalysisOptions analysisOptions(std::optional<cv::Point2d> holderFoot = std::nullopt) const;
};

class CaptureWorker : public QObject {
  Q_OBJECT

 public:
  // The station's cameras; the first is live at start. A station with no camera gets the
  // built-in simulated one. `devices`: where the rigs' devices come from (tests: a stepped
  // simulated clock, a fake USB transport).
  explicit CaptureWorker(hw::StationConfig station, hw::RigDevices devices = {}, QObject* parent = nullptr);
  const hw::StationConfig& station() const { return station_; }

  ~CaptureWorker() override;

  // The GUI has shown (or dropped) one frame sent by frameReady(). Thread-safe. At most
  // kMaxFramesInFlight frames wait in the GUI's queue; newer frames are dropped meanwhile,
  // so a busy GUI shows the latest picture instead of an ever older backlog.
  void acknowledgeFrame();
  static constexpr int kMaxFramesInFlight = 2;

  // The safety path: every light off. Call it from the worker's thread, or from any thread
  // once the worker's thread has finished. Never throws.
  void switchAllOff() noexcept;
  // The lights' states read back now (empty before open()). Same thread rule as
  // switchAllOff().
  QVector<bool> lightStates() const;

  // Asks the sequence in progress to stop (thread-safe); it ends with sequenceFailed(...,
  // cancelled = true) and every light off.
  void cancelSequence() { cancel_.store(true); }

 public slots:
  // Builds the station (the static scene is rendered here, off the GUI thread), reports
  // it, then starts the grab loop.
  void open();
  // `light` is 1-based. Reports the states read back (lightsChanged) or the failure.
  void setLight(int light, bool on);
  void allOff();
  // Runs the capture sequence (ambient, then one frame per light) on the live camera, in
  // this thread: the live grab loop waits meanwhile, so only one thread ever grabs. The
  // lights' states are reported at every step. `id` comes back with the result. `settleMs`
  // < 0: the camera's commissioned settle time. Each light frame must show its light in
  // `region` (the whole frame when empty) by the camera's commissioned margin, or the
  // sequence fails ("light 2 not seen in its frame") with every light off.
  void runSequence(quint64 id, int settleMs, const QRect& region = QRect());
  // The demo script's help: a simulated camera's held item, as seen now (its visible box), or
  // an empty rect (other cameras: always empty).
  void findHeldItem();
  // Live normals: while on, the grab loop cycles the lights (all off, light 1 alone, light
  // 2 alone, ...), one frame per state, each exposed at least `settleMs` after its switch.
  // Every frame is still sent to the GUI; once each state has a frame, every new frame
  // completes a set sent by liveSetReady(). Off: every light off, no more sets.
  void setLiveCycling(bool on, int settleMs);
  // Makes camera `index` (0-based) the live one: the lights of the one before go off (its
  // light cycle stops), then opened(), zonesFound() and the lights' states follow as at
  // start. Out of range or already live: nothing.
  void switchCamera(int index);
  // zonesFound() again for the live camera (after a technician saved its zones).
  void announceZones();
  // A technician saved camera `index`'s configuration: the analysis uses it from the next
  // sequence; a changed source or lights reopen the live rig.
  void setCameraConfig(int index, const vigil::hw::CameraConfig& camera);

 signals:
  void opened(const vigil::widgets::StationInfo& info);
  // The source could not be opened or failed; no more frames will come.
  void failed(const QString& message);
  // `exposureNs`: the exposure time, nanoseconds on the steady clock.
  void frameReady(const QImage& image, quint64 sequence, qint64 exposureNs);
  void lightsChanged(const QVector<bool>& states);
  void lightError(const QString& message);
  void sequenceProgress(quint64 id, double fraction, const QString& step);
  void sequenceFinished(quint64 id, const vigil::gui::CapturedSet& set);
  // The sequence failed or was cancelled; the lights are off.
  void sequenceFailed(quint64 id, const QString& message, bool cancelled);
  void heldItemFound(const QRect& imageBox);
  // About twice a second: camera `index`'s health as its tile shows it ("OK · 15.0 fps",
  // "offline since 12:03:10"); `healthy` false for an offline camera.
  void cameraHealth(int index, const QString& text, bool healthy);
  // The same as a record, for the Camera health table.
  void cameraHealthRecord(int index, const vigil::hw::CameraHealth& health);
  // The live camera went offline or came back (`event` "offline" / "online", `atUtc` ISO
  // 8601): for the supervisor's audit trail.
  void cameraEvent(const QString& camera, const QString& event, const QString& atUtc, const QString& detail);
  // A complete set of the latest frames in each light state (see setLiveCycling).
  void liveSetReady(const vigil::gui::CapturedSet& set, quint64 serial);
  // Every frame under the scene's own light (all rig lights off while they cycle; as the
  // operator set them otherwise), `seconds` after the stream started, whether or not the
  // GUI takes it: for the zone watch and the overlays' detections. Connect it directly (it
  // is emitted in the capture thread; the frame is shared, never written afterwards).
  void sceneFrame(const cv::Mat& frame, double seconds);
  // After opened(): the camera's danger zones (a simulated station: its yellow band, as
  // `vigil-cli zones init` paints it). No zone for another camera (its zones come from its
  // zones file). Connect it directly.
  void zonesFound(const vigil::zones::CameraZones& zones);

 private:
  // Opens cameras_[current_]; false (after failed()) when it cannot be opened.
  bool openCurrent();
  void closeCurrent();  // the live camera's station, camera and lights let go
  const hw::CameraConfig& liveConfig() const { return station_.cameras[static_cast<std::size_t>(current_)]; }
  void step();
  void stepCycling();
  void stopCycling();
  // Sends a grabbed frame to the GUI unless kMaxFramesInFlight are waiting there, and to
  // sceneFrame() when it was exposed under the scene's own light (`ambient`).
  void deliver(const hw::Frame& frame, bool ambient);
  vigil::zones::CameraZones stationZones() const;
  // The rig's lights and camera as the photometric solve needs them.
  void describeRig(CapturedSet& set) const;
  // The live camera's depth sensor opened (when its configuration names one); false with
  // depthProblem_ set when it cannot be.
  bool openDepth();
  // A frame of the live camera's depth sensor into `set`, or why there is none.
  void grabDepth(CapturedSet& set);
  void reportLights();
  void reportHealth();
  // Announces the live camera (opened, zones) for frames of `size`.
  void announce(const cv::Size& size);

  hw::StationConfig station_;
  hw::RigDevices devices_;
  int current_ = 0;
  std::unique_ptr<hw::Rig> rig_;
  hw::FrameSource* camera_ = nullptr;      // the rig's
  hw::LightController* lights_ = nullptr;  // the rig's (null: the camera has no lights)
  std::unique_ptr<hw::DepthSource> depth_;  // the live camera's depth sensor (null: none or lost)
  vigil::DepthFallback depthFailure_ = vigil::DepthFallback::None;  // why depth_ could not be opened
  std::string depthProblem_;
  hw::Clock::time_point streamStart_;      // the live camera's first frame
  cv::Size frameSize_;
  hw::Clock::time_point lastHealth_;
  std::atomic<int> framesInFlight_{0};
  std::atomic<bool> cancel_{false};
  std::chrono::milliseconds grabTimeout_{200};
  bool cycling_ = false;
  std::chrono::milliseconds cycleSettle_{0};
  int phase_ = 0;                       // 0: all off, k: light k alone
  std::vector<cv::Mat> phaseFrames_;    // the latest frame of each phase (empty: none yet)
  quint64 liveSerial_ = 0;
};

}  // namespace vigil::gui

Q_DECLARE_METATYPE(vigil::gui::CapturedSet)
Q_DECLARE_METATYPE(vigil::hw::CameraHealth)
