#include "station/camera_previews.h"

#include "vigil/widgets/health/camera_health_table.h"
#include "vigil/widgets/common/image_conversion.h"

#include <algorithm>
#include <exception>

namespace vigil::gui {

CameraPreviews::CameraPreviews(const hw::StationConfig& station, hw::RigDevices devices, QObject* parent)
    : QObject(parent), cameras_(station.cameras), rigs_(station.cameras.size()), devices_(std::move(devices)) {
  devices_.simDownscale = 2;  // a preview tile is 160 pixels wide
  devices_.lights = false;
}

void CameraPreviews::start() {
  if (cameras_.size() < 2 || timer_) return;
  timer_ = new QTimer(this);  // made here: it lives in the previews' thread
  timer_->setInterval(static_cast<int>(kPeriod.count()));
  connect(timer_, &QTimer::timeout, this, &CameraPreviews::renderNext);
  timer_->start();
}

void CameraPreviews::stop() {
  if (timer_) timer_->stop();
}

void CameraPreviews::renderNext() {
  const int count = static_cast<int>(cameras_.size());
  const int live = live_.load();
  next_ = (next_ + 1) % count;
  if (next_ == live) next_ = (next_ + 1) % count;
  if (next_ == live) return;
  const int index = next_;
  // A USB camera has one reader: the live rig opens it when it becomes live, so it gets no
  // preview (its tile shows that it has none).
  if (cameras_[static_cast<std::size_t>(index)].source.kind == hw::SourceKind::Usb) {
    emit previewReady(index, QImage());
    return;
  }
  std::unique_ptr<hw::Rig>& rig = rigs_[static_cast<std::size_t>(index)];
  try {
    if (!rig) {
      rig = hw::openRig(cameras_[static_cast<std::size_t>(index)], devices_);
    }
    const cv::Mat frame = rig->previewFrame(std::chrono::milliseconds(200));
    emit previewReady(index, frame.empty() ? QImage() : widgets::toQImage(frame));
    // A simulated camera's preview is rendered, not grabbed: it is never offline.
    const hw::CameraHealth health = rig->health();
    const widgets::TileHealth tile = widgets::tileHealth(health);
    emit cameraHealth(index, tile.text, tile.healthy || rig->simulation() != nullptr);
    if (!rig->simulation()) emit cameraHealthRecord(index, health);
  } catch (const std::exception&) {
    rig.reset();  // tried again at its next turn
    emit previewReady(index, QImage());
  }
}

}  // namespace vigil::gui
