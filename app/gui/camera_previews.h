#pragma once
// Previews of the station's cameras that are not live: in its own thread, at idle priority,
// one small picture every kPeriod, round robin, so that neither the live picture nor the GUI
// waits for them. A camera's simulated station (half size) is built the first time its
// preview is needed.

#include "vigil/hw/sim/sim_station.h"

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

  explicit CameraPreviews(const QVector<hw::SimStationOptions>& cameras, QObject* parent = nullptr);

  // The live camera gets no preview (thread-safe).
  void setLiveCamera(int index) { live_.store(index); }

 public slots:
  // In the previews' thread: starts the round.
  void start();
  void stop();

 signals:
  // A small recent picture of camera `camera`; a null image when it could not be made.
  void previewReady(int camera, const QImage& image);

 private:
  void renderNext();

  QVector<hw::SimStationOptions> cameras_;
  std::vector<std::shared_ptr<hw::SimStation>> stations_;  // per camera, made when first needed
  std::atomic<int> live_{0};
  int next_ = 0;
  QTimer* timer_ = nullptr;
};

}  // namespace vigil::gui
