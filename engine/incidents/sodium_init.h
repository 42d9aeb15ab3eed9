#pragma once
// Private: libsodium's one-time initialisation (thread-safe, idempotent).
#include <sodium.h>

#include <stdexcept>

namespace vigil::incidents::detail {

inline void initSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

}  // namespace vigil::incidents::detail
