#include "vigil/hw/capture/emergency_off.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <mutex>
#include <thread>
#include <vector>

namespace vigil::hw {
namespace {

int pipeFds[2] = {-1, -1};
std::mutex registryMutex;
std::vector<LightController*>& registry() {
  static std::vector<LightController*> controllers;
  return controllers;
}

extern "C" void onSignal(int sig) {
  const unsigned char byte = static_cast<unsigned char>(sig);
  const ssize_t ignored = write(pipeFds[1], &byte, 1);  // async-signal-safe
  (void)ignored;
}

void watcher() {
  unsigned char sig = 0;
  while (read(pipeFds[0], &sig, 1) != 1) {
  }
  {
    std::lock_guard<std::mutex> lock(registryMutex);
    for (LightController* c : registry()) c->allOff();
  }
  std::_Exit(128 + sig);
}

}  // namespace

void installEmergencyOff() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (pipe(pipeFds) != 0) return;
    std::thread(watcher).detach();
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
  });
}

void registerForEmergencyOff(LightController* controller) {
  std::lock_guard<std::mutex> lock(registryMutex);
  registry().push_back(controller);
}

void unregisterForEmergencyOff(LightController* controller) {
  std::lock_guard<std::mutex> lock(registryMutex);
  auto& r = registry();
  r.erase(std::remove(r.begin(), r.end(), controller), r.end());
}

}  // namespace vigil::hw
