#include "vigil/incidents/station_key.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "sodium_init.h"
#include "vigil/core/atomic_file.h"
#include "vigil/core/error.h"
#include "vigil/incidents/sha256.h"

namespace vigil::incidents {

std::string StationKey::pathForDatabase(const std::string& databasePath) {
  return databasePath + ".station-key";
}

namespace {

void writeKeyFile(const std::string& path, const std::string& secret, bool replace) {
  if (replace) {
    writeFileAtomically(path, secret);  // mode 600, temporary file, fsync, rename
    return;
  }
  const int fd = ::open(path.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0600);
  if (fd < 0) throw OutputError("cannot create the station key " + path + ": " + std::strerror(errno));
  ::fchmod(fd, 0600);
  const ssize_t n = ::write(fd, secret.data(), secret.size());
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (n != static_cast<ssize_t>(secret.size()) || !synced) {
    ::unlink(path.c_str());
    throw OutputError("cannot write the station key " + path);
  }
}

}  // namespace

const char* toString(KeyStanding standing) {
  switch (standing) {
    case KeyStanding::Current: return "current";
    case KeyStanding::Retired: return "retired";
    case KeyStanding::Unknown: return "unknown";
  }
  return "unknown";
}

std::optional<StationKey> StationKey::loadExisting(const std::string& path) {
  detail::initSodium();
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() != crypto_sign_SECRETKEYBYTES) {
    const std::size_t size = bytes.size();
    sodium_memzero(bytes.data(), bytes.size());
    throw InputError("station key " + path + " has " + std::to_string(size) + " bytes, want " +
                     std::to_string(crypto_sign_SECRETKEYBYTES));
  }
  StationKey key;
  key.secret_ = bytes;
  key.public_.assign(crypto_sign_PUBLICKEYBYTES, '\0');
  crypto_sign_ed25519_sk_to_pk(reinterpret_cast<unsigned char*>(key.public_.data()),
                               reinterpret_cast<const unsigned char*>(key.secret_.data()));
  sodium_memzero(bytes.data(), bytes.size());
  return key;
}

StationKey StationKey::loadOrCreate(const std::string& path) {
  if (std::optional<StationKey> existing = loadExisting(path)) return *existing;
  StationKey key = generated();
  writeKeyFile(path, key.secret_, false);
  return key;
}

StationKey StationKey::generated() {
  StationKey key;
  key.secret_.assign(crypto_sign_SECRETKEYBYTES, '\0');
  key.public_.assign(crypto_sign_PUBLICKEYBYTES, '\0');
  crypto_sign_keypair(reinterpret_cast<unsigned char*>(key.public_.data()),
                      reinterpret_cast<unsigned char*>(key.secret_.data()));
  return key;
}

std::string StationKey::retiredPath(const std::string& keyPath) { return keyPath + ".retired"; }

std::vector<RetiredStationKey> StationKey::retiredKeys(const std::string& keyPath) {
  const std::string path = retiredPath(keyPath);
  std::ifstream in(path, std::ios::binary);
  std::vector<RetiredStationKey> out;
  if (!in) return out;
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    auto text = [&j](const char* k) -> std::string {
      return j.is_object() && j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : std::string();
    };
    RetiredStationKey k{text("fingerprint"), text("public_key"), text("retired_utc"), text("retired_by")};
    if (k.fingerprint.size() != 64 || k.publicKeyHex.size() != 2 * crypto_sign_PUBLICKEYBYTES ||
        k.retiredUtc.empty())
      throw InputError("retired station keys " + path + ": line " + std::to_string(lineNumber) +
                       " is not a retired key (fingerprint, public_key, retired_utc)");
    out.push_back(std::move(k));
  }
  return out;
}

KeyIdentity StationKey::identify(const std::string& keyPath, const std::string& fingerprint) {
  KeyIdentity id;
  if (fingerprint.empty()) return id;
  if (const std::optional<StationKey> current = loadExisting(keyPath); current && current->fingerprint() == fingerprint) {
    id.standing = KeyStanding::Current;
    return id;
  }
  for (const RetiredStationKey& k : retiredKeys(keyPath))
    if (k.fingerprint == fingerprint) {
      id.standing = KeyStanding::Retired;
      id.retiredUtc = k.retiredUtc;
      id.retiredBy = k.retiredBy;
    }
  return id;
}

StationKey StationKey::rotate(const std::string& keyPath, const std::string& retiredBy, const std::string& retiredUtc,
                              RetiredStationKey* retired) {
  const std::optional<StationKey> old = loadExisting(keyPath);
  if (!old) throw InputError("no station key " + keyPath + " to rotate (the first export creates one)");
  const RetiredStationKey entry{old->fingerprint(),
                                toHex(reinterpret_cast<const unsigned char*>(old->public_.data()), old->public_.size()),
                                retiredUtc, retiredBy};
  // The retired list first: a crash before the new key is in place leaves the old key both
  // current and listed, never a signer nobody can name.
  std::string list;
  {
    std::ifstream in(retiredPath(keyPath), std::ios::binary);
    list.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  (void)retiredKeys(keyPath);  // never append to a list this version cannot read back
  if (!list.empty() && list.back() != '\n') list += '\n';
  list += nlohmann::json{{"fingerprint", entry.fingerprint},
                         {"public_key", entry.publicKeyHex},
                         {"retired_utc", entry.retiredUtc},
                         {"retired_by", entry.retiredBy}}
              .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
          "\n";
  writeFileAtomically(retiredPath(keyPath), list);

  StationKey fresh = generated();
  writeKeyFile(keyPath, fresh.secret_, true);
  if (retired) *retired = entry;
  return fresh;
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
