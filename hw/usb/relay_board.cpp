#include "vigil/hw/usb/relay_board.h"

#include <cctype>

#include "vigil/core/error.h"
#include "vigil/hw/device_error.h"

namespace vigil::hw {
namespace {

constexpr std::uint8_t kSetReportType = 0x21, kSetReport = 0x09;
constexpr std::uint8_t kGetReportType = 0xA1, kGetReport = 0x01;
constexpr std::uint16_t kFeatureReport0 = 0x0300;
constexpr unsigned kTimeoutMs = 500;
constexpr std::uint8_t kOn = 0xFF, kOff = 0xFD, kAllOff = 0xFC;

}  // namespace

int RelayBoard::relayCountFromProduct(const std::string& product) {
  const std::string prefix = "USBRelay";
  if (product.rfind(prefix, 0) != 0 || product.size() == prefix.size()) return 0;
  int n = 0;
  for (size_t i = prefix.size(); i < product.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(product[i]))) return 0;
    n = n * 10 + (product[i] - '0');
  }
  return (n >= 1 && n <= 8) ? n : 0;
}

RelayBoard::RelayBoard(std::unique_ptr<UsbHandle> handle, UsbDeviceInfo info)
    : handle_(std::move(handle)), info_(std::move(info)) {
  relays_ = relayCountFromProduct(info_.product);
  if (relays_ == 0) relays_ = 8;  // unnamed boards: accept the widest, bits beyond stay 0
  readReport(&serial_);
}

std::uint8_t RelayBoard::readReport(std::string* serial) {
  std::uint8_t report[8] = {};
  const int n = handle_->control(kGetReportType, kGetReport, kFeatureReport0, 0, report, 8,
                                 kTimeoutMs);
  if (n < 8)
    throw DeviceError("relay board at " + info_.location + " sent a short state report (" +
                      std::to_string(n) + " of 8 bytes)");
  if (serial) {
    serial->clear();
    for (int i = 0; i < 5 && report[i] != 0; ++i)
      serial->push_back(std::isprint(report[i]) ? static_cast<char>(report[i]) : '?');
  }
  return report[7];
}

void RelayBoard::sendReport(std::uint8_t command, std::uint8_t relay) {
  std::uint8_t report[8] = {command, relay, 0, 0, 0, 0, 0, 0};
  const int n = handle_->control(kSetReportType, kSetReport, kFeatureReport0, 0, report, 8,
                                 kTimeoutMs);
  if (n < 8)
    throw DeviceError("relay board " + serial_ + " accepted only " + std::to_string(n) +
                      " of 8 command bytes");
}

std::vector<bool> RelayBoard::readStates() {
  const std::uint8_t bits = readReport(nullptr);
  std::vector<bool> states(static_cast<size_t>(relays_));
  for (int k = 0; k < relays_; ++k) states[k] = (bits >> k) & 1u;
  return states;
}

void RelayBoard::set(int relay, bool on) {
  checkInput(relay >= 1 && relay <= relays_,
             "relay " + std::to_string(relay) + " does not exist on board " + serial_ + " (" +
                 std::to_string(relays_) + " relays)");
  sendReport(on ? kOn : kOff, static_cast<std::uint8_t>(relay));
  const bool now = (readReport(nullptr) >> (relay - 1)) & 1u;
  if (now != on)
    throw DeviceError("relay " + std::to_string(relay) + " of board " + serial_ + " did not switch " +
                      (on ? "on" : "off") + " (the state read back is unchanged: board fault?)");
}

void RelayBoard::allOff() {
  sendReport(kAllOff, 0);
  const std::uint8_t bits = readReport(nullptr);
  const std::uint8_t used = static_cast<std::uint8_t>((1u << relays_) - 1u);
  if (bits & used)
    throw DeviceError("relay board " + serial_ + " still reports relays on after all-off");
}

std::vector<RelayBoardSummary> listRelayBoards(UsbTransport& transport,
                                               std::vector<std::string>* problems) {
  std::vector<RelayBoardSummary> out;
  for (const UsbDeviceInfo& info : transport.list(kRelayVendorId, kRelayProductId)) {
    try {
      RelayBoard board(transport.open(info), info);
      out.push_back({board.serial(), info.location, board.relayCount(), board.readStates()});
    } catch (const DeviceError& e) {
      if (problems) problems->push_back(e.what());
    }
  }
  return out;
}

}  // namespace vigil::hw
