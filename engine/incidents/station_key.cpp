#include "vigil/incidents/station_key.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "sodium_init.h"
#include "vigil/core/error.h"
#include "vigil/incidents/sha256.h"

namespace vigil::incidents {

std::string StationKey::pathForDatabase(const std::string& databasePath) {
  return databasePath + ".station-key";
}

StationKey StationKey::loadOrCreate(const std::string& path) {
  detail::initSodium();
  StationKey key;
  key.secret_.assign(crypto_sign_SECRETKEYBYTES, '\0');
  key.public_.assign(crypto_sign_PUBLICKEYBYTES, '\0');
  std::ifstream in(path, std::ios::binary);
  if (in) {
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() != crypto_sign_SECRETKEYBYTES)
      throw InputError("station key " + path + " has " + std::to_string(bytes.size()) +
                       " bytes, want " + std::to_string(crypto_sign_SECRETKEYBYTES));
    key.secret_ = bytes;
    crypto_sign_ed25519_sk_to_pk(reinterpret_cast<unsigned char*>(key.public_.data()),
                                 reinterpret_cast<const unsigned char*>(key.secret_.data()));
    sodium_memzero(bytes.data(), bytes.size());
    return key;
  }
  crypto_sign_keypair(reinterpret_cast<unsigned char*>(key.public_.data()),
                      reinterpret_cast<unsigned char*>(key.secret_.data()));
  const int fd = ::open(path.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0600);
  if (fd < 0) throw OutputError("cannot create the station key " + path + ": " + std::strerror(errno));
  ::fchmod(fd, 0600);
  const ssize_t n = ::write(fd, key.secret_.data(), key.secret_.size());
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (n != static_cast<ssize_t>(key.secret_.size()) || !synced) {
    ::unlink(path.c_str());
    throw OutputError("cannot write the station key " + path);
  }
  return key;
}

std::string StationKey::sign(const std::string& message) const {
  std::string signature(crypto_sign_BYTES, '\0');
  crypto_sign_detached(reinterpret_cast<unsigned char*>(signature.data()), nullptr,
                       reinterpret_cast<const unsigned char*>(message.data()), message.size(),
                       reinterpret_cast<const unsigned char*>(secret_.data()));
  return signature;
}

std::string StationKey::fingerprint() const { return sha256Hex(public_); }

bool StationKey::verify(const std::string& publicKey, const std::string& message,
                        const std::string& signature) {
  detail::initSodium();
  if (publicKey.size() != crypto_sign_PUBLICKEYBYTES || signature.size() != crypto_sign_BYTES)
    return false;
  return crypto_sign_verify_detached(reinterpret_cast<const unsigned char*>(signature.data()),
                                     reinterpret_cast<const unsigned char*>(message.data()),
                                     message.size(),
                                     reinterpret_cast<const unsigned char*>(publicKey.data())) == 0;
}

}  // namespace vigil::incidents
