#include "vigil/incidents/sha256.h"

#include <openssl/evp.h>
#include <sodium.h>

#include <stdexcept>

#include "vigil/core/error.h"

namespace vigil::incidents {

std::string sha256Hex(const void* data, std::size_t size) {
  // OpenSSL's SHA-256 uses the CPU's SHA instructions where there are some: on the evidence of
  // an insert (a few hundred kB) six times faster than libsodium's portable one.
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(data, size, digest, &length, EVP_sha256(), nullptr) != 1 || length != 32)
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  return toHex(digest, length);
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
