#pragma once
// The lights of the photometric rig, switched by a relay board or the simulated station.
// Lights are numbered from 1, as on the relay boards.

#include <string>
#include <vector>

namespace vigil::hw {

class LightController {
 public:
  virtual ~LightController() = default;
  virtual std::string name() const = 0;
  virtual int lightCount() const = 0;
  // Switches light `light` (1..lightCount()) and checks the state read back. Throws
  // DeviceError on failure, InputError on a light number out of range.
  virtual void set(int light, bool on) = 0;
  // Switches every light off. Never throws: it is the safety path.
  virtual void allOff() noexcept = 0;
  // The state read back from the device, one flag per light.
  virtual std::vector<bool> states() const = 0;
};

}  // namespace vigil::hw
