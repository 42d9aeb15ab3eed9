#pragma once
// The thin seam beneath the relay boards: listing USB devices and control transfers. The
// real implementation is libusb (LibusbTransport); tests inject faults through their own
// implementation, next to tests of the real one under umockdev.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vigil::hw {

struct UsbDeviceInfo {
  std::string location;  // "bus-port.port", stable while the board stays in its socket
  std::uint16_t vendorId = 0;
  std::uint16_t productId = 0;
  std::string product;   // the product string, e.g. "USBRelay2"; empty if unreadable
};

class UsbHandle {
 public:
  virtual ~UsbHandle() = default;
  // A control transfer; returns the number of bytes transferred. Throws DeviceError, with
  // DeviceUnplugged when the device is gone.
  virtual int control(std::uint8_t requestType, std::uint8_t request, std::uint16_t value,
                      std::uint16_t index, std::uint8_t* data, std::uint16_t length,
                      unsigned timeoutMs) = 0;
};

class UsbTransport {
 public:
  virtual ~UsbTransport() = default;
  virtual std::vector<UsbDeviceInfo> list(std::uint16_t vendorId, std::uint16_t productId) = 0;
  // Opens the device and claims interface 0 (detaching a kernel driver). Throws DeviceError
  // (with the udev rule to install when permission is denied).
  virtual std::unique_ptr<UsbHandle> open(const UsbDeviceInfo& device) = 0;
};

// libusb-1.0. Throws DeviceError when libusb cannot start.
std::unique_ptr<UsbTransport> makeLibusbTransport();

}  // namespace vigil::hw
