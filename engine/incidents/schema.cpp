#include "schema.h"

#include <map>
#include <sstream>
#include <vector>

#include "canonical.h"
#include "db.h"
#include "sqlite_db.h"
#include "vigil/incidents/sha256.h"

namespace vigil::incidents::detail {

namespace {

// 'VIGL': PRAGMA application_id of incident databases.
constexpr int kApplicationId = 0x5649474C;

struct Migration {
  int version;
  const char* sql;
};

// Never edit a released migration: add a new one.
const Migration kMigrations[] = {
    {1, R"SQL(
CREATE TABLE users (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  role TEXT NOT NULL CHECK (role IN ('operator', 'technician', 'supervisor', 'admin')),
  password_hash TEXT NOT NULL,
  failed_attempts INTEGER NOT NULL DEFAULT 0,
  locked INTEGER NOT NULL DEFAULT 0,
  created TEXT NOT NULL);
CREATE TABLE incidents (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  time TEXT NOT NULL,
  operator TEXT NOT NULL,
  camera TEXT NOT NULL,
  roi_x INTEGER NOT NULL, roi_y INTEGER NOT NULL, roi_w INTEGER NOT NULL, roi_h INTEGER NOT NULL,
  verdict TEXT NOT NULL,
  shape TEXT NOT NULL,
  confidence REAL NOT NULL,
  distances TEXT NOT NULL,
  reason TEXT NOT NULL,
  notes TEXT NOT NULL,
  tags TEXT NOT NULL,
  review TEXT NOT NULL DEFAULT 'new' CHECK (review IN ('new', 'reviewed', 'escalated')),
  hold INTEGER NOT NULL DEFAULT 0,
  clusters TEXT NOT NULL,
  vps TEXT NOT NULL,
  record_sha256 TEXT NOT NULL);
CREATE INDEX incidents_time ON incidents (time);
CREATE TABLE evidence (
  incident_id INTEGER NOT NULL REFERENCES incidents (id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  format TEXT NOT NULL,
  width INTEGER NOT NULL,
  height INTEGER NOT NULL,
  data BLOB NOT NULL,
  sha256 TEXT NOT NULL,
  PRIMARY KEY (incident_id, name));
CREATE TABLE audit (
  seq INTEGER PRIMARY KEY,
  time TEXT NOT NULL,
  actor TEXT NOT NULL,
  action TEXT NOT NULL,
  incident_id INTEGER,
  detail TEXT NOT NULL,
  prev_sha256 TEXT NOT NULL,
  sha256 TEXT NOT NULL);
CREATE TRIGGER audit_no_update BEFORE UPDATE ON audit
  BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only: UPDATE is forbidden'); END;
CREATE TRIGGER audit_no_delete BEFORE DELETE ON audit
  BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only: DELETE is forbidden'); END;
)SQL"},
    {2, R"SQL(
ALTER TABLE users ADD COLUMN cameras TEXT NOT NULL DEFAULT '';
CREATE INDEX incidents_camera_time ON incidents (camera, time);
CREATE INDEX incidents_verdict_time ON incidents (verdict, time);
CREATE INDEX incidents_review_time ON incidents (review, time);
CREATE INDEX audit_incident ON audit (incident_id);
)SQL"},
    // The analysis behind the verdict as the engine wrote it (JSON: reason code and its numbers,
    // the English reason, the object class and functionality, where the light geometry came from).
    {3, R"SQL(
ALTER TABLE incidents ADD COLUMN analysis TEXT NOT NULL DEFAULT '';
)SQL"},
};

std::string single(sqlite3* db, const std::string& sql) {
  Statement q(db, sql);
  return q.step() ? q.text(0) : std::string();
}

bool hasTable(sqlite3* db, const std::string& name) {
  Statement q(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  q.bind(1, name);
  return q.step();
}

}  // namespace

const char* const kEvidenceTablesSql = R"SQL(
CREATE TABLE incidents (
  id INTEGER PRIMARY KEY,
  time TEXT NOT NULL, operator TEXT NOT NULL, camera TEXT NOT NULL,
  roi_x INTEGER NOT NULL, roi_y INTEGER NOT NULL, roi_w INTEGER NOT NULL, roi_h INTEGER NOT NULL,
  verdict TEXT NOT NULL, shape TEXT NOT NULL, confidence REAL NOT NULL, distances TEXT NOT NULL,
  reason TEXT NOT NULL, notes TEXT NOT NULL, tags TEXT NOT NULL, review TEXT NOT NULL,
  hold INTEGER NOT NULL, clusters TEXT NOT NULL, vps TEXT NOT NULL, record_sha256 TEXT NOT NULL,
  analysis TEXT NOT NULL DEFAULT '');
CREATE TABLE evidence (
  incident_id INTEGER NOT NULL, name TEXT NOT NULL, format TEXT NOT NULL,
  width INTEGER NOT NULL, height INTEGER NOT NULL, data BLOB NOT NULL, sha256 TEXT NOT NULL,
  PRIMARY KEY (incident_id, name));
CREATE TABLE audit (
  seq INTEGER PRIMARY KEY, time TEXT NOT NULL, actor TEXT NOT NULL, action TEXT NOT NULL,
  incident_id INTEGER, detail TEXT NOT NULL, prev_sha256 TEXT NOT NULL, sha256 TEXT NOT NULL);
CREATE TABLE manifest (key TEXT PRIMARY KEY, value TEXT NOT NULL);
)SQL";

int schemaVersion(sqlite3* db) {
  if (!hasTable(db, "schema_version")) return 0;
  Statement q(db, "SELECT coalesce(max(version), 0) FROM schema_version");
  q.step();
  return static_cast<int>(q.integer(0));
}

void openSchema(sqlite3* db, const std::string& path, bool created, int targetVersion,
                const std::string& now) {
  // The first read tells a non-database (SQLITE_NOTADB) apart.
  int tables = 0;
  try {
    Statement q(db, "SELECT count(*) FROM sqlite_master");
    q.step();
    tables = static_cast<int>(q.integer(0));
  } catch (const SchemaError&) {
    throw SchemaError(path + " is not an SQLite database (nor a Vigil incident log)");
  }
  if (tables > 0 && !hasTable(db, "schema_version"))
    throw SchemaError(path + " is an SQLite database but not a Vigil incident log (no schema_version table)");
  // Refuse a newer schema before changing anything in the file.
  const int current = schemaVersion(db);
  if (current > IncidentStore::kSchemaVersion)
    throw SchemaError(path + " has schema version " + std::to_string(current) +
                      ", newer than this Vigil understands (" +
                      std::to_string(IncidentStore::kSchemaVersion) + "); use a newer Vigil");
  // A new file gets 64 KiB pages: an incident is megabytes of blobs in overflow pages, and
  // with 4 KiB pages its commit (WAL frames, then the checkpoint) costs 3 to 4 times more
  // writes and time. Only possible before the first table; older files keep theirs.
  if (tables == 0)
    exec(db, "PRAGMA page_size = 65536; PRAGMA auto_vacuum = INCREMENTAL", "setting page size and auto_vacuum");
  (void)created;
  const std::string mode = single(db, "PRAGMA journal_mode = WAL");
  if (mode != "wal") throw OutputError("cannot switch " + path + " to WAL mode (got " + mode + ")");
  exec(db, "PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON; PRAGMA secure_delete = ON",
       "setting the database's pragmas");
  if (current >= targetVersion) return;
  Transaction t(db);
  // Another process may have migrated meanwhile: read again under the write lock.
  exec(db, "CREATE TABLE IF NOT EXISTS schema_version (version INTEGER PRIMARY KEY, applied TEXT NOT NULL)",
       "creating schema_version");
  const int locked = schemaVersion(db);
  for (const Migration& m : kMigrations) {
    if (m.version <= locked || m.version > targetVersion) continue;
    exec(db, m.sql, "migrating to schema version " + std::to_string(m.version));
    Statement ins(db, "INSERT INTO schema_version (version, applied) VALUES (?, ?)");
    ins.bind(1, m.version).bind(2, now);
    ins.run();
  }
  exec(db, "PRAGMA application_id = " + std::to_string(kApplicationId), "setting application_id");
  t.commit();
}

std::string integrityCheck(sqlite3* db) {
  Statement q(db, "PRAGMA integrity_check");
  return q.step() ? q.text(0) : std::string("no answer");
}

std::string recordColumns(Db& db) {
  return std::string(kRecordColumns) + (db.hasAnalysisColumn() ? std::string(", ") + kAnalysisColumn : "");
}

VerifyReport verifyDatabase(Db& db) {
  VerifyReport report;
  report.kind = "incident database";
  const std::string integrity = db.integrityCheck();
  if (integrity != "ok") report.problems.push_back("database: integrity check failed: " + integrity);

  // The audit chain: every row's hash, its link to the previous row, no gap in seq. The
  // last hashes the audit recorded for each incident's record and blobs.
  std::map<std::int64_t, std::string> recordInAudit;
  std::map<std::pair<std::int64_t, std::string>, std::string> blobInAudit;
  {
    std::string prev(64, '0');
    std::int64_t expected = 1;
    db.query(std::string("SELECT ") + kAuditColumns + ", sha256 FROM audit ORDER BY seq", {}, [&](const Row& q) {
      ++report.auditRows;
      const std::int64_t seq = q.integer(0);
      if (seq != expected)
        report.problems.push_back("audit: rows " + std::to_string(expected) + ".." + std::to_string(seq - 1) + " are missing");
      expected = seq + 1;
      const std::string content = rowSha256(q, true);
      const std::string stored = q.text(7);
      if (content != stored) report.problems.push_back("audit row " + std::to_string(seq) + ": content does not match its sha256");
      if (q.text(6) != prev) report.problems.push_back("audit row " + std::to_string(seq) + ": prev_sha256 does not match row " + std::to_string(seq - 1));
      prev = stored;
      if (!q.isNull(4)) {
        // Details of rows about an incident's content start with "record=<sha256>"; the
        // "create" row goes on with "evidence=name:sha256,...;".
        const std::int64_t id = q.integer(4);
        const std::string& d = q.text(5);
        if (d.rfind("record=", 0) == 0 && d.size() >= 71) recordInAudit[id] = d.substr(7, 64);
        const size_t e = d.find(" evidence=");
        if (q.text(3) == "create" && e != std::string::npos) {
          const size_t end = d.find(';', e);
          std::stringstream list(d.substr(e + 10, end == std::string::npos ? std::string::npos : end - e - 10));
          std::string item;
          while (std::getline(list, item, ',')) {
            const size_t colon = item.rfind(':');
            if (colon != std::string::npos) blobInAudit[{id, item.substr(0, colon)}] = item.substr(colon + 1);
          }
        }
      }
    });
  }
  db.query("SELECT " + recordColumns(db) + ", record_sha256 FROM incidents ORDER BY id", {}, [&](const Row& q) {
    ++report.incidents;
    const std::int64_t id = q.integer(0);
    const std::string hash = rowSha256(q, true);
    const std::string& stored = q.text(q.size() - 1);
    if (hash != stored) report.problems.push_back("incident " + std::to_string(id) + ": record does not match its sha256");
    const auto a = recordInAudit.find(id);
    if (a == recordInAudit.end())
      report.problems.push_back("incident " + std::to_string(id) + ": no audit row records its creation");
    else if (a->second != stored)
      report.problems.push_back("incident " + std::to_string(id) + ": record sha256 differs from the one the audit trail recorded");
  });
  db.query("SELECT incident_id, name, data, sha256 FROM evidence ORDER BY incident_id, name", {}, [&](const Row& q) {
    ++report.blobs;
    const std::int64_t id = q.integer(0);
    const std::string& name = q.text(1);
    const std::string hash = sha256Hex(q.text(2));
    const std::string& stored = q.text(3);
    const std::string where = "incident " + std::to_string(id) + ": evidence " + name;
    if (hash != stored) report.problems.push_back(where + " does not match its sha256");
    const auto a = blobInAudit.find({id, name});
    if (a == blobInAudit.end() || a->second != stored)
      report.problems.push_back(where + ": sha256 differs from the one the audit trail recorded");
  });
  return report;
}

}  // namespace vigil::incidents::detail
