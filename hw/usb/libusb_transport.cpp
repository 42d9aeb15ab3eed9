// The only file that calls libusb.
#include <libusb.h>

#include <string>

#include "vigil/hw/device_error.h"
#include "vigil/hw/usb/usb_transport.h"

namespace vigil::hw {
namespace {

constexpr const char* kUdevHint =
    "install packaging/udev/50-vigil-usbrelay.rules into /etc/udev/rules.d, run "
    "'udevadm control --reload && udevadm trigger', and replug the board (or run as root)";

std::string errorText(int code) { return libusb_strerror(static_cast<libusb_error>(code)); }

std::string locationOf(libusb_device* dev) {
  std::uint8_t ports[8];
  const int n = libusb_get_port_numbers(dev, ports, 8);
  std::string loc = std::to_string(libusb_get_bus_number(dev));
  for (int i = 0; i < n; ++i) loc += (i == 0 ? "-" : ".") + std::to_string(ports[i]);
  if (n <= 0) loc += ":" + std::to_string(libusb_get_device_address(dev));
  return loc;
}

class LibusbHandle : public UsbHandle {
 public:
  LibusbHandle(libusb_device_handle* h, std::string location, bool claimed)
      : handle_(h), location_(std::move(location)), claimed_(claimed) {}
  ~LibusbHandle() override {
    if (claimed_) libusb_release_interface(handle_, 0);
    libusb_close(handle_);
  }
  int control(std::uint8_t requestType, std::uint8_t request, std::uint16_t value,
              std::uint16_t index, std::uint8_t* data, std::uint16_t length,
              unsigned timeoutMs) override {
    const int r =
        libusb_control_transfer(handle_, requestType, request, value, index, data, length, timeoutMs);
    if (r == LIBUSB_ERROR_NO_DEVICE || r == LIBUSB_ERROR_IO)
      throw DeviceUnplugged("USB device at " + location_ + " is gone (" + errorText(r) + ")");
    if (r < 0) throw DeviceError("USB control transfer to " + location_ + " failed: " + errorText(r));
    return r;
  }

 private:
  libusb_device_handle* handle_;
  std::string location_;
  bool claimed_;
};

class LibusbTransport : public UsbTransport {
 public:
  LibusbTransport() {
    const int r = libusb_init(&context_);
    if (r < 0) throw DeviceError("cannot start libusb: " + errorText(r));
  }
  ~LibusbTransport() override { libusb_exit(context_); }

  std::vector<UsbDeviceInfo> list(std::uint16_t vendorId, std::uint16_t productId) override {
    libusb_device** devices = nullptr;
    const ssize_t n = libusb_get_device_list(context_, &devices);
    if (n < 0) throw DeviceError("cannot list USB devices: " + errorText(static_cast<int>(n)));
    std::vector<UsbDeviceInfo> out;
    for (ssize_t i = 0; i < n; ++i) {
      libusb_device_descriptor d{};
      if (libusb_get_device_descriptor(devices[i], &d) != 0) continue;
      if (d.idVendor != vendorId || d.idProduct != productId) continue;
      UsbDeviceInfo info;
      info.location = locationOf(devices[i]);
      info.vendorId = d.idVendor;
      info.productId = d.idProduct;
      libusb_device_handle* h = nullptr;
      if (d.iProduct != 0 && libusb_open(devices[i], &h) == 0) {
        unsigned char text[128] = {};
        const int len = libusb_get_string_descriptor_ascii(h, d.iProduct, text, sizeof text - 1);
        if (len > 0) info.product.assign(reinterpret_cast<char*>(text), static_cast<size_t>(len));
        libusb_close(h);
      }
      out.push_back(info);
    }
    libusb_free_device_list(devices, 1);
    return out;
  }

  std::unique_ptr<UsbHandle> open(const UsbDeviceInfo& device) override {
    libusb_device** devices = nullptr;
    const ssize_t n = libusb_get_device_list(context_, &devices);
    if (n < 0) throw DeviceError("cannot list USB devices: " + errorText(static_cast<int>(n)));
    libusb_device_handle* h = nullptr;
    int result = LIBUSB_ERROR_NOT_FOUND;
    for (ssize_t i = 0; i < n && !h; ++i) {
      if (locationOf(devices[i]) != device.location) continue;
      result = libusb_open(devices[i], &h);
    }
    libusb_free_device_list(devices, 1);
    if (result == LIBUSB_ERROR_ACCESS)
      throw DeviceError("no permission to open the USB relay board at " + device.location + ": " +
                        kUdevHint);
    if (result == LIBUSB_ERROR_NOT_FOUND || result == LIBUSB_ERROR_NO_DEVICE)
      throw DeviceUnplugged("USB device at " + device.location + " is gone");
    if (result != 0 || !h)
      throw DeviceError("cannot open the USB device at " + device.location + ": " + errorText(result));
    // The boards are HID devices: the kernel's usbhid driver holds interface 0.
    libusb_set_auto_detach_kernel_driver(h, 1);
    const int claim = libusb_claim_interface(h, 0);
    if (claim == LIBUSB_ERROR_ACCESS || claim == LIBUSB_ERROR_BUSY) {
      libusb_close(h);
      throw DeviceError("the USB relay board at " + device.location +
                        " is in use by another program or not accessible: " + errorText(claim));
    }
    // Some platforms (and emulated devices) refuse the claim but allow control transfers on
    // endpoint 0; carry on without it.
    return std::make_unique<LibusbHandle>(h, device.location, claim == 0);
  }

 private:
  libusb_context* context_ = nullptr;
};

}  // namespace

std::unique_ptr<UsbTransport> makeLibusbTransport() { return std::make_unique<LibusbTransport>(); }

}  // namespace vigil::hw
