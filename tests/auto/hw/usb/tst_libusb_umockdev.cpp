// The real libusb path (LibusbTransport → RelayBoard → UsbRelayLights) against emulated
// USBRelay2 boards under umockdev: the test adds the boards' sysfs entries and answers the
// usbfs ioctls libusb sends (SUBMITURB/REAPURB control transfers carrying the boards' HID
// feature reports). Runs under umockdev-wrapper (see CMakeLists.txt).
#include <gtest/gtest.h>
#include <sys/ioctl.h>
#include <linux/usbdevice_fs.h>
#include <umockdev.h>

#include <atomic>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "vigil/hw/device_error.h"
#include "vigil/hw/usb/relay_board.h"
#include "vigil/hw/usb/usb_relay_lights.h"

namespace vigil::hw {
namespace {

// One emulated board: its state and scripted faults.
struct EmulatedBoard {
  std::string serial;
  std::string devnode;     // /dev/bus/usb/001/00N
  std::string syspath;
  std::uint8_t state = 0;
  int stuckRelay = 0;      // ignores commands
  bool gone = false;       // every transfer fails with ENODEV
  int transfers = 0;
  UMockdevIoctlData* pending = nullptr;  // submitted URB waiting to be reaped
};

class Testbed {
 public:
  Testbed() : bed_(umockdev_testbed_new()) {}
  ~Testbed() {
    for (auto& [node, b] : boards_)
      if (b->pending) g_object_unref(b->pending);
    for (UMockdevIoctlBase* h : handlers_) g_object_unref(h);
    g_object_unref(bed_);
  }

  EmulatedBoard& addBoard(const std::string& serial, int devnum) {
    auto board = std::make_unique<EmulatedBoard>();
    board->serial = serial;
    char node[64];
    std::snprintf(node, sizeof node, "/dev/bus/usb/001/%03d", devnum);
    board->devnode = node;
    // Device descriptor (VID 0x16C0, PID 0x05DF, iProduct 2) and a HID configuration.
    static const guint8 descriptors[] = {
        18, 1, 0x10, 0x01, 0, 0, 0, 8, 0xC0, 0x16, 0xDF, 0x05, 0x00, 0x01, 1, 2, 0, 1,
        9, 2, 34, 0, 1, 1, 0, 0x80, 20, 9, 4, 0, 0, 1, 3, 0, 0, 0,
        9, 0x21, 0x01, 0x01, 0, 1, 0x22, 22, 0, 7, 5, 0x81, 3, 8, 0, 10};
    const std::string name = "1-" + std::to_string(devnum);
    const std::string num = std::to_string(devnum);
    const std::string majmin = "189:" + std::to_string(devnum - 1);
    gchar* sys = umockdev_testbed_add_device(
        bed_, "usb", ("usb1/" + name).c_str(), nullptr, "busnum", "1", "devnum", num.c_str(),
        "idVendor", "16c0", "idProduct", "05df", "product", "USBRelay2", "speed", "1.5",
        "bConfigurationValue", "1", "dev", majmin.c_str(), nullptr, "DEVNAME", node, "DEVTYPE",
        "usb_device", nullptr);
    board->syspath = sys;
    g_free(sys);
    umockdev_testbed_set_attribute_binary(bed_, board->syspath.c_str(), "descriptors",
                                          const_cast<guint8*>(descriptors), sizeof descriptors);
    // The device node the handler answers on.
    gchar* root = umockdev_testbed_get_root_dir(bed_);
    const std::string path = std::string(root) + node;
    g_free(root);
    g_mkdir_with_parents(path.substr(0, path.rfind('/')).c_str(), 0755);
    g_file_set_contents(path.c_str(), "", 0, nullptr);
    UMockdevIoctlBase* handler = umockdev_ioctl_base_new();
    g_signal_connect(handler, "handle-ioctl", G_CALLBACK(&Testbed::onIoctl), board.get());
    GError* error = nullptr;
    EXPECT_TRUE(umockdev_testbed_attach_ioctl(bed_, node, handler, &error))
        << (error ? error->message : "");
    handlers_.push_back(handler);
    EmulatedBoard& ref = *board;
    boards_[node] = std::move(board);
    return ref;
  }

  void unplug(EmulatedBoard& b) {
    std::lock_guard<std::mutex> lock(mutex());
    b.gone = true;
    umockdev_testbed_remove_device(bed_, b.syspath.c_str());
  }

  // Runs `body` on a worker thread while this thread serves the emulated devices' ioctls.
  static void serve(const std::function<void()>& body) {
    std::atomic<bool> done{false};
    std::exception_ptr failure;
    std::thread worker([&] {
      try {
        body();
      } catch (...) {
        failure = std::current_exception();
      }
      done = true;
    });
    while (!done) {
      g_main_context_iteration(nullptr, FALSE);
      g_usleep(200);
    }
    worker.join();
    if (failure) std::rethrow_exception(failure);
  }

  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }

 private:
  static void complete(UMockdevIoctlClient* client, long result, int err) {
    umockdev_ioctl_client_complete(client, result, err);
  }

  // The board's answer to one control transfer: setup packet then data, in place.
  static int answer(EmulatedBoard& b, guint8* buf, int bufferLength) {
    const guint8 type = buf[0], request = buf[1];
    const int value = buf[2] | (buf[3] << 8), length = buf[6] | (buf[7] << 8);
    guint8* data = buf + 8;
    if (length + 8 > bufferLength) return -1;
    if (type == 0xA1 && request == 0x01 && value == 0x0300) {  // GET_REPORT feature 0
      std::memset(data, 0, 8);
      std::memcpy(data, b.serial.data(), std::min<size_t>(5, b.serial.size()));
      data[7] = b.state;
      return 8;
    }
    if (type == 0x21 && request == 0x09 && value == 0x0300) {  // SET_REPORT feature 0
      const int relay = data[1];
      const bool stuck = relay == b.stuckRelay;
      if (data[0] == 0xFF && relay >= 1 && relay <= 2 && !stuck) b.state |= 1u << (relay - 1);
      if (data[0] == 0xFD && relay >= 1 && relay <= 2 && !stuck) b.state &= ~(1u << (relay - 1));
      if (data[0] == 0xFC) b.state = 0;
      return 8;
    }
    if (type == 0x80 && request == 0x06 && (value >> 8) == 3) {  // string descriptor
      const int index = value & 0xFF;
      if (index == 0) {
        const guint8 langs[] = {4, 3, 0x09, 0x04};
        std::memcpy(data, langs, 4);
        return std::min(4, length);
      }
      const std::string s = index == 2 ? "USBRelay2" : "www.dcttech.com";
      data[0] = static_cast<guint8>(2 + 2 * s.size());
      data[1] = 3;
      for (size_t i = 0; i < s.size(); ++i) data[2 + 2 * i] = s[i], data[3 + 2 * i] = 0;
      return std::min<int>(2 + 2 * static_cast<int>(s.size()), length);
    }
    return -1;
  }

  static gboolean onIoctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer user) {
    auto& b = *static_cast<EmulatedBoard*>(user);
    std::lock_guard<std::mutex> lock(mutex());
    const gulong request = umockdev_ioctl_client_get_request(client);
    UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
    GError* error = nullptr;
    if (b.gone) {
      complete(client, -1, ENODEV);
      return TRUE;
    }
    switch (request) {
      case USBDEVFS_GET_CAPABILITIES: {
        UMockdevIoctlData* caps = umockdev_ioctl_data_resolve(arg, 0, sizeof(guint32), &error);
        std::memset(caps->data, 0, sizeof(guint32));
        complete(client, 0, 0);
        return TRUE;
      }
      case USBDEVFS_CLAIMINTERFACE:
      case USBDEVFS_RELEASEINTERFACE:
      case USBDEVFS_IOCTL:
        complete(client, 0, 0);
        return TRUE;
      case USBDEVFS_GETDRIVER:
        complete(client, -1, ENODATA);
        return TRUE;
      case USBDEVFS_SUBMITURB: {
        UMockdevIoctlData* u = umockdev_ioctl_data_resolve(arg, 0, sizeof(usbdevfs_urb), &error);
        auto* urb = reinterpret_cast<usbdevfs_urb*>(u->data);
        UMockdevIoctlData* buffer =
            umockdev_ioctl_data_resolve(u, offsetof(usbdevfs_urb, buffer), urb->buffer_length, &error);
        const int n = urb->type == USBDEVFS_URB_TYPE_CONTROL ? answer(b, buffer->data, urb->buffer_length) : -1;
        ++b.transfers;
        urb->status = n < 0 ? -EPIPE : 0;
        urb->actual_length = n < 0 ? 0 : n;
        if (b.pending) g_object_unref(b.pending);
        b.pending = static_cast<UMockdevIoctlData*>(g_object_ref(u));
        complete(client, 0, 0);
        return TRUE;
      }
      case USBDEVFS_REAPURB:
      case USBDEVFS_REAPURBNDELAY: {
        if (!b.pending) {
          complete(client, -1, EAGAIN);
          return TRUE;
        }
        UMockdevIoctlData* slot = umockdev_ioctl_data_resolve(arg, 0, sizeof(void*), &error);
        umockdev_ioctl_data_set_ptr(slot, 0, b.pending);
        g_object_unref(b.pending);
        b.pending = nullptr;
        complete(client, 0, 0);
        return TRUE;
      }
      default:
        complete(client, -1, ENOTTY);
        return TRUE;
    }
  }

  UMockdevTestbed* bed_;
  std::vector<UMockdevIoctlBase*> handlers_;
  std::map<std::string, std::unique_ptr<EmulatedBoard>> boards_;
};

std::shared_ptr<UsbTransport> libusb() { return std::shared_ptr<UsbTransport>(makeLibusbTransport()); }

TEST(LibusbUmockdev, RunsInsideTheMockEnvironment) {
  Testbed bed;
  ASSERT_TRUE(umockdev_in_mock_environment()) << "run under umockdev-wrapper";
}

TEST(LibusbUmockdev, ListsTheBoardWithItsSerialAndProduct) {
  Testbed bed;
  EmulatedBoard& b = bed.addBoard("QWERT", 2);
  b.state = 0b10;
  Testbed::serve([&] {
    auto transport = libusb();
    const auto devices = transport->list(kRelayVendorId, kRelayProductId);
    ASSERT_EQ(devices.size(), 1u);
    EXPECT_EQ(devices[0].product, "USBRelay2");
    std::vector<std::string> problems;
    const auto boards = listRelayBoards(*transport, &problems);
    ASSERT_EQ(boards.size(), 1u) << (problems.empty() ? "" : problems[0]);
    EXPECT_EQ(boards[0].serial, "QWERT");
    EXPECT_EQ(boards[0].relays, 2);
    EXPECT_EQ(boards[0].states, (std::vector<bool>{false, true}));
  });
}

TEST(LibusbUmockdev, SwitchesOnAndOffWithReadBack) {
  Testbed bed;
  EmulatedBoard& b = bed.addBoard("QWERT", 2);
  Testbed::serve([&] {
    UsbRelayLights lights(libusb());
    lights.set(1, true);
    EXPECT_EQ(b.state, 0b01);
    lights.set(2, true);
    lights.set(1, false);
    EXPECT_EQ(b.state, 0b10);
    EXPECT_EQ(lights.states(), (std::vector<bool>{false, true}));
    lights.allOff();
    EXPECT_EQ(b.state, 0);
  });
  EXPECT_GT(b.transfers, 8);
}

TEST(LibusbUmockdev, AStateThatDoesNotChangeIsABoardFault) {
  Testbed bed;
  EmulatedBoard& b = bed.addBoard("QWERT", 2);
  b.stuckRelay = 2;
  Testbed::serve([&] {
    UsbRelayLights lights(libusb());
    EXPECT_THROW(lights.set(2, true), DeviceError);
    lights.set(1, true);
    EXPECT_EQ(b.state, 0b01);
  });
}

TEST(LibusbUmockdev, ABoardThatDisappearsMidSequenceIsReported) {
  Testbed bed;
  EmulatedBoard& b = bed.addBoard("QWERT", 2);
  Testbed::serve([&] {
    UsbRelayLights lights(libusb());
    lights.set(1, true);
    bed.unplug(b);
    EXPECT_THROW(lights.set(1, false), DeviceUnplugged);
    lights.allOff();  // must not throw
  });
}

TEST(LibusbUmockdev, TwoBoardsAddressedBySerial) {
  Testbed bed;
  EmulatedBoard& a = bed.addBoard("AAAAA", 2);
  EmulatedBoard& c = bed.addBoard("CCCCC", 3);
  Testbed::serve([&] {
    UsbRelayLights both(libusb());
    EXPECT_EQ(both.lightCount(), 4);
    both.set(3, true);  // first relay of the second board in serial order
    EXPECT_EQ(c.state, 0b01);
    EXPECT_EQ(a.state, 0);
    UsbRelayLights onlyA(libusb(), std::string("AAAAA"));
    onlyA.set(2, true);
    EXPECT_EQ(a.state, 0b10);
  });
}

}  // namespace
}  // namespace vigil::hw
