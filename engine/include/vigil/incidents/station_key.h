#pragma once
// The station's Ed25519 signing key (libsodium crypto_sign), kept in a file next to the
// incident database (mode 600): 64 bytes of secret key (which contain the public key).

#include <string>

namespace vigil::incidents {

class StationKey {
 public:
  // Loads the key file, or creates a new key there (mode 600) when it does not exist.
  // Throws InputError for a file of the wrong size, OutputError when it cannot be written.
  static StationKey loadOrCreate(const std::string& path);
  // "<database>.station-key"
  static std::string pathForDatabase(const std::string& databasePath);

  const std::string& publicKey() const { return public_; }  // 32 raw bytes
  // Detached signature (64 raw bytes) of message.
  std::string sign(const std::string& message) const;
  // SHA-256 hex of the public key: what a third party compares out of band.
  std::string fingerprint() const;

  static bool verify(const std::string& publicKey, const std::string& message,
                     const std::string& signature);

 private:
  std::string public_, secret_;
};

}  // namespace vigil::incidents
