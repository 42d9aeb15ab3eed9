#pragma once
// dcttech "USBRelayN" HID relay boards (VID 0x16C0, PID 0x05DF; N = 1, 2, 4, 8 relays).
// Protocol: HID feature report 0 of 8 data bytes, sent as a SET_REPORT control transfer
// (bmRequestType 0x21, bRequest 0x09, wValue 0x0300, wIndex 0):
//   [0xFF, relay] on · [0xFD, relay] off · [0xFE] all on · [0xFC] all off
// (hidapi counts the same report as 9 bytes, report id first.) GET_REPORT (0xA1, 0x01,
// 0x0300) returns 8 bytes: bytes 0–4 the board's serial (ASCII), byte 7 the relay states,
// bit k-1 = relay k. Every command is checked by reading the state back.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vigil/hw/usb/usb_transport.h"

namespace vigil::hw {

constexpr std::uint16_t kRelayVendorId = 0x16C0;
constexpr std::uint16_t kRelayProductId = 0x05DF;

// One opened board.
class RelayBoard {
 public:
  // Reads the board's serial and state. Throws DeviceError.
  RelayBoard(std::unique_ptr<UsbHandle> handle, UsbDeviceInfo info);

  const std::string& serial() const { return serial_; }
  const UsbDeviceInfo& info() const { return info_; }
  int relayCount() const { return relays_; }

  // Relay states read from the board, relay 1 first.
  std::vector<bool> readStates();
  // Switches one relay (1..relayCount()) and checks the read-back state. Throws InputError
  // for a relay number beyond the board, DeviceError when the state does not follow.
  void set(int relay, bool on);
  // All relays off, checked. Throws DeviceError.
  void allOff();

  // "USBRelay4" -> 4; 0 when the product string does not name a relay count.
  static int relayCountFromProduct(const std::string& product);

 private:
  std::uint8_t readReport(std::string* serial);
  void sendReport(std::uint8_t command, std::uint8_t relay);

  std::unique_ptr<UsbHandle> handle_;
  UsbDeviceInfo info_;
  std::string serial_;
  int relays_ = 0;
};

struct RelayBoardSummary {
  std::string serial;
  std::string location;
  int relays = 0;
  std::vector<bool> states;
};

// Every board attached, opened and read; boards that cannot be opened are reported in
// `problems` (e.g. missing permissions) rather than thrown.
std::vector<RelayBoardSummary> listRelayBoards(UsbTransport& transport,
                                               std::vector<std::string>* problems);

}  // namespace vigil::hw
