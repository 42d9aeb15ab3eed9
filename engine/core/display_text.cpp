#include "vigil/core/display_text.h"

#include <algorithm>
#include <cstdint>

namespace vigil {
namespace {

constexpr char32_t kReplacement = 0xFFFD;

// The next code point of UTF-8 text (U+FFFD for a malformed, overlong or surrogate sequence).
char32_t next(const std::string& s, std::size_t& at) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(s[i]); };
  const std::uint8_t b = byte(at++);
  if (b < 0x80) return b;
  int more = 0;
  if (b >= 0xC2 && b <= 0xDF) more = 1;
  else if (b >= 0xE0 && b <= 0xEF) more = 2;
  else if (b >= 0xF0 && b <= 0xF4) more = 3;
  else return kReplacement;  // a continuation byte, an overlong lead, or beyond U+10FFFF
  char32_t c = b & (0x3F >> more);
  for (int k = 0; k < more; ++k) {
    if (at >= s.size() || (byte(at) & 0xC0) != 0x80) return kReplacement;
    c = (c << 6) | (byte(at++) & 0x3F);
  }
  const char32_t least[] = {0, 0x80, 0x800, 0x10000};
  if (c < least[more] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return kReplacement;
  return c;
}

void append(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

bool bidiFormatting(char32_t c) { return (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069); }

std::string display(const std::string& utf8, std::size_t maxChars, bool multiline) {
  std::string out;
  out.reserve(std::min(utf8.size(), maxChars * 4) + 3);
  std::size_t at = 0, shown = 0;
  while (at < utf8.size()) {
    if (shown == maxChars) {
      append(out, 0x2026);  // …
      break;
    }
    char32_t c = next(utf8, at);
    if (multiline && (c == '\n' || c == '\t')) {
      // kept
    } else if (c < 0x20) {
      c = c == '\n' ? 0x2424 : 0x2400 + c;  // ␤ for a newline in one line, else ␀ … ␟
    } else if (c == 0x7F) {
      c = 0x2421;  // ␡
    } else if ((c >= 0x80 && c < 0xA0) || bidiFormatting(c) || (!multiline && (c == 0x2028 || c == 0x2029))) {
      c = kReplacement;
    }
    append(out, c);
    ++shown;
  }
  return out;
}

}  // namespace

std::string displayLine(const std::string& utf8, std::size_t maxChars) { return display(utf8, maxChars, false); }
std::string displayText(const std::string& utf8, std::size_t maxChars) { return display(utf8, maxChars, true); }

}  // namespace vigil
