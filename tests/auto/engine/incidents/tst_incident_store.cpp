// The incident store: schema and migrations, file mode, roles enforced in the store,
// lock-out, hostile strings, hash chain and append-only audit, full disk, locked database,
// retention.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <opencv2/core.hpp>

#include "incident_fixture.h"
#include "temp_dir.h"
#include "vigil/incidents/incident_store.h"

using namespace vigil::incidents;
using vigil::test::kPassword;
using vigil::test::makeIncident;
using vigil::test::RawDb;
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

}  // namespace

TEST(IncidentStore, NewDatabaseIsOwnerOnlyWalAndCurrentSchema) {
  TempDir dir;
  const std::string path = dir.file("log.db");
  ::umask(022);
  {
    Station s(path);
    s.store.insert(s.as("op"), makeIncident(1));
    EXPECT_EQ(s.store.schemaVersion(), IncidentStore::kSchemaVersion);
    EXPECT_EQ(fileMode(path), 0600);
    EXPECT_EQ(fileMode(path + "-wal"), 0600);
  }
  RawDb raw(path);
  EXPECT_EQ(raw.scalar("SELECT journal_mode = 'wal' FROM pragma_journal_mode"), 1);
  EXPECT_EQ(raw.scalar("SELECT max(version) FROM schema_version"), IncidentStore::kSchemaVersion);
  EXPECT_EQ(raw.scalar("SELECT auto_vacuum FROM pragma_auto_vacuum"), 2);  // incremental
  EXPECT_EQ(raw.scalar("SELECT page_size FROM pragma_page_size"), 65536);
}

TEST(IncidentStore, MigratesAnOlderSchemaKeepingItsData) {
  TempDir dir;
  const std::string path = dir.file("log.db");
  {
    StoreOptions v1;
    v1.migrateUpTo = 1;
    IncidentStore old(path, v1);
    EXPECT_EQ(old.schemaVersion(), 1);
    old.bootstrapUser("root", Role::Admin, kPassword);
  }
  {
    RawDb raw(path);
    EXPECT_EQ(raw.scalar("SELECT count(*) FROM pragma_table_info('users') WHERE name = 'cameras'"), 0);
  }
  IncidentStore store(path);
  EXPECT_EQ(store.schemaVersion(), IncidentStore::kSchemaVersion);
  Actor root = store.login("root", kPassword);  // the v1 user survived; v2 reads cameras
  EXPECT_EQ(root.role(), Role::Admin);
  RawDb raw(path);
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM schema_version"), IncidentStore::kSchemaVersion);
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM sqlite_master WHERE name = 'incidents_camera_time'"), 1);
}

TEST(IncidentStore, RefusesNewerSchemaAndForeignFilesWithoutChangingThem) {
  TempDir dir;
  const std::string path = dir.file("log.db");
  { Station s(path); }
  {
    RawDb raw(path);
    ASSERT_EQ(raw.exec("INSERT INTO schema_version VALUES (99, 'future')"), SQLITE_OK);
    raw.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const std::string before = vigil::test::readFileBytes(path);
  try {
    IncidentStore store(path);
    FAIL() << "a schema from the future was accepted";
  } catch (const SchemaError& e) {
    EXPECT_NE(std::string(e.what()).find("99"), std::string::npos) << e.what();
  }
  EXPECT_EQ(vigil::test::readFileBytes(path), before);

  const std::string text = dir.file("notes.txt");
  vigil::test::writeFileBytes(text, "this is not a database, it is a text file of some length...\n");
  EXPECT_THROW(IncidentStore{text}, SchemaError);
  EXPECT_EQ(vigil::test::readFileBytes(text), "this is not a database, it is a text file of some length...\n");
  EXPECT_THROW(verifyFile(text), SchemaError);
}

TEST(IncidentStore, EvidenceRoundTripsExactlyWithHashes) {
  TempDir dir;
  Station s(dir.file("log.db"));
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

TEST(IncidentStore, RolesAreEnforcedInTheStore) {
  TempDir dir;
  Station s(dir.file("log.db"));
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
  Station t(other.file("other.db"));
  EXPECT_THROW(s.store.insert(t.as("op"), makeIncident(2)), PermissionError);
  // Role changes are audited.
  bool seen = false;
  for (const AuditRow& r : s.store.audit(root)) seen = seen || (r.action == "role change" && r.actor == "root");
  EXPECT_TRUE(seen);
}

TEST(IncidentStore, CameraRestrictedUsersSeeOnlyTheirCameras) {
  TempDir dir;
  Station s(dir.file("log.db"));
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

TEST(IncidentStore, LocksOutAfterFiveFailuresUntilAdminResets) {
  TempDir dir;
  Station s(dir.file("log.db"));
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

TEST(IncidentStore, PasswordPolicyAndLoginsAuditedWithTheWorkstation) {
  TempDir dir;
  StoreOptions o;
  o.workstation = "control-room-3";
  Station s(dir.file("log.db"), o);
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
  Station t(other.file("log.db"));
  EXPECT_THROW(t.store.login("nobody", kPassword), AuthError);
  const std::string expected = "unknown user at workstation " + t.store.workstationName();
  EXPECT_NE(t.store.workstationName(), "");
  bool found = false;
  for (const AuditRow& r : t.store.audit(t.as("root"))) found = found || (r.action == "failed login" && r.detail == expected);
  EXPECT_TRUE(found) << expected;
}

TEST(IncidentStore, HostileStringsAreStoredVerbatim) {
  TempDir dir;
  Station s(dir.file("log.db"));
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

TEST(IncidentStore, AuditTrailIsAppendOnly) {
  TempDir dir;
  const std::string path = dir.file("log.db");
  Station s(path);
  s.store.insert(s.as("op"), makeIncident(1));
  RawDb raw(path);
  const long long rows = raw.scalar("SELECT count(*) FROM audit");
  EXPECT_EQ(raw.exec("UPDATE audit SET detail = 'nothing happened' WHERE seq = 1"), SQLITE_CONSTRAINT);
  EXPECT_NE(raw.errmsg().find("append-only"), std::string::npos) << raw.errmsg();
  EXPECT_EQ(raw.exec("DELETE FROM audit WHERE seq = 2"), SQLITE_CONSTRAINT);
  EXPECT_EQ(raw.exec("DELETE FROM audit"), SQLITE_CONSTRAINT);
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM audit"), rows);
  // Every row links to the previous one.
  const auto trail = s.store.audit(s.as("root"));
  for (size_t k = 1; k < trail.size(); ++k) EXPECT_EQ(trail[k].prevSha256, trail[k - 1].sha256);
  EXPECT_EQ(trail.front().prevSha256, std::string(64, '0'));
}

TEST(IncidentStore, HashChainAndRecordHashesDetectTampering) {
  TempDir dir;
  const std::string path = dir.file("log.db");
  Station s(path);
  Actor op = s.as("op");
  for (int k = 0; k < 3; ++k) s.store.insert(op, makeIncident(k));
  ASSERT_TRUE(s.store.verify().ok()) << s.store.verify().problems.front();
  RawDb raw(path);
  // Someone with file access drops the triggers and rewrites history.
  ASSERT_EQ(raw.exec("DROP TRIGGER audit_no_update; DROP TRIGGER audit_no_delete"), SQLITE_OK);
  ASSERT_EQ(raw.exec("UPDATE audit SET actor = 'someone else' WHERE seq = 4"), SQLITE_OK);
  VerifyReport r = s.store.verify();
  EXPECT_TRUE(anyProblemContains(r, "audit row 4: content")) << (r.ok() ? "" : r.problems.front());
  // Deleting a row breaks the chain.
  ASSERT_EQ(raw.exec("DELETE FROM audit WHERE seq = 6"), SQLITE_OK);
  r = s.store.verify();
  EXPECT_TRUE(anyProblemContains(r, "missing"));
  EXPECT_TRUE(anyProblemContains(r, "audit row 7: prev_sha256"));
  // A changed note: the record no longer matches its hash.
  ASSERT_EQ(raw.exec("UPDATE incidents SET notes = 'nothing to see' WHERE id = 2"), SQLITE_OK);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident 2: record does not match"));
  // The record hash recomputed to match: the audit trail still remembers the original.
  ASSERT_EQ(raw.exec("UPDATE incidents SET verdict = 'umbrella', record_sha256 = 'f' WHERE id = 3"), SQLITE_OK);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident 3: record sha256 differs"));
  // A swapped blob.
  ASSERT_EQ(raw.exec("UPDATE evidence SET data = X'00' WHERE incident_id = 1 AND name = 'light1'"), SQLITE_OK);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident 1: evidence light1 does not match"));
}

TEST(IncidentStore, AnalysisIsStoredAndCoveredByTheRecordHash) {
  TempDir dir;
  const std::string path = dir.file("log.db");
  Station s(path);
  Actor op = s.as("op");
  const std::int64_t with = s.store.insert(op, makeIncident(1));
  const std::int64_t without = s.store.insert(op, makeIncident(3));
  EXPECT_EQ(s.store.get(op, with).analysisJson, makeIncident(1).analysisJson);
  EXPECT_EQ(s.store.get(op, without).analysisJson, "");
  ASSERT_TRUE(s.store.verify().ok()) << s.store.verify().problems.front();
  RawDb raw(path);
  ASSERT_EQ(raw.exec("UPDATE incidents SET analysis = '{}' WHERE id = " + std::to_string(with)), SQLITE_OK);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident " + std::to_string(with) + ": record does not match"));
  // An analysis slipped into a record that had none is caught too.
  ASSERT_EQ(raw.exec("UPDATE incidents SET analysis = '{\"object_class\":\"umbrella\"}' WHERE id = " +
                     std::to_string(without)),
            SQLITE_OK);
  EXPECT_TRUE(anyProblemContains(s.store.verify(), "incident " + std::to_string(without) + ": record does not match"));
}

TEST(IncidentStore, FullDiskIsAClearErrorAndNothingCommittedIsLost) {
  TempDir dir;
  const std::string path = dir.file("log.db");
  Station s(path);
  Actor op = s.as("op");
  const auto first = s.store.insert(op, makeIncident(1, 64, 48));
  RawDb raw(path);
  const long long pages = raw.scalar("SELECT page_count FROM pragma_page_count");
  s.store.setMaxPageCount(pages + 4);  // room for a few pages only
  try {
    s.store.insert(op, makeIncident(2, 640, 480));
    FAIL() << "a 640x480 incident fitted in 4 pages";
  } catch (const StoreFullError& e) {
    EXPECT_NE(std::string(e.what()).find("full"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.store.list(op, {}).total, 1);
  EXPECT_EQ(s.store.get(op, first, false).summary.id, first);
  s.store.setMaxPageCount(1 << 30);  // space is back
  const auto next = s.store.insert(op, makeIncident(3, 640, 480));
  EXPECT_GT(next, first);
  EXPECT_EQ(s.store.list(op, {}).total, 2);
  EXPECT_TRUE(s.store.verify().ok());
}

TEST(IncidentStore, LockedDatabaseIsAClearErrorAndWorksOnceReleased) {
  TempDir dir;
  const std::string path = dir.file("log.db");
  StoreOptions quick;
  quick.busyTimeoutMs = 100;
  Station s(path, quick);
  Actor op = s.as("op");
  s.store.insert(op, makeIncident(1));
  RawDb other(path);  // a second process's connection
  ASSERT_EQ(other.exec("BEGIN EXCLUSIVE"), SQLITE_OK);
  EXPECT_THROW(s.store.insert(op, makeIncident(2)), StoreBusyError);
  ASSERT_EQ(other.exec("ROLLBACK"), SQLITE_OK);
  EXPECT_NO_THROW(s.store.insert(op, makeIncident(3)));
  EXPECT_EQ(s.store.list(op, {}).total, 2);
  EXPECT_TRUE(s.store.verify().ok());
}

TEST(IncidentStore, ListFiltersPagesAndCountsEveryMatch) {
  TempDir dir;
  std::string clock = "2026-01-01T00:00:00.000Z";
  StoreOptions o;
  o.clock = [&clock] { return clock; };
  Station s(dir.file("log.db"), o);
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

TEST(IncidentStore, ListSortsByAnyColumnBothWays) {
  TempDir dir;
  Station s(dir.file("log.db"));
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

TEST(IncidentStore, PurgeKeepsHeldIncidentsAuditsAndReclaimsSpace) {
  TempDir dir;
  const std::string path = dir.file("log.db");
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
  EXPECT_LT(r.bytesAfter, r.bytesBefore);
  const IncidentPage page = s.store.list(op, {});
  ASSERT_EQ(page.total, 2);
  EXPECT_EQ(page.incidents[0].id, recent);
  EXPECT_EQ(page.incidents[1].id, old[2]);
  EXPECT_TRUE(page.incidents[1].hold);
  const auto trail = s.store.audit(sup);
  EXPECT_EQ(trail.back().action, "purge");
  EXPECT_NE(trail.back().detail.find("5 purged"), std::string::npos) << trail.back().detail;
  EXPECT_TRUE(s.store.verify().ok()) << s.store.verify().problems.front();
  RawDb raw(path);
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM evidence"), 2 * 6);  // cascaded
}

TEST(IncidentStore, CamerasAndReportsFollowTheRoles) {
  TempDir dir;
  Station s(dir.file("log.db"));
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

TEST(IncidentStore, StationChangesAndCameraEventsJoinTheAuditChain) {
  TempDir dir;
  Station s(dir.file("log.db"));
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
