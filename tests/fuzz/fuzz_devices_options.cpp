// Fuzz entry points for what is not a file: a relay board's replies (through the injectable
// USB transport) and vigil-cli's option texts.
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>

#include "fuzz_targets.h"
#include "option_parsers.h"
#include "vigil/core/display_text.h"
#include "vigil/core/error.h"
#include "vigil/hw/device_error.h"
#include "vigil/hw/usb/relay_board.h"
#include "vigil/hw/usb/usb_relay_lights.h"
#include "vigil/photometric/photometric_files.h"

namespace vigil::fuzz {
namespace {

// The fuzz input read front to back; zeros once it is used up (so every run ends).
class ByteSource {
 public:
  ByteSource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ >= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::string text(std::size_t most) {
    const std::size_t n = byte() % (most + 1);
    std::string out;
    for (std::size_t i = 0; i < n && !empty(); ++i) out.push_back(static_cast<char>(byte()));
    return out;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

// A device that answers every control transfer from the script: a failure, a short or full
// transfer, and for GET_REPORT the bytes the board "sends".
class ScriptedHandle : public hw::UsbHandle {
 public:
  explicit ScriptedHandle(std::shared_ptr<ByteSource> script) : script_(std::move(script)) {}
  int control(std::uint8_t requestType, std::uint8_t, std::uint16_t, std::uint16_t, std::uint8_t* data,
              std::uint16_t length, unsigned) override {
    const std::uint8_t what = script_->byte();
    if (what == 1) throw hw::DeviceUnplugged("scripted board unplugged");
    if (what == 2) throw hw::DeviceError("scripted transfer failure");
    if (requestType & 0x80)  // device to host: the reply
      for (std::uint16_t i = 0; i < length; ++i) data[i] = script_->byte();
    // A real transfer moves 0..length bytes (libusb never reports more).
    return what == 3 ? script_->byte() % (length + 1) : length;
  }

 private:
  std::shared_ptr<ByteSource> script_;
};

class ScriptedTransport : public hw::UsbTransport {
 public:
  explicit ScriptedTransport(std::shared_ptr<ByteSource> script) : script_(std::move(script)) {}
  std::vector<hw::UsbDeviceInfo> list(std::uint16_t vendorId, std::uint16_t productId) override {
    std::vector<hw::UsbDeviceInfo> out;
    const int boards = script_->byte() % 4;
    for (int i = 0; i < boards; ++i)
      out.push_back({"1-" + std::to_string(script_->byte() % 3), vendorId, productId, script_->text(12)});
    return out;
  }
  std::unique_ptr<hw::UsbHandle> open(const hw::UsbDeviceInfo& device) override {
    if (script_->byte() == 1) throw hw::DeviceError("scripted: permission denied on " + device.location);
    return std::make_unique<ScriptedHandle>(script_);
  }

 private:
  std::shared_ptr<ByteSource> script_;
};

void refuse(const std::function<void()>& body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const hw::DeviceError&) {
  }
}

void require(bool condition, const std::string& what) {
  if (!condition) throw PropertyViolation(what);
}

}  // namespace

void relayReplies(const std::uint8_t* data, std::size_t size) {
  auto script = std::make_shared<ByteSource>(data, size);
  auto transport = std::make_shared<ScriptedTransport>(script);
  std::vector<std::string> problems;
  for (const hw::RelayBoardSummary& b : hw::listRelayBoards(*transport, &problems)) {
    require(b.relays >= 1 && b.relays <= 8 && static_cast<int>(b.states.size()) == b.relays,
            "a listed board has an impossible relay count");
    for (char c : b.serial) require(c >= 0x20 && c < 0x7f, "a listed serial holds an unprintable byte");
  }
  refuse([&] {
    hw::UsbRelayLights lights(transport);
    const int n = lights.lightCount();
    require(n >= 1, "relay lights opened without a light");
    for (int step = 0; step < 16 && !script->empty(); ++step) {
      const int light = script->byte() % (n + 2);  // 0 and n + 1 do not exist
      const bool on = script->byte() & 1u;
      refuse([&] { lights.set(light, on); });
      refuse([&] { require(static_cast<int>(lights.states().size()) == n, "states() lost a light"); });
    }
    lights.allOff();  // noexcept: whatever the boards answer
  });
}

void cliOptions(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string option(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 6) {
    case 0:
      refuse([&] {
        const cv::Rect roi = cli::parseRoi(option);
        // classify's own checks on it (cv::Rect arithmetic: UBSan sees any overflow).
        (void)(roi.width >= 8 && roi.height >= 8 && (roi & cv::Rect(0, 0, 640, 480)) == roi);
      });
      break;
    case 1:
      refuse([&] { (void)cli::parseIntrinsics(option); });  // loadCloud checks the values
      break;
    case 2:
      refuse([&] {
        const VanishingPoint vp = cli::parseVp(option);
        require(std::isfinite(vp.x) && std::isfinite(vp.y) && (vp.w == 0.0 || vp.w == 1.0),
                "--vp accepted a point that is not finite");
        require(vp.w == 1.0 || vp.x != 0.0 || vp.y != 0.0, "--vp accepted a point at infinity with no direction");
      });
      break;
    case 3:
      refuse([&] { (void)cli::parseLightNumbers(option, 96); });
      break;
    case 4:
      refuse([&] {
        const LightSource l = parseLightSpec(option);
        require(l.direction.allFinite() && std::abs(l.direction.norm() - 1.0) < 1e-9,
                "--light \"" + option.substr(0, 60) + "\" gave a direction that is not a unit vector");
        require(!l.position || l.position->allFinite(), "--light gave a position that is not finite");
      });
      break;
    default:
      refuse([&] { (void)cli::parseNumberList<int>(option, "bad list"); });
      refuse([&] { (void)cli::parseNumberList<double>(option, "bad list"); });
      break;
  }
}

void displayedText(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  for (const bool multiline : {false, true}) {
    const std::string shown = multiline ? displayText(in, 64) : displayLine(in, 64);
    // Valid UTF-8 of at most 64 characters (plus the ellipsis), with no control character
    // but newline and tab in multi-line text, and no bidi formatting character.
    std::size_t chars = 0;
    for (std::size_t i = 0; i < shown.size(); ++chars) {
      const auto b = static_cast<std::uint8_t>(shown[i]);
      const int n = b < 0x80 ? 1 : b >= 0xF0 ? 4 : b >= 0xE0 ? 3 : 2;
      require(b < 0x80 || (b >= 0xC2 && b <= 0xF4), "display text is not UTF-8");
      require(i + n <= shown.size(), "display text ends inside a character");
      char32_t c = n == 1 ? b : b & (0x7F >> n);
      for (int k = 1; k < n; ++k) {
        const auto cb = static_cast<std::uint8_t>(shown[i + k]);
        require((cb & 0xC0) == 0x80, "display text is not UTF-8");
        c = (c << 6) | (cb & 0x3F);
      }
      require(c >= 0x20 || (multiline && (c == '\n' || c == '\t')), "display text holds a control character");
      require(c != 0x7F && !(c >= 0x80 && c < 0xA0), "display text holds a control character");
      require(!(c >= 0x202A && c <= 0x202E) && !(c >= 0x2066 && c <= 0x2069), "display text holds a bidi override");
      require(!(c >= 0xD800 && c <= 0xDFFF), "display text holds a surrogate");
      i += static_cast<std::size_t>(n);
    }
    require(chars <= 65, "display text is longer than asked");
  }
}

}  // namespace vigil::fuzz
