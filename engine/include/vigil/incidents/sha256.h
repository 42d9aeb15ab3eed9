#pragma once
// SHA-256 (libsodium crypto_hash_sha256) as lower-case hex, for evidence and audit hashes.

#include <cstddef>
#include <string>

namespace vigil::incidents {

std::string sha256Hex(const void* data, std::size_t size);
std::string sha256Hex(const std::string& data);

// Hex encoding of raw bytes and its inverse (throws InputError on bad hex).
std::string toHex(const unsigned char* data, std::size_t size);
std::string fromHex(const std::string& hex);

}  // namespace vigil::incidents
