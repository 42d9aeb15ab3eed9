// The incident store: schema and migrations, file mode, roles enforced in the store,
// lock-out, hostile strings, hash chain and append-only audit, full disk, locked database,
// retention. Every test runs on both backends: SQLite and PostgreSQL (a server of this test
// program, tests/pg/pg_test_server.sh).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <opencv2/core.hpp>

#include "incident_fixture.h"
#include "temp_dir.h"
#include "vigil/incidents/incident_store.h"

using namespace vigil::incidents;
using vigil::test::kPassword;
using vigil::test::makeIncident;
using vigil::test::Backend;
using vigil::test::RawDb;
using vigil::test::RawLog;
using vigil::test::TempDir;

namespace {

int fileMode(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return -1;
  return static_cast<int>(st.st_mode & 0777);
}

bool anyProblemContains(const VerifyReport& r, const std::string& text) {
  for (const auto& p : r.problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

// A store with admin "root", supervisor "sup" and operator "op"; returns the admin.
struct Station {
  explicit Station(const std::string& path, StoreOptions options = {}) : store(path, std::move(options)) {
    Actor admin = store.bootstrapUser("root", Role::Admin, kPassword);
    store.addUser(admin, "sup", Role::Supervisor, kPassword);
    store.addUser(admin, "op", Role::Operator, kPassword);
  }
  Actor as(const std::string& name) { return store.login(name, kPassword); }
  IncidentStore store;
};

class Store : public ::testing::TestWithParam<Backend> {
 protected:
  bool pg() const { return GetParam() == Backend::Postgres; }
  std::string newLog(const TempDir& dir, const std::string& file = "log.db") const {
    return vigil::test::newLog(GetParam(), dir, file);
  }
  // The SQL for this backend.
  std::string sql(const std::string& sqlite, const std::string& postgres) const { return pg() ? postgres : sqlite; }
};

}  // namespace

TEST_P(Store, NewDatabaseIsOwnerOnlyWalAndCurrentSchema) {
  TempDir dir;
  const std::string path = newLog(dir);
  ::umask(022);
  {
    Station s(path);
    s.store.insert(s.as("op"), makeIncident(1));
    EXPECT_EQ(s.store.schemaVersion(), IncidentStore::kSchemaVersion);
    EXPECT_EQ(s.store.isPostgres(), pg());
    if (!pg()) {
      EXPECT_EQ(fileMode(path), 0600);
      EXPECT_EQ(fileMode(path + "-wal"), 0600);
    }
  }
  RawLog raw(GetParam(), path);
  EXPECT_EQ(raw.scalar("SELECT max(version) FROM schema_version"), IncidentStore::kSchemaVersion);
  if (pg()) {
    // Owner-only on a server: no right for PUBLIC; workstations insert and read, never change.
    EXPECT_EQ(raw.scalar("SELECT has_table_privilege('public', 'incidents', 'SELECT')"), 0);
    EXPECT_EQ(raw.scalar("SELECT has_table_privilege('vigil_workstation', 'incidents', 'INSERT')"), 1);
    EXPECT_EQ(raw.scalar("SELECT has_table_privilege('vigil_workstation', 'incidents', 'UPDATE')"), 0);
    EXPECT_EQ(raw.scalar("SELECT has_table_privilege('vigil_workstation', 'audit', 'DELETE')"), 0);
    EXPECT_EQ(raw.scalar("SELECT count(*) FROM pg_indexes WHERE tablename = 'incidents'"), 5);  // pkey + 4 filters
    return;
  }
  EXPECT_EQ(raw.scalar("SELECT journal_mode = 'wal' FROM pragma_journal_mode"), 1);
  EXPECT_EQ(raw.scalar("SELECT auto_vacuum FROM pragma_auto_vacuum"), 2);  // incremental
  EXPECT_EQ(raw.scalar("SELECT page_size FROM pragma_page_size"), 65536);
}

TEST_P(Store, MigratesAnOlderSchemaKeepingItsData) {
  TempDir dir;
  const std::string path = newLog(dir);
  {
    StoreOptions v1;
    v1.migrateUpTo = 1;
    IncidentStore old(path, v1);
    EXPECT_EQ(old.schemaVersion(), 1);
    old.bootstrapUser("root", Role::Admin, kPassword);
  }
  {
    RawLog raw(GetParam(), path);
    EXPECT_EQ(raw.scalar(sql("SELECT count(*) FROM pragma_table_info('users') WHERE name = 'cameras'",
                             "SELECT count(*) FROM information_schema.columns WHERE table_name = 'users' "
                             "AND column_name = 'cameras'")),
              0);
  }
  IncidentStore store(path);
  EXPECT_EQ(store.schemaVersion(), IncidentStore::kSchemaVersion);
  Actor root = store.login("root", kPassword);  // the v1 user survived; v2 reads cameras
  EXPECT_EQ(root.role(), Role::Admin);
  RawLog raw(GetParam(), path);
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM schema_version"), IncidentStore::kSchemaVersion);
  EXPECT_EQ(raw.scalar(sql("SELECT count(*) FROM sqlite_master WHERE name = 'incidents_camera_time'",
                           "SELECT count(*) FROM pg_indexes WHERE indexname = 'incidents_camera_time'")),
            1);
}

TEST_P(Store, RefusesNewerSchemaAndForeignFilesWithoutChangingThem) {
  TempDir dir;
  const std::string path = newLog(dir);
  { Station s(path); }
  {
    RawLog raw(GetParam(), path);
    ASSERT_EQ(raw.exec("INSERT INTO schema_version VALUES (99, 'future')"), RawLog::Ok);
    if (!pg()) raw.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const auto state = [&] {
    if (!pg()) return vigil::test::readFileBytes(path);
    RawLog raw(GetParam(), path);
    return std::to_string(raw.scalar("SELECT count(*) FROM schema_version")) + "/" +
           std::to_string(raw.scalar("SELECT count(*) FROM audit"));
  };
  const std::string before = state();
  try {
    IncidentStore store(path);
    FAIL() << "a schema from the future was accepted";
  } catch (const SchemaError& e) {
    EXPECT_NE(std::string(e.what()).find("99"), std::string::npos) << e.what();
  }
  EXPECT_EQ(state(), before);
  EXPECT_THROW(verifyFile(path), SchemaError);
  if (pg()) return;  // another program's database: tst_incident_store_server.cpp

  const std::string text = dir.file("notes.txt");
  vigil::test::writeFileBytes(text, "this is not a database, it is a text file of some length...\n");
  EXPECT_THROW(IncidentStore{text}, SchemaError);
  EXPECT_EQ(vigil::test::readFileBytes(text), "this is not a database, it is a text file of some length...\n");
  EXPECT_THROW(verifyFile(text), SchemaError);
}

TEST_P(Store, EvidenceRoundTripsExactlyWithHashes) {
  TempDir dir;
  Station s(newLog(dir));
  const NewIncident n = makeIncident(7, 80, 60);
  Actor op = s.as("op");
  const auto id = s.store.insert(op, n);
  const Incident got = s.store.get(op, id);
  ASSERT_EQ(got.evidence.size(), n.images.size());
  for (size_t k = 0; k < n.images.size(); ++k) {
    const EvidenceBlob& b = got.evidence[k];
    EXPECT_EQ(b.name, n.images[k].name);
    EXPECT_EQ(b.sha256.size(), 64u);
    const cv::Mat back = b.decode();
    ASSERT_EQ(back.type(), n.images[k].image.type()) << b.name;
    EXPECT_EQ(cv::norm(back, n.images[k].image, cv::NORM_INF), 0.0) << b.name << " is not lossless";
  }
  EXPECT_EQ(got.summary.operatorName, "op");
  EXPECT_EQ(got.roi, n.roi);
  EXPECT_EQ(got.summary.review, ReviewState::New);
  EXPECT_TRUE(s.store.verify().ok());
}

TEST_P(Store, RolesAreEnforcedInTheStore) {
  TempDir dir;
  Station s(newLog(dir));
  Actor op = s.as("op");
  Actor sup = s.as("sup");
  Actor root = s.as("root");
  const auto id = s.store.insert(op, makeIncident(1));
  EXPECT_THROW(s.store.purge(op, 31), PermissionError);
  EXPECT_THROW(s.store.setRole(op, "op", Role::Admin), PermissionError);
  EXPECT_THROW(s.store.addUser(op, "mallory", Role::Admin, kPassword), PermissionError);
  EXPECT_THROW(s.store.setReview(op, id, ReviewState::Reviewed), PermissionError);
  EXPECT_THROW(s.store.setHold(op, id, true), PermissionError);
  EXPECT_THROW(s.store.audit(op), PermissionError);
  EXPECT_THROW(s.store.setPassword(op, "root", "new password 123"), PermissionError);
  EXPECT_THROW(s.store.setRole(sup, "op", Role::Supervisor), PermissionError);
  s.store.setReview(sup, id, ReviewState::Escalated);
  s.store.setHold(sup, id, true);
  EXPECT_EQ(s.store.get(sup, id, false).summary.review, ReviewState::Escalated);
  // A demoted supervisor loses the right at once, with the Actor still in hand.
  s.store.setRole(root, "sup", Role::Operator);
  EXPECT_THROW(s.store.setReview(sup, id, ReviewState::Reviewed), PermissionError);
  // An Actor of another store is refused.
  TempDir other;
  Station t(newLog(other, "other.db"));
  EXPECT_THROW(s.store.insert(t.as("op"), makeIncident(2)), PermissionError);
  // Role changes are audited.
  bool seen = false;
  for (const AuditRow& r : s.store.audit(root)) seen = seen || (r.action == "role change" && r.actor == "root");
  EXPECT_TRUE(seen);
}

TEST_P(Store, CameraRestrictedUsersSeeOnlyTheirCameras) {
  TempDir dir;
  Station s(newLog(dir));
  Actor root = s.as("root");
  s.store.addUser(root, "east", Role::Operator, kPassword, "cam-east");
  Actor op = s.as("op");
  const auto west = s.store.insert(op, makeIncident(1, 32, 24, "cam-west"));
  Actor east = s.as("east");
  const auto mine = s.store.insert(east, makeIncident(2, 32, 24, "cam-east"));
  EXPECT_THROW(s.store.insert(east, makeIncident(3, 32, 24, "cam-west")), PermissionError);
  const IncidentPage page = s.store.list(east, {});
  ASSERT_EQ(page.total, 1);
  EXPECT_EQ(page.incidents[0].id, mine);
  EXPECT_THROW(s.store.get(east, west), vigil::InputError);
}

TEST_P(Store, LocksOutAfterFiveFailuresUntilAdminResets) {
  TempDir dir;
  Station s(newLog(dir));
  for (int k = 0; k < IncidentStore::kMaxFailedLogins; ++k)
    EXPECT_THROW(s.store.login("op", "wrong password"), AuthError);
  try {
    s.store.login("op", kPassword);
    FAIL() << "a locked account logged in";
  } catch (const AuthError& e) {
    EXPECT_NE(std::string(e.what()).find("locked"), std::string::npos) << e.what();
  }
  EXPECT_THROW(s.store.login("nobody", kPassword), AuthError);
  Actor root = s.as("root");
  bool locked = false;
  for (const UserInfo& u : s.store.users(root)) locked = locked || (u.name == "op" && u.locked);
  EXPECT_TRUE(locked);
  s.store.setPassword(root, "op", "a brand new password");
  EXPECT_NO_THROW(s.store.login("op", "a brand new password"));
  int failed = 0;
  for (const AuditRow& r : s.store.audit(root)) failed += r.action == "failed login";
  EXPECT_EQ(failed, IncidentStore::kMaxFailedLogins + 2);  // 5 wrong, 1 locked, 1 unknown
  // A correct login resets the count: four failures do not lock.
  for (int k = 0; k < 4; ++k) EXPECT_THROW(s.store.login("sup", "nope nope"), AuthError);
  s.as("sup");
  for (int k = 0; k < 4; ++k) EXPECT_THROW(s.store.login("sup", "nope nope"), AuthError);
  EXPECT_NO_THROW(s.as("sup"));
}

TEST_P(Store, PasswordPolicyAndLoginsAuditedWithTheWorkstation) {
  TempDir dir;
  StoreOptions o;
  o.workstation = "control-room-3";
  Station s(newLog(dir), o);
  Actor root = s.as("root");
  // Too short, or the user's own name in any case: refused, nothing stored.
  EXPECT_THROW(s.store.addUser(root, "newcomer", Role::Operator, "short"), vigil::InputError);
  EXPECT_THROW(s.store.addUser(root, "Controller", Role::Operator, "controller"), vigil::InputError);
  EXPECT_THROW(s.store.setPassword(root, "op", "OP"), vigil::InputError);
  EXPECT_THROW(s.store.login("Controller", "controller"), AuthError);  // was never added
  s.store.addUser(root, "operator1", Role::Operator, "operator1 on duty");  // containing it is fine
  EXPECT_THROW(s.store.setPassword(root, "operator1", "Operator1"), vigil::InputError);
  EXPECT_NO_THROW(s.store.login("operator1", "operator1 on duty"));
  EXPECT_THROW(s.store.login("op", "wrong password"), AuthError);
  int named = 0, logins = 0;
  for (const AuditRow& r : s.store.audit(root)) {
    if (r.action != "login" && r.action != "failed login") continue;
    ++logins;
    named += r.detail.find("at workstation control-room-3") != std::string::npos;
  }
  EXPECT_GE(logins, 4);
  EXPECT_EQ(named, logins);
  // Without a name given, the host's name.
  TempDir other;
  Station t(newLog(other));
  EXPECT_THROW(t.store.login("nobody", kPassword), AuthError);
  const std::string expected = "unknown user at workstation " + t.store.workstationName();
  EXPECT_NE(t.store.workstationName(), "");
  bool found = false;
  for (const AuditRow& r : t.store.audit(t.as("root"))) found = found || (r.action == "failed login" && r.detail == expected);
  EXPECT_TRUE(found) << expected;
}

TEST_P(Store, HostileStringsAreStoredVerbatim) {
  TempDir dir;
  Station s(newLog(dir));
  Actor op = s.as("op");
  NewIncident n = makeIncident(3);
  const std::string sql = "'); DROP TABLE incidents; -- \" OR 1=1; /*";
  std::string big(10240, 'x');
  for (size_t k = 0; k < big.size(); k += 97) big[k] = static_cast<char>('A' + k % 26);
  const std::string control = std::string("bell\a esc\x1b[31m nul") + std::string(1, '\0') + "after\r\n\t\x7f";
  const std::string rtl = "\u202Eevil\u202C \u200F\u05E9\u05DC\u05D5\u05DD \u0627\u0644\u0633\u0644\u0627\u0645";
  n.notes = sql + big + control + rtl;
  n.camera = sql;
  n.reason = control;
  n.tags = rtl;
  n.verdict = sql;
  const auto id = s.store.insert(op, n);
  const Incident got = s.store.get(op, id, false);
  EXPECT_EQ(got.notes, n.notes);
  EXPECT_EQ(got.notes.size(), sql.size() + big.size() + control.size() + rtl.size());
  EXPECT_EQ(got.summary.camera, sql);
  EXPECT_EQ(got.reason, control);
  EXPECT_EQ(got.tags, rtl);
  IncidentFilter f;
  f.camera = sql;
  f.verdict = sql;
  EXPECT_EQ(s.store.list(op, f).total, 1);
  s.store.addNote(op, id, control);
  EXPECT_NE(s.store.get(op, id, false).notes.find(control), std::string::npos);
  EXPECT_TRUE(s.store.verify().ok());
  // A hostile user name is refused; a hostile login attempt is only audited.
  Actor root = s.as("root");
  EXPECT_THROW(s.store.addUser(root, "a b", Role::Operator, kPassword), vigil::InputError);
  EXPECT_THROW(s.store.login(sql, kPassword), AuthError);
  EXPECT_EQ(s.store.audit(root).back().actor, sql);
}

TEST_P(Store, AuditTrailIsAppendOnly) {
  TempDir dir;
  const std::string path = newLog(dir);
  Station s(path);
  s.store.insert(s.as("op"), makeIncident(1));
  RawLog raw(GetParam(), path);
  const long long rows = raw.scalar("SELECT count(*) FROM audit");
  EXPECT_EQ(raw.exec("UPDATE audit SET detail = 'nothing happened' WHERE seq = 1"), RawLog::Refused);
  EXPECT_NE(raw.errmsg().find("append-only"), std::string::npos) << raw.errmsg();
  EXPECT_EQ(raw.exec("DELETE FROM audit WHERE seq = 2"), RawLog::Refused);
  EXPECT_EQ(raw.exec("DELETE FROM audit"), RawLog::Refused);
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM audit"), rows);
  // Every row links to the previous one.
  const auto trail = s.store.audit(s.as("root"));
  for (size_t k = 1; k < trail.size(); ++k) EXPECT_EQ(trail[k].prevSha256, trail[k - 1].sha256);
  EXPECT_EQ(trail.front().prevSha256, std::string(64, '0'));
}

TEST_P(Store, HashChainAndRecordHashesDetectTampering) {
  TempDir dir;
  const std::string path = newLog(dir);
  Station s(path);
  Actor op = s.as("op");
  for (int k = 0; k < 3; ++k) s.store.insert(op, makeIncident(k));
  ASSERT_TRUE(s.store.verify().ok()) << s.store.verify().problems.front();
  RawLog raw(GetParam(), path);
  // Someone with file access drops the triggers and rewrites history.
  ASSERT_EQ(raw.exec(sql("DROP TRIGGER audit_no_update; DROP TRIGGER audit_no_delete",
                         "DROP TRIGGER audit_no_update ON audit")),
            RawLog::Ok);
  ASSERT_EQ(raw.exec("UPDATE audit SET actor = 'someone else' WHERE seq = 4"), RawLog::Ok);
  VerifyReport r = s.store.verify();
  EXPECT_TRUE(anyProblemContains(r, "audit row 4: content")) << (r.ok() ? "" : r.problems.front());
  // Deleting a row breaks the chain.
  ASSERT_EQ(raw.exec("DELETE FROM audit WHERE seq = 6"), RawLog::Ok);
  r = s.store.verify();
  EXPECT_TRUE(anyProblemContains(r, "missing"));
  EXPECT_TRUE(anyProblemContains(r, "audit row 7: prev_sha256"));
  // A changed note: the record no longer matches its hash.
  ASSERT_EQ(raw.exec("UPDATE incidents SET notes = 'nothing to see' WHERE id = 2"), RawLog::Ok);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident 2: record does not match"));
  // The record hash recomputed to match: the audit trail still remembers the original.
  ASSERT_EQ(raw.exec("UPDATE incidents SET verdict = 'umbrella', record_sha256 = 'f' WHERE id = 3"), RawLog::Ok);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident 3: record sha256 differs"));
  // A swapped blob.
  ASSERT_EQ(raw.exec(sql("UPDATE evidence SET data = X'00' WHERE incident_id = 1 AND name = 'light1'",
                         "UPDATE evidence SET data = '\\x00'::bytea WHERE incident_id = 1 AND name = 'light1'")),
            RawLog::Ok);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident 1: evidence light1 does not match"));
}

TEST_P(Store, AnalysisIsStoredAndCoveredByTheRecordHash) {
  TempDir dir;
  const std::string path = newLog(dir);
  Station s(path);
  Actor op = s.as("op");
  const std::int64_t with = s.store.insert(op, makeIncident(1));
  const std::int64_t without = s.store.insert(op, makeIncident(3));
  EXPECT_EQ(s.store.get(op, with).analysisJson, makeIncident(1).analysisJson);
  EXPECT_EQ(s.store.get(op, without).analysisJson, "");
  ASSERT_TRUE(s.store.verify().ok()) << s.store.verify().problems.front();
  RawLog raw(GetParam(), path);
  ASSERT_EQ(raw.exec("UPDATE incidents SET analysis = '{}' WHERE id = " + std::to_string(with)), RawLog::Ok);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident " + std::to_string(with) + ": record does not match"));
  // An analysis slipped into a record that had none is caught too.
  ASSERT_EQ(raw.exec("UPDATE incidents SET analysis = '{\"object_class\":\"umbrella\"}' WHERE id = " +
                     std::to_string(without)),
            RawLog::Ok);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident " + std::to_string(without) + ": record does not match"));
}

TEST_P(Store, FullDiskIsAClearErrorAndNothingCommittedIsLost) {
  TempDir dir;
  const std::string path = newLog(dir);
  Station s(path);
  Actor op = s.as("op");
  const auto first = s.store.insert(op, makeIncident(1, 64, 48));
  RawLog raw(GetParam(), path);
  // SQLite: a page quota. PostgreSQL: the server answers a large write with disk_full
  // (SQLSTATE 53100), as a server whose disk is full does.
  const auto diskFull = [&](bool full) {
    if (!pg()) {
      s.store.setMaxPageCount(full ? raw.scalar("SELECT page_count FROM pragma_page_count") + 4 : 1 << 30);
      return;
    }
    ASSERT_EQ(raw.exec(full ? "CREATE FUNCTION full_disk() RETURNS trigger LANGUAGE plpgsql AS $$ BEGIN "
                              "IF octet_length(NEW.data) > 20000 THEN RAISE EXCEPTION 'could not extend file' "
                              "USING ERRCODE = 'disk_full'; END IF; RETURN NEW; END $$; "
                              "CREATE TRIGGER full_disk BEFORE INSERT ON evidence FOR EACH ROW EXECUTE FUNCTION full_disk()"
                            : "DROP TRIGGER full_disk ON evidence"),
              RawLog::Ok)
        << raw.errmsg();
  };
  diskFull(true);  // room for a few pages only
  try {
    s.store.insert(op, makeIncident(2, 640, 480));
    FAIL() << "a 640x480 incident fitted in 4 pages";
  } catch (const StoreFullError& e) {
    EXPECT_NE(std::string(e.what()).find("full"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.store.list(op, {}).total, 1);
  EXPECT_EQ(s.store.get(op, first, false).summary.id, first);
  diskFull(false);  // space is back
  const auto next = s.store.insert(op, makeIncident(3, 640, 480));
  EXPECT_GT(next, first);
  EXPECT_EQ(s.store.list(op, {}).total, 2);
  EXPECT_TRUE(s.store.verify().ok());
}

TEST_P(Store, LockedDatabaseIsAClearErrorAndWorksOnceReleased) {
  TempDir dir;
  const std::string path = newLog(dir);
  StoreOptions quick;
  quick.busyTimeoutMs = 100;
  Station s(path, quick);
  Actor op = s.as("op");
  s.store.insert(op, makeIncident(1));
  RawLog other(GetParam(), path);  // a second process's connection
  ASSERT_EQ(other.exec(sql("BEGIN EXCLUSIVE", "BEGIN; LOCK TABLE audit IN ACCESS EXCLUSIVE MODE")), RawLog::Ok);
  EXPECT_THROW(s.store.insert(op, makeIncident(2)), StoreBusyError);
  ASSERT_EQ(other.exec("ROLLBACK"), RawLog::Ok);
  EXPECT_NO_THROW(s.store.insert(op, makeIncident(3)));
  EXPECT_EQ(s.store.list(op, {}).total, 2);
  EXPECT_TRUE(s.store.verify().ok());
}

TEST_P(Store, ListFiltersPagesAndCountsEveryMatch) {
  TempDir dir;
  std::string clock = "2026-01-01T00:00:00.000Z";
  StoreOptions o;
  o.clock = [&clock] { return clock; };
  Station s(newLog(dir), o);
  Actor op = s.as("op");
  Actor sup = s.as("sup");
  for (int k = 0; k < 20; ++k) {
    clock = "2026-01-" + std::string(k + 1 < 10 ? "0" : "") + std::to_string(k + 1) + "T12:00:00.000Z";
    const auto id = s.store.insert(op, makeIncident(k, 16, 12, k % 4 ? "cam-1" : "cam-2"));
    if (k % 5 == 0) s.store.setReview(sup, id, ReviewState::Reviewed);
  }
  EXPECT_EQ(s.store.list(op, {}).total, 20);
  IncidentFilter f;
  f.camera = "cam-2";
  EXPECT_EQ(s.store.list(op, f).total, 5);
  f = {};
  f.verdict = "knife";
  EXPECT_EQ(s.store.list(op, f).total, 10);
  f = {};
  f.review = ReviewState::Reviewed;
  EXPECT_EQ(s.store.list(op, f).total, 4);
  f = {};
  f.since = "2026-01-15";
  EXPECT_EQ(s.store.list(op, f).total, 6);
  f.limit = 4;
  const IncidentPage page = s.store.list(op, f);
  EXPECT_EQ(page.total, 6);
  ASSERT_EQ(page.incidents.size(), 4u);
  EXPECT_EQ(page.incidents[0].time, "2026-01-20T12:00:00.000Z");  // newest first
  f = {};
  f.tag = "seed3";
  EXPECT_EQ(s.store.list(op, f).total, 1);
  f = {};
  f.since = "yesterday";
  EXPECT_THROW(s.store.list(op, f), vigil::InputError);
}

TEST_P(Store, ListSortsByAnyColumnBothWays) {
  TempDir dir;
  Station s(newLog(dir));
  Actor op = s.as("op");
  for (int k = 0; k < 12; ++k) s.store.insert(op, makeIncident(k * 7 % 12, 16, 12, "cam-" + std::to_string(k % 3)));
  IncidentFilter f;
  f.sortBy = SortKey::Confidence;
  f.ascending = true;
  auto page = s.store.list(op, f).incidents;
  ASSERT_EQ(page.size(), 12u);
  for (size_t i = 1; i < page.size(); ++i) EXPECT_LE(page[i - 1].confidence, page[i].confidence);
  f.ascending = false;
  page = s.store.list(op, f).incidents;
  for (size_t i = 1; i < page.size(); ++i) EXPECT_GE(page[i - 1].confidence, page[i].confidence);
  f.sortBy = SortKey::Camera;
  f.ascending = true;
  f.limit = 5;
  f.offset = 3;
  page = s.store.list(op, f).incidents;
  ASSERT_EQ(page.size(), 5u);
  EXPECT_EQ(page.front().camera, "cam-0");  // 4 on cam-0, the 4th of them
  EXPECT_EQ(page.back().camera, "cam-1");
  f = {};
  f.sortBy = SortKey::Id;
  f.ascending = true;
  EXPECT_EQ(s.store.list(op, f).incidents.front().id, 1);
}

TEST_P(Store, PurgeKeepsHeldIncidentsAuditsAndReclaimsSpace) {
  TempDir dir;
  const std::string path = newLog(dir);
  std::string clock = "2026-01-01T08:00:00.000Z";
  StoreOptions o;
  o.clock = [&clock] { return clock; };
  Station s(path, o);
  Actor op = s.as("op");
  Actor sup = s.as("sup");
  std::vector<std::int64_t> old;
  for (int k = 0; k < 6; ++k) old.push_back(s.store.insert(op, makeIncident(k, 320, 240)));
  s.store.setHold(sup, old[2], true);
  clock = "2026-03-01T08:00:00.000Z";
  const auto recent = s.store.insert(op, makeIncident(9, 320, 240));
  EXPECT_THROW(s.store.purge(op, 31), PermissionError);
  const PurgeResult r = s.store.purge(sup, 31);
  EXPECT_EQ(r.purged, 5);
  EXPECT_EQ(r.keptOnHold, 1);
  if (!pg()) {
    EXPECT_LT(r.bytesAfter, r.bytesBefore);
  }
  const IncidentPage page = s.store.list(op, {});
  ASSERT_EQ(page.total, 2);
  EXPECT_EQ(page.incidents[0].id, recent);
  EXPECT_EQ(page.incidents[1].id, old[2]);
  EXPECT_TRUE(page.incidents[1].hold);
  const auto trail = s.store.audit(sup);
  EXPECT_EQ(trail.back().action, "purge");
  EXPECT_NE(trail.back().detail.find("5 purged"), std::string::npos) << trail.back().detail;
  EXPECT_TRUE(s.store.verify().ok()) << s.store.verify().problems.front();
  RawLog raw(GetParam(), path);
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM evidence"), 2 * 6);  // cascaded
  if (pg()) {
    // The server keeps its files and reuses what the purge freed (VACUUM): five new
    // incidents of the same size fit in it, the log hardly grows.
    for (int k = 0; k < 5; ++k) s.store.insert(op, makeIncident(20 + k, 320, 240));
    const long long after = raw.scalar("SELECT pg_total_relation_size('evidence')");
    EXPECT_LT(after, r.bytesBefore) << "before the purge " << r.bytesBefore << ", after 5 new " << after;
  }
}

TEST_P(Store, CamerasAndReportsFollowTheRoles) {
  TempDir dir;
  Station s(newLog(dir));
  Actor op = s.as("op");
  Actor sup = s.as("sup");
  const auto id = s.store.insert(op, makeIncident(1, 16, 12, "cam-b"));
  s.store.insert(op, makeIncident(2, 16, 12, "cam-a"));
  s.store.insert(op, makeIncident(3, 16, 12, "cam-b"));
  EXPECT_EQ(s.store.cameras(op), (std::vector<std::string>{"cam-a", "cam-b"}));
  EXPECT_THROW(s.store.recordReport(op, id, "r.pdf", std::string(64, 'a')), PermissionError);
  EXPECT_THROW(s.store.recordReport(sup, 99, "r.pdf", std::string(64, 'a')), vigil::InputError);
  s.store.recordReport(sup, id, "r.pdf", std::string(64, 'a'));
  const auto rows = s.store.audit(sup, id);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back().action, "report");
  EXPECT_NE(rows.back().detail.find("r.pdf"), std::string::npos);
  EXPECT_TRUE(s.store.verify().ok());
}

TEST_P(Store, StationChangesAndCameraEventsJoinTheAuditChain) {
  TempDir dir;
  Station s(newLog(dir));
  Actor admin = s.as("root");
  s.store.addUser(admin, "tech", Role::Technician, kPassword);
  s.store.addUser(admin, "cam1op", Role::Operator, kPassword, "cam1");
  EXPECT_THROW(s.store.recordStationChange(s.as("op"), "cam1 settle", "80 ms", "120 ms"), PermissionError);
  s.store.recordStationChange(s.as("tech"), "cam1 settle", "80 ms", "120 ms");
  s.store.recordCameraEvent(s.as("op"), "cam2", "offline", "2026-12-20T12:03:10.000Z", "no frame for 2 s");
  EXPECT_THROW(s.store.recordCameraEvent(s.as("cam1op"), "cam2", "online", "2026-12-20T12:03:20.000Z", ""),
               PermissionError);
  EXPECT_THROW(s.store.recordCameraEvent(s.as("op"), "", "online", "", ""), vigil::InputError);
  const auto trail = s.store.audit(admin);
  std::vector<AuditRow> events;
  for (const auto& row : trail)
    if (row.action == "station change" || row.action.rfind("camera ", 0) == 0) events.push_back(row);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].actor, "tech");
  EXPECT_EQ(events[0].detail, "cam1 settle: 80 ms -> 120 ms");
  EXPECT_EQ(events[1].action, "camera offline");
  EXPECT_EQ(events[1].detail, "camera cam2 at 2026-12-20T12:03:10.000Z; no frame for 2 s");
  EXPECT_TRUE(s.store.verify().ok());
}

INSTANTIATE_TEST_SUITE_P(Backends, Store, ::testing::Values(Backend::Sqlite, Backend::Postgres),
                         [](const ::testing::TestParamInfo<Backend>& p) { return vigil::test::backendName(p.param); });
