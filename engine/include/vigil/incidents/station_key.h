#pragma once
// The station's Ed25519 signing key (libsodium crypto_sign), kept in a file next to the
// incident database (mode 600): 64 bytes of secret key (which contain the public key).
//
// Rotation (a supervisor's action, IncidentStore::rotateStationKey): a new key replaces the
// file, and the old key's public half goes to "<key file>.retired" (mode 600, one JSON object
// a line: fingerprint, public key, when and by whom it was retired). Its secret half is
// gone, so nothing new can be signed with it, but the exports it signed still verify and
// identify() still names it as one of this station's keys.

#include <optional>
#include <string>
#include <vector>

namespace vigil::incidents {

struct RetiredStationKey {
  std::string fingerprint;   // SHA-256 hex of the public key
  std::string publicKeyHex;  // for comparing out of band
  std::string retiredUtc;    // ISO 8601, as the incident store writes times
  std::string retiredBy;
};

// Which of a station's keys signed something.
enum class KeyStanding { Current, Retired, Unknown };
// "current", "retired", "unknown".
const char* toString(KeyStanding standing);

struct KeyIdentity {
  KeyStanding standing = KeyStanding::Unknown;
  std::string retiredUtc, retiredBy;  // Retired only
};

class StationKey {
 public:
  // Loads the key file, or creates a new key there (mode 600) when it does not exist.
  // Throws InputError for a file of the wrong size, OutputError when it cannot be written.
  static StationKey loadOrCreate(const std::string& path);
  // "<database>.station-key"
  static std::string pathForDatabase(const std::string& databasePath);
  // The key file, or nothing when there is none. InputError for a file of the wrong size.
  static std::optional<StationKey> loadExisting(const std::string& path);

  // "<key file>.retired"
  static std::string retiredPath(const std::string& keyPath);
  // Oldest first; none when the file does not exist. InputError for a malformed file.
  static std::vector<RetiredStationKey> retiredKeys(const std::string& keyPath);
  // Whether `fingerprint` is the key in keyPath or one it replaced.
  static KeyIdentity identify(const std::string& keyPath, const std::string& fingerprint);
  // Retires the key in keyPath (its public half appended to the retired list first, so a
  // crash in between never loses the old key's fingerprint) and writes a new one in its
  // place (mode 600, all or nothing). InputError when there is no key to rotate yet,
  // OutputError when a file cannot be written (the current key then stays in use).
  static StationKey rotate(const std::string& keyPath, const std::string& retiredBy, const std::string& retiredUtc,
                           RetiredStationKey* retired = nullptr);

  const std::string& publicKey() const { return public_; }  // 32 raw bytes
  // Detached signature (64 raw bytes) of message.
  std::string sign(const std::string& message) const;
  // SHA-256 hex of the public key: what a third party compares out of band.
  std::string fingerprint() const;

  static bool verify(const std::string& publicKey, const std::string& message,
                     const std::string& signature);

 private:
  static StationKey generated();  // a fresh key pair, not yet written anywhere
  std::string public_, secret_;
};

}  // namespace vigil::incidents
