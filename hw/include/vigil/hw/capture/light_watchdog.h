#pragma once
// A LightController wrapper that switches everything off when a light has stayed on longer
// than a limit (default 3 s) — a stuck sequence, a crashed analysis, a forgotten manual
// switch must never leave lights burning into a crowd.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "vigil/hw/light_controller.h"

namespace vigil::hw {

class LightWatchdog : public LightController {
 public:
  LightWatchdog(LightController& inner, std::chrono::milliseconds limit = std::chrono::seconds(3));
  ~LightWatchdog() override;  // stops watching and switches everything off

  std::string name() const override;
  int lightCount() const override;
  void set(int light, bool on) override;
  void allOff() noexcept override;
  std::vector<bool> states() const override;

  // How often the limit was hit since construction.
  int trips() const { return trips_.load(); }

 private:
  void watch();

  LightController& inner_;
  const std::chrono::milliseconds limit_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::chrono::steady_clock::time_point> onSince_;
  std::vector<bool> on_;
  std::atomic<int> trips_{0};
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace vigil::hw
