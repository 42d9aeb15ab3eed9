#include "vigil/hw/usb/usb_relay_lights.h"

#include <algorithm>
#include <set>

#include "vigil/core/error.h"
#include "vigil/hw/device_error.h"

namespace vigil::hw {

UsbRelayLights::UsbRelayLights(std::shared_ptr<UsbTransport> transport,
                               std::optional<std::string> serial)
    : transport_(std::move(transport)), serial_(std::move(serial)) {
  openBoards();
}

UsbRelayLights::~UsbRelayLights() { allOff(); }

void UsbRelayLights::openBoards() {
  std::vector<Slot> slots;
  std::set<std::string> seen;
  for (const UsbDeviceInfo& info : transport_->list(kRelayVendorId, kRelayProductId)) {
    auto board = std::make_unique<RelayBoard>(transport_->open(info), info);
    if (!seen.insert(board->serial()).second)
      throw DeviceError("two relay boards report serial \"" + board->serial() +
                        "\": give them distinct serials (usbrelay's set-serial) or unplug one");
    if (serial_ && board->serial() != *serial_) continue;
    Slot slot;
    slot.serial = board->serial();
    slot.relays = board->relayCount();
    slot.board = std::move(board);
    slots.push_back(std::move(slot));
  }
  if (slots.empty()) {
    if (serial_) throw DeviceError("no relay board with serial \"" + *serial_ + "\" found");
    throw DeviceError("no relay board found (USB VID 0x16C0 PID 0x05DF): check the cable");
  }
  std::sort(slots.begin(), slots.end(), [](const Slot& a, const Slot& b) { return a.serial < b.serial; });
  slots_ = std::move(slots);
}

std::string UsbRelayLights::name() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string out = "USB relay";
  for (const Slot& s : slots_) out += " " + s.serial;
  return out;
}

int UsbRelayLights::lightCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int n = 0;
  for (const Slot& s : slots_) n += s.relays;
  return n;
}

RelayBoard& UsbRelayLights::boardFor(Slot& slot) {
  if (slot.board) return *slot.board;
  // Unplugged before: look for the same serial again (it may be in another socket). A board
  // with that serial but another relay count is another board: the lights are numbered for
  // the one that went away (fuzzing found states() and set() following the newcomer).
  std::string other;
  for (const UsbDeviceInfo& info : transport_->list(kRelayVendorId, kRelayProductId)) {
    try {
      auto board = std::make_unique<RelayBoard>(transport_->open(info), info);
      if (board->serial() != slot.serial) continue;
      if (board->relayCount() != slot.relays) {
        other = "a board with serial " + slot.serial + " came back with " + std::to_string(board->relayCount()) +
                " relays instead of " + std::to_string(slot.relays) + ": restart to use it";
        continue;
      }
      slot.board = std::move(board);
      return *slot.board;
    } catch (const DeviceError&) {
    }
  }
  throw DeviceUnplugged("relay board " + slot.serial + " is unplugged" + (other.empty() ? "" : " (" + other + ")"));
}

std::pair<UsbRelayLights::Slot*, int> UsbRelayLights::locate(int light) {
  int first = 1;
  for (Slot& s : slots_) {
    if (light < first + s.relays) return {&s, light - first + 1};
    first += s.relays;
  }
  return {nullptr, 0};
}

void UsbRelayLights::set(int light, bool on) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto [slot, relay] = light >= 1 ? locate(light) : std::pair<Slot*, int>{nullptr, 0};
  int total = 0;
  for (const Slot& s : slots_) total += s.relays;
  checkInput(slot != nullptr, "light " + std::to_string(light) + " does not exist (the relay boards have " +
                                  std::to_string(total) + " relays)");
  try {
    boardFor(*slot).set(relay, on);
  } catch (const DeviceUnplugged&) {
    slot->board.reset();
    throw;
  }
}

void UsbRelayLights::allOff() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Slot& s : slots_) {
    try {
      boardFor(s).allOff();
    } catch (const DeviceUnplugged&) {
      s.board.reset();  // an unplugged board's relays are unpowered: off
    } catch (...) {
    }
  }
}

std::vector<bool> UsbRelayLights::states() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<bool> out;
  for (const Slot& s : slots_) {
    std::vector<bool> board(static_cast<size_t>(s.relays), false);
    if (s.board) {
      try {
        board = s.board->readStates();
      } catch (const DeviceError&) {
      }
    }
    out.insert(out.end(), board.begin(), board.end());
  }
  return out;
}

}  // namespace vigil::hw
