#include "vigil/incidents/sha256.h"

#include <sodium.h>

#include "vigil/core/error.h"

namespace vigil::incidents {

std::string sha256Hex(const void* data, std::size_t size) {
  unsigned char digest[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(digest, static_cast<const unsigned char*>(data), size);
  return toHex(digest, sizeof digest);
}

std::string sha256Hex(const std::string& data) { return sha256Hex(data.data(), data.size()); }

std::string toHex(const unsigned char* data, std::size_t size) {
  std::string hex(size * 2 + 1, '\0');
  sodium_bin2hex(hex.data(), hex.size(), data, size);
  hex.pop_back();
  return hex;
}

std::string fromHex(const std::string& hex) {
  std::string bin(hex.size() / 2 + 1, '\0');
  size_t length = 0;
  const char* end = nullptr;
  if (sodium_hex2bin(reinterpret_cast<unsigned char*>(bin.data()), bin.size(), hex.data(),
                     hex.size(), nullptr, &length, &end) != 0 ||
      end != hex.data() + hex.size())
    throw InputError("not a hexadecimal string: \"" + hex.substr(0, 40) + "\"");
  bin.resize(length);
  return bin;
}

}  // namespace vigil::incidents
