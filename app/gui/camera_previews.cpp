#include "camera_previews.h"

#include "vigil/widgets/image_conversion.h"

#include <algorithm>
#include <exception>

namespace vigil::gui {

CameraPreviews::CameraPreviews(const QVector<hw::SimStationOptions>& cameras, QObject* parent)
    : QObject(parent), cameras_(cameras), stations_(static_cast<std::size_t>(cameras.size())) {}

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
  std::shared_ptr<hw::SimStation>& station = stations_[static_cast<std::size_t>(index)];
  try {
    if (!station) {
      // A quarter of the pixels: a preview tile is 160 pixels wide.
      hw::SimStationOptions small = cameras_[index];
      small.scene.width = std::max(64, small.scene.width / 2);
      small.scene.height = std::max(48, small.scene.height / 2);
      station = std::make_shared<hw::SimStation>(small);
    }
    const hw::Clock::time_point now = hw::Clock::now();
    const auto slot = static_cast<std::uint64_t>(
        std::max(0.0, std::chrono::duration<double>(now - station->start()).count() * station->options().fps));
    const cv::Mat frame = station->render(now, station->frameSeed(slot));
    emit previewReady(index, widgets::toQImage(frame));
  } catch (const std::exception&) {
    station.reset();  // tried again at its next turn
    emit previewReady(index, QImage());
  }
}

}  // namespace vigil::gui
