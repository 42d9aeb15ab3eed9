#pragma once
// The capture worker: lives in its own QThread, opens the simulated station, loops on
// FrameSource::grab() and sends each frame to the GUI as a QImage by a queued signal. Light
// commands arrive as queued slot calls between two grabs, so the GUI thread never waits on
// a device.

#include "vigil/hw/frame_source.h"
#include "vigil/hw/light_controller.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/widgets/station_panel.h"

#include <QImage>
#include <QObject>
#include <QString>
#include <QVector>

#include <atomic>
#include <chrono>
#include <memory>

namespace vigil::gui {

class CaptureWorker : public QObject {
  Q_OBJECT

 public:
  explicit CaptureWorker(const hw::SimStationOptions& options, QObject* parent = nullptr);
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

 public slots:
  // Builds the station (the static scene is rendered here, off the GUI thread), reports
  // it, then starts the grab loop.
  void open();
  // `light` is 1-based. Reports the states read back (lightsChanged) or the failure.
  void setLight(int light, bool on);
  void allOff();

 signals:
  void opened(const vigil::widgets::StationInfo& info);
  // The source could not be opened or failed; no more frames will come.
  void failed(const QString& message);
  // `exposureNs`: the exposure time, nanoseconds on the steady clock.
  void frameReady(const QImage& image, quint64 sequence, qint64 exposureNs);
  void lightsChanged(const QVector<bool>& states);
  void lightError(const QString& message);

 private:
  void step();
  void reportLights();

  hw::SimStationOptions options_;
  std::shared_ptr<hw::SimStation> station_;
  std::unique_ptr<hw::FrameSource> camera_;
  std::unique_ptr<hw::LightController> lights_;
  std::atomic<int> framesInFlight_{0};
  std::chrono::milliseconds grabTimeout_{200};
};

}  // namespace vigil::gui
