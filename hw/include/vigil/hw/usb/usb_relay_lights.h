#pragma once
// The rig's lights on USB relay boards. Light k is relay k of the chosen board, or — with
// several boards and no serial given — the relays of all boards in serial order. A board
// unplugged mid-sequence is reported (DeviceUnplugged) and found again by its serial when
// it is plugged back in.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "vigil/hw/light_controller.h"
#include "vigil/hw/usb/relay_board.h"

namespace vigil::hw {

class UsbRelayLights : public LightController {
 public:
  // Opens the boards (only `serial` when given). Throws DeviceError: "no relay board found",
  // two boards with the same serial, the given serial absent.
  explicit UsbRelayLights(std::shared_ptr<UsbTransport> transport,
                          std::optional<std::string> serial = std::nullopt);
  ~UsbRelayLights() override;  // switches everything off

  std::string name() const override;
  int lightCount() const override;
  void set(int light, bool on) override;
  void allOff() noexcept override;
  std::vector<bool> states() const override;

 private:
  struct Slot {
    std::string serial;
    std::unique_ptr<RelayBoard> board;  // null while unplugged
    int relays = 0;
  };
  void openBoards();
  RelayBoard& boardFor(Slot& slot);
  std::pair<Slot*, int> locate(int light);

  std::shared_ptr<UsbTransport> transport_;
  std::optional<std::string> serial_;
  mutable std::mutex mutex_;
  std::vector<Slot> slots_;
};

}  // namespace vigil::hw
