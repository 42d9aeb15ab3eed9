#include "vigil/incidents/incident_store.h"

#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "canonical.h"
#include "db.h"
#include "schema.h"
#include "sodium_init.h"
#include "store_internal.h"
#include "utc_time.h"
#include "vigil/incidents/sha256.h"

namespace vigil::incidents {

using detail::Params;
using detail::Row;
using detail::Tx;
using detail::Value;

namespace {

const std::string kZeroHash(64, '0');

int rank(Role role) { return static_cast<int>(role); }

// The password policy: 8 to 4096 characters, and not the user's own name (in any case).
std::string hashPassword(const std::string& name, const std::string& password) {
  checkInput(password.size() >= 8, "a password needs at least 8 characters");
  const auto lower = [](std::string t) {
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  checkInput(lower(password) != lower(name), "a password may not be the user's name");
  checkInput(password.size() <= 4096, "a password may have at most 4096 characters");
  char out[crypto_pwhash_STRBYTES];
  if (crypto_pwhash_str(out, password.data(), password.size(), crypto_pwhash_OPSLIMIT_INTERACTIVE,
                        crypto_pwhash_MEMLIMIT_INTERACTIVE) != 0)
    throw std::runtime_error("out of memory while hashing a password");
  return out;
}

void checkName(const std::string& name) {
  checkInput(!name.empty() && name.size() <= 64, "a user name needs 1 to 64 characters");
  for (unsigned char c : name)
    checkInput(c > 0x20 && c != 0x7f, "a user name may not contain spaces or control characters");
}

}  // namespace

IncidentStore::IncidentStore(const std::string& path, StoreOptions options)
    : path_(path), options_(std::move(options)) {
  detail::initSodium();
  checkInput(!path.empty(), "no incident database file or URI given");
  db_ = detail::isPostgresUri(path) ? detail::openPostgres(path, options_.busyTimeoutMs, options_.statementTimeoutMs)
                                    : detail::openSqlite(path, options_.busyTimeoutMs);
  db_->openSchema(options_.migrateUpTo < 0 ? kSchemaVersion : options_.migrateUpTo, now());
}

IncidentStore::~IncidentStore() = default;

int IncidentStore::schemaVersion() const { return db_->schemaVersion(); }

std::string IncidentStore::displayName() const { return db_->where(); }

bool IncidentStore::isPostgres() const { return db_->postgres(); }

std::string IncidentStore::now() const { return options_.clock ? options_.clock() : detail::utcNow(); }

std::string IncidentStore::workstationName() const {
  if (!options_.workstation.empty()) return options_.workstation;
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || host[0] == 0) return "unknown";
  return host;
}

void IncidentStore::setMaxPageCount(std::int64_t pages) { db_->setMaxPageCount(pages); }

// ---------------------------------------------------------------- actors and roles

void IncidentStore::requireActor(const Actor& actor) const {
  if (actor.store_ != this) throw PermissionError("this user was not logged in on " + displayName());
  Row r;
  if (!db_->one("SELECT locked FROM users WHERE name = ?", {actor.name()}, r))
    throw PermissionError("user \"" + actor.name() + "\" no longer exists");
  if (r.integer(0)) throw PermissionError("user \"" + actor.name() + "\" is locked");
}

void IncidentStore::requireRole(const Actor& actor, Role minimum, const char* what) const {
  requireActor(actor);
  // The role as stored now: a demoted user loses the right at once.
  Row r;
  db_->one("SELECT role FROM users WHERE name = ?", {actor.name()}, r);
  const Role current = roleFromString(r.text(0));
  if (rank(current) < rank(minimum))
    throw PermissionError(std::string("user \"") + actor.name() + "\" (" + toString(current) +
                          ") may not " + what + "; that needs the " + toString(minimum) + " role");
}

namespace detail {

Batched auditAppend(const Row* head, const std::string& time, const std::string& actor, const std::string& action,
                      std::optional<std::int64_t> incidentId, const std::string& detail) {
  const std::int64_t seq = head ? head->integer(0) + 1 : 1;
  const std::string prev = head ? head->text(1) : kZeroHash;
  const Row canon = auditRow(seq, time, actor, action, incidentId, detail, prev);
  Params p = canon.values;
  p.push_back(Value(rowSha256(canon)));
  return {"INSERT INTO audit (seq, time, actor, action, incident_id, detail, prev_sha256, sha256) "
          "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
          std::move(p)};
}

Batched auditAppendInServer(const std::string& time, const std::string& actor, const std::string& action,
                            std::optional<std::int64_t> incidentId, const std::string& detail) {
  // The canonical text is "seq=...\n" + the fields between, made here + "prev_sha256=...\n":
  // only the first and the last come from the head.
  const auto canon = canonicalRow(auditRow(0, time, actor, action, incidentId, detail, kZeroHash));
  std::string middle;
  for (size_t c = 1; c + 1 < canon.size(); ++c) middle += canon[c].first + "=" + canon[c].second + "\n";
  return {"INSERT INTO audit (seq, time, actor, action, incident_id, detail, prev_sha256, sha256) "
          "SELECT h.seq + 1, ?1::text, ?2::bytea, ?3::bytea, ?4::bigint, ?5::bytea, h.sha256, "
          "encode(sha256(convert_to('seq=i' || (h.seq + 1)::text || E'\\n', 'UTF8') || ?6::bytea || "
          "convert_to('prev_sha256=t' || octet_length(h.sha256)::text || ':' || h.sha256 || E'\\n', 'UTF8')), 'hex') "
          "FROM (SELECT coalesce(l.seq, 0) AS seq, coalesce(l.sha256, '" + kZeroHash + "') AS sha256 "
          "FROM (VALUES (1)) AS one LEFT JOIN LATERAL "
          "(SELECT seq, sha256 FROM audit ORDER BY seq DESC LIMIT 1) AS l ON true) AS h",
          {Value(time), Value(actor), Value(action), Value::optionalInt(incidentId), Value(detail),
           Value::blob(middle)}};
}

}  // namespace detail

bool IncidentStore::maySee(const Actor& actor, const std::string& camera) const {
  if (actor.cameras().empty()) return true;
  const auto allowed = detail::splitList(actor.cameras());
  return std::find(allowed.begin(), allowed.end(), camera) != allowed.end();
}

void IncidentStore::appendAudit(const std::string& actor, const std::string& action,
                                std::optional<std::int64_t> incidentId, const std::string& detail) {
  // One chain: the next seq and its predecessor are read under the chain's lock.
  db_->lockAuditChain();
  Row last;
  const bool any = db_->one(detail::kAuditHead, {}, last);
  const detail::Batched append = detail::auditAppend(any ? &last : nullptr, now(), actor, action, incidentId, detail);
  db_->run(append.sql, append.params);
}

std::string IncidentStore::rehashRecord(std::int64_t id) {
  Row r;
  if (!db_->one("SELECT " + detail::recordColumns(*db_) + " FROM incidents WHERE id = ?", {id}, r))
    throw InputError("no incident " + std::to_string(id));
  const std::string hash = detail::rowSha256(r);
  db_->run("UPDATE incidents SET record_sha256 = ? WHERE id = ?", {hash, id});
  return hash;
}

// ---------------------------------------------------------------- users

bool IncidentStore::hasUsers() const {
  return db_->scalarInt("SELECT count(*) FROM (SELECT 1 FROM users LIMIT 1) AS u") != 0;
}

Actor IncidentStore::bootstrapUser(const std::string& name, Role role, const std::string& password) {
  checkName(name);
  const std::string hash = hashPassword(name, password);
  Tx t(*db_);
  if (hasUsers()) throw PermissionError("the database already has users; log in as an admin to add one");
  db_->run("INSERT INTO users (name, role, password_hash, created) VALUES (?, ?, ?, ?)",
           {name, toString(role), hash, now()});
  appendAudit(name, "user add", std::nullopt,
              "first user \"" + name + "\" (" + toString(role) + "), created without a login");
  t.commit();
  return Actor(this, name, role, "");
}

Actor IncidentStore::login(const std::string& name, const std::string& password) {
  std::optional<Role> role;
  std::string hash, cameras;
  bool locked = false;
  {
    Row r;
    if (db_->one("SELECT role, password_hash, locked, cameras FROM users WHERE name = ?", {name}, r)) {
      role = roleFromString(r.text(0));
      hash = r.text(1);
      locked = r.integer(2) != 0;
      cameras = r.text(3);
    }
  }
  // The slow Argon2id check runs outside the write transaction.
  const bool good = role && !locked &&
                    crypto_pwhash_str_verify(hash.c_str(), password.data(), password.size()) == 0;
  // Every login and failed login names the workstation it came from.
  const std::string at = " at workstation " + workstationName();
  Tx t(*db_);
  if (!role) {
    appendAudit(name, "failed login", std::nullopt, "unknown user" + at);
    t.commit();
    throw AuthError("unknown user \"" + name + "\"");
  }
  if (locked) {
    appendAudit(name, "failed login", std::nullopt, "account locked" + at);
    t.commit();
    throw AuthError("user \"" + name + "\" is locked after " + std::to_string(kMaxFailedLogins) +
                    " failed logins; an admin must set a new password (incidents users passwd)");
  }
  // On PostgreSQL a workstation changes the counters only through vigil_login_result.
  const std::string result =
      db_->postgres() ? "SELECT failed, locked FROM vigil_login_result(?1, ?2 <> 0, CAST(?3 AS integer))"
                      : "UPDATE users SET failed_attempts = CASE WHEN ?2 <> 0 THEN 0 ELSE failed_attempts + 1 END, "
                        "locked = CASE WHEN ?2 = 0 AND failed_attempts + 1 >= ?3 THEN 1 ELSE locked END "
                        "WHERE name = ?1 RETURNING failed_attempts, locked";
  if (!good) {
    Row r;
    db_->one(result, {name, 0, kMaxFailedLogins}, r);
    const std::int64_t failed = r.integer(0);
    const bool nowLocked = r.integer(1) != 0;
    appendAudit(name, "failed login", std::nullopt,
                "wrong password (" + std::to_string(failed) + " in a row)" + (nowLocked ? "; account locked" : "") + at);
    t.commit();
    throw AuthError(nowLocked ? "wrong password for \"" + name + "\"; the account is now locked"
                              : "wrong password for \"" + name + "\"");
  }
  db_->all(result, {name, 1, kMaxFailedLogins});
  appendAudit(name, "login", std::nullopt, std::string("role ") + toString(*role) + at);
  t.commit();
  return Actor(this, name, *role, cameras);
}

void IncidentStore::addUser(const Actor& actor, const std::string& name, Role role,
                            const std::string& password, const std::string& cameras) {
  requireRole(actor, Role::Admin, "add users");
  checkName(name);
  const std::string hash = hashPassword(name, password);
  Tx t(*db_);
  Row r;
  if (db_->one("SELECT 1 FROM users WHERE name = ?", {name}, r)) throw InputError("user \"" + name + "\" already exists");
  db_->run("INSERT INTO users (name, role, password_hash, created, cameras) VALUES (?, ?, ?, ?, ?)",
           {name, toString(role), hash, now(), cameras});
  appendAudit(actor.name(), "user add", std::nullopt,
              "user \"" + name + "\" (" + toString(role) + ")" + (cameras.empty() ? "" : " cameras " + cameras));
  t.commit();
}

void IncidentStore::setRole(const Actor& actor, const std::string& name, Role role) {
  requireRole(actor, Role::Admin, "change roles");
  Tx t(*db_);
  Row r;
  if (!db_->one("SELECT role FROM users WHERE name = ?", {name}, r)) throw InputError("unknown user \"" + name + "\"");
  const std::string before = r.text(0);
  db_->run("UPDATE users SET role = ? WHERE name = ?", {toString(role), name});
  appendAudit(actor.name(), "role change", std::nullopt,
              "user \"" + name + "\": " + before + " -> " + toString(role));
  t.commit();
}

void IncidentStore::setPassword(const Actor& actor, const std::string& name, const std::string& password) {
  if (name != actor.name())
    requireRole(actor, Role::Admin, "set another user's password");
  else
    requireActor(actor);
  const std::string hash = hashPassword(name, password);
  Tx t(*db_);
  if (db_->run("UPDATE users SET password_hash = ?, failed_attempts = 0, locked = 0 WHERE name = ?", {hash, name}) == 0)
    throw InputError("unknown user \"" + name + "\"");
  appendAudit(actor.name(), "password change", std::nullopt, "user \"" + name + "\" (unlocked)");
  t.commit();
}

Actor IncidentStore::adoptLogin(const Actor& verified, const std::string& serverName) {
  if (verified.store_ == this || verified.store_ == nullptr)
    throw PermissionError("only a login on another log (the server) can be adopted");
  Row r;
  if (!db_->one("SELECT role, locked, cameras FROM users WHERE name = ?", {verified.name()}, r))
    throw PermissionError("user \"" + verified.name() + "\" is not in " + displayName() + " (no online login copied it)");
  if (r.integer(1) != 0) throw PermissionError("user \"" + verified.name() + "\" is locked in " + displayName());
  if (roleFromString(r.text(0)) != verified.role() || r.text(2) != verified.cameras())
    throw PermissionError("user \"" + verified.name() + "\" has another role or cameras in " + displayName());
  Tx t(*db_);
  appendAudit(verified.name(), "login", std::nullopt,
              std::string("role ") + toString(verified.role()) + ", spool of " + serverName + " at workstation " +
                  workstationName());
  t.commit();
  return Actor(this, verified.name(), verified.role(), verified.cameras());
}

std::vector<UserInfo> IncidentStore::users(const Actor& actor) const {
  requireRole(actor, Role::Supervisor, "list users");
  std::vector<UserInfo> out;
  db_->query("SELECT name, role, locked, failed_attempts, cameras FROM users ORDER BY name", {}, [&out](const Row& r) {
    UserInfo u;
    u.name = r.text(0);
    u.role = roleFromString(r.text(1));
    u.locked = r.integer(2) != 0;
    u.failedAttempts = static_cast<int>(r.integer(3));
    u.cameras = r.text(4);
    out.push_back(u);
  });
  return out;
}

std::string displayLocation(const std::string& location) {
  return detail::isPostgresUri(location) ? detail::redactUri(location) : location;
}

int IncidentStore::statementBound() const {
  return options_.statementTimeoutMs > 0 ? options_.statementTimeoutMs : std::max(30000, 6 * options_.busyTimeoutMs);
}

VerifyReport IncidentStore::verify() const {
  // A whole log streams for minutes: no bound on this one statement.
  db_->setStatementTimeout(0);
  try {
    VerifyReport r = detail::verifyDatabase(*db_);
    db_->setStatementTimeout(statementBound());
    return r;
  } catch (...) {
    try {
      db_->setStatementTimeout(statementBound());
    } catch (...) {
    }
    throw;
  }
}

}  // namespace vigil::incidents
