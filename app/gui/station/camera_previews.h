#pragma once
// Previews of the station's cameras that are not live: in its own thread, at idle priority,
// one small picture every kPeriod, round robin, so that neither the live picture nor the GUI
// waits for them. A camera's rig is opened, camera only (its lights belong to the live rig),
// the first time its preview is needed: a simulated camera at half size renders the moment of
// the preview, a real one gives its latest frame.

#include "vigil/hw/station/rig.h"
#include "vigil/hw/station/station_config.h"

#include <QImage>
#include <QObject>
#include <QTimer>
#include <QVector>

#include <atomic>
#include <chrono>
#include <memory>
#include <vector>

namespace vigil::gui {

class CameraPreviews : public QObject {
  Q_OBJECT

 public:
  static constexpr std::chrono::milliseconds kPeriod{500};

  // `devices`: as the live rig's (a preview camera never gets lights).
  explicit CameraPreviews(const hw::StationConfig& station, hw::RigDevices devices = {},
                          QObject* parent = nullptr);

  // The live camera gets no preview (thread-safe).
  void setLiveCamera(int index) { live_.store(index); }

 public slots:
  // In the previews' thread: starts the round.
  void start();
  void stop();

 signals:
  // A small recent picture of camera `camera`; a null image when it could not be made.
  void previewReady(int camera, const QImage& image);
  // The previewed camera's health (see CaptureWorker::cameraHealth).
  void cameraHealth(int camera, const QString& text, bool healthy);
  // A real (not simulated) previewed camera's health record.
  void cameraHealthRecord(int camera, const vigil::hw::CameraHealth& health);

 private:
  void renderNext();

  std::vector<hw::CameraConfig> cameras_;
  std::vector<std::unique_ptr<hw::Rig>> rigs_;  // per camera, opened when first needed
  hw::RigDevices devices_;
  std::atomic<int> live_{0};
  int next_ = 0;
  QTimer* timer_ = nullptr;
};

}  // namespace vigil::gui
