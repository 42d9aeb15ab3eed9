#pragma once
#include <stdexcept>
#include <string>

namespace vigil::hw {

// A device failed or went away (camera stream dropped, relay board unplugged). The message
// says which device and what to check.
class DeviceError : public std::runtime_error {
 public:
  explicit DeviceError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace vigil::hw

namespace vigil::hw {

// The device went away (unplugged, powered off) while in use.
class DeviceUnplugged : public DeviceError {
 public:
  explicit DeviceUnplugged(const std::string& message) : DeviceError(message) {}
};

}  // namespace vigil::hw
