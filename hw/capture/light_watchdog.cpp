#include "vigil/hw/capture/light_watchdog.h"

#include "vigil/core/error.h"

namespace vigil::hw {

LightWatchdog::LightWatchdog(LightController& inner, std::chrono::milliseconds limit)
    : inner_(inner), limit_(limit) {
  checkInput(limit.count() > 0, "the light watchdog's limit must be positive");
  const auto n = static_cast<size_t>(inner_.lightCount());
  onSince_.assign(n, {});
  on_.assign(n, false);
  thread_ = std::thread([this] { watch(); });
}

LightWatchdog::~LightWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  allOff();
}

std::string LightWatchdog::name() const { return inner_.name(); }
int LightWatchdog::lightCount() const { return inner_.lightCount(); }

void LightWatchdog::set(int light, bool on) {
  std::lock_guard<std::mutex> lock(mutex_);
  inner_.set(light, on);
  const auto i = static_cast<size_t>(light - 1);
  if (i < on_.size()) {
    if (on && !on_[i]) onSince_[i] = std::chrono::steady_clock::now();
    on_[i] = on;
  }
  wake_.notify_all();
}

void LightWatchdog::allOff() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  inner_.allOff();
  on_.assign(on_.size(), false);
}

std::vector<bool> LightWatchdog::states() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return inner_.states();
}

void LightWatchdog::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    const auto now = std::chrono::steady_clock::now();
    auto next = now + limit_;
    bool expired = false;
    for (size_t i = 0; i < on_.size(); ++i) {
      if (!on_[i]) continue;
      const auto due = onSince_[i] + limit_;
      if (due <= now) expired = true;
      else if (due < next) next = due;
    }
    if (expired) {
      inner_.allOff();
      on_.assign(on_.size(), false);
      ++trips_;
      continue;
    }
    wake_.wait_until(lock, next);
  }
}

}  // namespace vigil::hw
