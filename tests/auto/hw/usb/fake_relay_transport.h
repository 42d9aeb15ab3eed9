#pragma once
// A scripted USB transport emulating dcttech relay boards at the protocol level (the same
// control transfers the real boards answer), for injecting faults: a relay that does not
// switch, a board unplugged and replugged, two boards, duplicate serials. The libusb path
// itself is tested under umockdev (tst_libusb_umockdev).

#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vigil/hw/device_error.h"
#include "vigil/hw/usb/relay_board.h"

namespace vigil::hw::test {

struct FakeBoard {
  std::string serial;
  int relays = 2;
  std::uint8_t state = 0;
  bool plugged = true;
  int stuckRelay = 0;      // this relay ignores commands (board fault)
  int unplugAfter = -1;    // unplug after this many more transfers (-1: never)
  int transfers = 0;
  std::string location;
};

class FakeRelayTransport : public UsbTransport {
 public:
  std::vector<std::shared_ptr<FakeBoard>> boards;

  std::shared_ptr<FakeBoard> add(const std::string& serial, int relays, const std::string& location) {
    auto b = std::make_shared<FakeBoard>();
    b->serial = serial, b->relays = relays, b->location = location;
    boards.push_back(b);
    return b;
  }

  std::vector<UsbDeviceInfo> list(std::uint16_t vid, std::uint16_t pid) override {
    std::vector<UsbDeviceInfo> out;
    if (vid != kRelayVendorId || pid != kRelayProductId) return out;
    for (const auto& b : boards)
      if (b->plugged) out.push_back({b->location, vid, pid, "USBRelay" + std::to_string(b->relays)});
    return out;
  }

  std::unique_ptr<UsbHandle> open(const UsbDeviceInfo& info) override {
    for (const auto& b : boards)
      if (b->plugged && b->location == info.location) return std::make_unique<Handle>(b);
    throw DeviceUnplugged("fake board at " + info.location + " is gone");
  }

 private:
  class Handle : public UsbHandle {
   public:
    explicit Handle(std::shared_ptr<FakeBoard> b) : board_(std::move(b)) {}
    int control(std::uint8_t type, std::uint8_t request, std::uint16_t value, std::uint16_t index,
                std::uint8_t* data, std::uint16_t length, unsigned) override {
      FakeBoard& b = *board_;
      if (b.unplugAfter == 0) b.plugged = false;
      if (b.unplugAfter > 0) --b.unplugAfter;
      if (!b.plugged) throw DeviceUnplugged("fake board " + b.serial + " unplugged");
      ++b.transfers;
      if (value != 0x0300 || index != 0 || length != 8) throw DeviceError("unexpected transfer");
      if (type == 0xA1 && request == 0x01) {  // GET_REPORT
        std::memset(data, 0, 8);
        std::memcpy(data, b.serial.data(), std::min<size_t>(5, b.serial.size()));
        data[7] = b.state;
        return 8;
      }
      if (type == 0x21 && request == 0x09) {  // SET_REPORT
        const int relay = data[1];
        const bool stuck = relay == b.stuckRelay;
        if (data[0] == 0xFF && relay >= 1 && relay <= b.relays && !stuck) b.state |= (1u << (relay - 1));
        if (data[0] == 0xFD && relay >= 1 && relay <= b.relays && !stuck) b.state &= ~(1u << (relay - 1));
        if (data[0] == 0xFC) b.state = b.stuckRelay ? (b.state & (1u << (b.stuckRelay - 1))) : 0;
        if (data[0] == 0xFE) b.state = static_cast<std::uint8_t>((1u << b.relays) - 1);
        return 8;
      }
      throw DeviceError("unexpected request");
    }

   private:
    std::shared_ptr<FakeBoard> board_;
  };
};

}  // namespace vigil::hw::test
