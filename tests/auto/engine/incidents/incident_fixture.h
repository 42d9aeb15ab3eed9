#pragma once
// Shared helpers of the incident store tests: small synthetic incidents, raw SQLite access.
#include <sqlite3.h>

#include <string>

#include "vigil/incidents/incident_store.h"

namespace vigil::test {

// An incident with ambient/light1/light2 frames (8-bit BGR), nx/nz float maps and a mask,
// all of size w×h, filled from seed.
incidents::NewIncident makeIncident(int seed, int w = 64, int h = 48, const std::string& camera = "cam-1");

// A raw connection for tampering and locking (closed by the destructor).
struct RawDb {
  explicit RawDb(const std::string& path);
  ~RawDb();
  RawDb(const RawDb&) = delete;
  RawDb& operator=(const RawDb&) = delete;
  int exec(const std::string& sql);  // SQLite result code
  std::string errmsg() const { return sqlite3_errmsg(db); }
  long long scalar(const std::string& sql);
  sqlite3* db = nullptr;
};

std::string readFileBytes(const std::string& path);
void writeFileBytes(const std::string& path, const std::string& bytes);

constexpr const char* kPassword = "correct horse battery";

}  // namespace vigil::test
