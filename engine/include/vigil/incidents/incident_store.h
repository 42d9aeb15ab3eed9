#pragma once
// The incident log on SQLite or PostgreSQL (SPEC "Incident log", issues 7 and 15).
//
// - One database file, created owner-only (mode 600) before SQLite opens it; WAL,
//   synchronous=FULL, foreign keys on, a busy timeout. Versioned migrations in a
//   schema_version table; a database from a newer Vigil is refused (SchemaError).
// - Every write is one transaction: on any error it is rolled back and everything committed
//   before stays. A full disk (or page quota) throws StoreFullError, a database locked by
//   another process beyond the busy timeout StoreBusyError; the next call works once space
//   or the lock is back.
// - Evidence blobs carry their SHA-256; each incident record carries the SHA-256 of its
//   canonical content. The audit trail is append-only (triggers abort UPDATE and DELETE)
//   and hash-chained: every row stores the SHA-256 of the previous row and its own.
// - Every operation takes an Actor, obtained only from login() on this store, and the
//   store enforces the role:
//     operator/technician: create, list, view, add notes (restricted users: their cameras)
//     supervisor:          + review, escalate, hold, export, purge, audit trail
//     admin:               + users (add, roles, passwords, unlock)
// - Passwords: Argon2id (crypto_pwhash_str, interactive limits), 8 to 4096 characters and
//   not the user's name; an account locks after kMaxFailedLogins consecutive failures until
//   an admin sets a new password. Logins and failed logins are audited with the workstation.
// - PostgreSQL (a "postgresql://" URI): the same tables, hashes and behaviour; the server
//   also enforces roles (database roles vigil_workstation / vigil_supervisor / vigil_admin),
//   audit appends are serialised by an advisory lock, new incidents are announced with
//   NOTIFY vigil_incidents.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vigil/incidents/incident.h"
#include "vigil/incidents/store_errors.h"

namespace vigil::incidents {

namespace detail {
class Db;
struct StoreAccess;
}  // namespace detail

class IncidentStore;
class StationKey;

// The authenticated user an operation acts as. Only IncidentStore::login (and the
// first-user bootstrap) make one; it is bound to that store.
class Actor {
 public:
  const std::string& name() const { return name_; }
  Role role() const { return role_; }
  const std::string& cameras() const { return cameras_; }

 private:
  friend class IncidentStore;
  Actor(const IncidentStore* store, std::string name, Role role, std::string cameras)
      : store_(store), name_(std::move(name)), role_(role), cameras_(std::move(cameras)) {}
  const IncidentStore* store_;
  std::string name_;
  Role role_;
  std::string cameras_;
};

struct StoreOptions {
  int busyTimeoutMs = 5000;
  // PostgreSQL: the longest one statement may take before the server cancels it (0: the
  // default, max(30 s, 6 busy timeouts)); a whole-log verify or copy is not bounded.
  int statementTimeoutMs = 0;
  // Tests only: apply the migrations up to this version (-1: all).
  int migrateUpTo = -1;
  // UTC time source, ISO 8601 with milliseconds and 'Z'. Unset: the system clock.
  std::function<std::string()> clock;
  // The workstation named in the audit of every login and failed login. Empty: the host name.
  std::string workstation;
};

struct VerifyReport {
  bool ok() const { return problems.empty(); }
  std::string kind;                   // "incident database" or "evidence file"
  std::vector<std::string> problems;  // "incident 12: field notes does not match ..."
  std::int64_t incidents = 0, blobs = 0, auditRows = 0;
  std::string stationKeyFingerprint;  // evidence files: SHA-256 of the signing public key
  std::string exportedUtc;            // evidence files: when the manifest says it was signed
};

struct PurgeResult {
  std::int64_t purged = 0;
  std::int64_t keptOnHold = 0;
  std::int64_t bytesBefore = 0, bytesAfter = 0;
};

struct KeyRotation {
  std::string retiredFingerprint, newFingerprint, retiredUtc;
};

struct ExportResult {
  std::string file;
  std::string manifestSha256;
  std::string stationKeyFingerprint;
};

class IncidentStore {
 public:
  static constexpr int kSchemaVersion = 3;
  static constexpr int kMaxFailedLogins = 5;

  // Opens the log and migrates it: a file path (SQLite, created mode 600) or a libpq
  // connection URI "postgresql://..." (PostgreSQL; multi-host URIs and
  // target_session_attrs=read-write as libpq has them). Throws SchemaError for a database
  // that is not a Vigil log or comes from a newer schema, OutputError when it cannot be
  // created, StoreUnreachableError when the server cannot be reached, AuthError when the
  // server refuses the login, InputError for a malformed URI.
  explicit IncidentStore(const std::string& location, StoreOptions options = {});
  ~IncidentStore();
  IncidentStore(const IncidentStore&) = delete;
  IncidentStore& operator=(const IncidentStore&) = delete;

  // The file path or URI as given.
  const std::string& path() const { return path_; }
  // For messages and reports: the file path, or the URI without its password.
  std::string displayName() const;
  bool isPostgres() const;
  int schemaVersion() const;
  // UTC now from the store's clock.
  std::string now() const;
  // StoreOptions::workstation, or the host name.
  std::string workstationName() const;

  // ---- users
  bool hasUsers() const;
  // Creates the first user of an empty database (any role) and returns it logged in.
  // Throws PermissionError once a user exists.
  Actor bootstrapUser(const std::string& name, Role role, const std::string& password);
  // Audited (login / failed login). Throws AuthError: unknown user, wrong password, locked.
  Actor login(const std::string& name, const std::string& password);
  void addUser(const Actor& actor, const std::string& name, Role role,
               const std::string& password, const std::string& cameras = "");
  void setRole(const Actor& actor, const std::string& name, Role role);
  // Own password: any user; someone else's (also unlocks): admin.
  void setPassword(const Actor& actor, const std::string& name, const std::string& password);
  // A workstation's spool (spool.h): the user `verified`, logged in on the server whose users
  // this log copied (refreshSpoolUsers), acting here without asking for the password again,
  // e.g. when the server went away mid-session. PermissionError unless `verified` comes from
  // another store and this log holds that user, unlocked, with the same role and cameras.
  // Audited as "login" ("spool of <server>").
  Actor adoptLogin(const Actor& verified, const std::string& serverName);
  std::vector<UserInfo> users(const Actor& actor) const;

  // ---- incidents
  // Encodes and hashes the evidence, then inserts everything in one transaction. Returns
  // the id once committed.
  std::int64_t insert(const Actor& actor, const NewIncident& incident);
  // An incident another log recorded (a workstation's offline spool, spool.h), committed here
  // as it was: its time, operator, fields and evidence bytes, as a new incident of this log
  // (chained here), followed by the audit row "forwarded" ("forwarded from <station>: ...").
  // `origin` names the spooled incident uniquely; if this log already holds an incident
  // forwarded with that origin, nothing is written and its id is returned.
  std::int64_t forward(const Actor& actor, const Incident& spooled, const std::string& station,
                       const std::string& origin);
  IncidentPage list(const Actor& actor, const IncidentFilter& filter) const;
  // Audited as "view". Throws InputError for an unknown id (or one the actor may not see).
  Incident get(const Actor& actor, std::int64_t id, bool withBlobData = true);
  void addNote(const Actor& actor, std::int64_t id, const std::string& note);
  void setReview(const Actor& actor, std::int64_t id, ReviewState state);
  void setHold(const Actor& actor, std::int64_t id, bool hold);
  // Deletes incidents older than `days` days that are not on hold, audits it, reclaims space.
  PurgeResult purge(const Actor& actor, double days);
  std::vector<AuditRow> audit(const Actor& actor,
                              std::optional<std::int64_t> incidentId = std::nullopt) const;
  // The cameras that have incidents the actor may see, sorted (for the review filters).
  std::vector<std::string> cameras(const Actor& actor) const;
  // Audits a report (PDF) made from incident `id`: its file name and SHA-256. Supervisor or
  // admin, like an export.
  void recordReport(const Actor& actor, std::int64_t id, const std::string& file, const std::string& sha256);

  // ---- station events, not tied to an incident (the supervisor sees them in the audit trail)
  // A technician's change to the station configuration: audited as "station change" with
  // "<what>: <before> -> <after>". Technician, supervisor or admin.
  void recordStationChange(const Actor& actor, const std::string& what, const std::string& before,
                           const std::string& after);
  // Something a camera did that the workstation saw (e.g. "offline", "online"), with the UTC
  // time it happened (ISO 8601, may be earlier than now) and a detail: audited as
  // "camera <event>". Any logged-in user; a camera-restricted user only for their cameras.
  void recordCameraEvent(const Actor& actor, const std::string& camera, const std::string& event,
                         const std::string& atUtc, const std::string& detail);

  // Writes one incident as a standalone SQLite evidence file (mode 600) with a signed
  // manifest. Supervisor or admin. Throws InputError for an unknown id or an existing file.
  ExportResult exportIncident(const Actor& actor, std::int64_t id, const std::string& outFile,
                              const StationKey& key);

  // Retires the station key in keyPath and writes a new one (StationKey::rotate). Supervisor
  // or admin; audited as "station key rotated" with both fingerprints. The retired key's
  // exports keep verifying, named as signed by a retired key of this station.
  KeyRotation rotateStationKey(const Actor& actor, const std::string& keyPath);

  // Integrity check, every record and blob hash, the audit hash chain. Needs no user.
  VerifyReport verify() const;

  // Page quota of this connection (PRAGMA max_page_count), e.g. to simulate a full disk.
  // SQLite only (InputError on PostgreSQL).
  void setMaxPageCount(std::int64_t pages);

 private:
  void requireActor(const Actor& actor) const;
  void requireRole(const Actor& actor, Role minimum, const char* what) const;
  bool maySee(const Actor& actor, const std::string& camera) const;
  void appendAudit(const std::string& actor, const std::string& action,
                   std::optional<std::int64_t> incidentId, const std::string& detail);
  // Inserts the record and its encoded evidence in the open transaction; returns the id and
  // the record hash.
  std::pair<std::int64_t, std::string> insertRecord(const std::string& operatorName, const std::string& time,
                                                    const NewIncident& fields, const std::vector<EvidenceBlob>& blobs);
  // StoreOptions::statementTimeoutMs or its default.
  int statementBound() const;
  // Recomputes and stores the record hash of incident id; returns it.
  std::string rehashRecord(std::int64_t id);

  friend struct detail::StoreAccess;
  std::string path_;
  StoreOptions options_;
  std::unique_ptr<detail::Db> db_;
};

// Checks a file given to `incidents verify`: an evidence file (signature, manifest, every
// hash) or an incident database (as IncidentStore::verify). Opens it read-only; throws
// SchemaError when it is neither (not SQLite, truncated, another schema). A
// "postgresql://" URI is verified as IncidentStore::verify on that server (read only).
VerifyReport verifyFile(const std::string& path);

// A log's location for messages: a file path as it is, a URI without its password.
std::string displayLocation(const std::string& location);

}  // namespace vigil::incidents
