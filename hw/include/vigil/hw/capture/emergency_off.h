#pragma once
// Lights off on SIGINT and SIGTERM: the handler only writes to a pipe; a watcher thread
// switches every registered controller off and then ends the process with the signal's
// usual status (128 + signal).

#include "vigil/hw/light_controller.h"

namespace vigil::hw {

// Installs the handlers once per process (idempotent).
void installEmergencyOff();
// Controllers to switch off; remove them before they are destroyed.
void registerForEmergencyOff(LightController* controller);
void unregisterForEmergencyOff(LightController* controller);

// RAII registration.
class EmergencyOffGuard {
 public:
  explicit EmergencyOffGuard(LightController& c) : c_(&c) {
    installEmergencyOff();
    registerForEmergencyOff(c_);
  }
  ~EmergencyOffGuard() { unregisterForEmergencyOff(c_); }
  EmergencyOffGuard(const EmergencyOffGuard&) = delete;
  EmergencyOffGuard& operator=(const EmergencyOffGuard&) = delete;

 private:
  LightController* c_;
};

}  // namespace vigil::hw
