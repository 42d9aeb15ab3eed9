#pragma once
// Shared helpers of the incident store tests: small synthetic incidents, raw SQLite access.
#include <sqlite3.h>

#include <memory>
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

namespace vigil::test {

class TempDir;

// The two backends the whole store suite runs against.
enum class Backend { Sqlite, Postgres };
std::string backendName(Backend backend);

// A place for a new, empty incident log: a file in dir (SQLite) or a fresh database on the
// test program's PostgreSQL server (its URI, as the database owner).
std::string newLog(Backend backend, const TempDir& dir, const std::string& file = "log.db");

// Raw SQL on a log with the owner's rights, for tampering and locking (one session, kept).
class RawLog {
 public:
  enum Result { Ok, Refused, Failed };  // Refused: a constraint, trigger or privilege said no
  RawLog(Backend backend, const std::string& location);
  ~RawLog();
  RawLog(const RawLog&) = delete;
  RawLog& operator=(const RawLog&) = delete;
  Result exec(const std::string& sql);
  std::string errmsg() const { return error_; }
  long long scalar(const std::string& sql);

 private:
  Backend backend_;
  std::unique_ptr<RawDb> sqlite_;
  void* pg_ = nullptr;
  std::string error_;
};

}  // namespace vigil::test
