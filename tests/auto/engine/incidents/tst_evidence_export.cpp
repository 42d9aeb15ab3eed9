// Evidence export and verification: a signed standalone file, every field checked, 100
// random byte flips in its data, blobs, audit rows and manifest all detected.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>
#include <iostream>
#include <random>

#include "incident_fixture.h"
#include "temp_dir.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/incidents/station_key.h"

using namespace vigil::incidents;
using vigil::test::kPassword;
using vigil::test::makeIncident;
using vigil::test::Backend;
using vigil::test::RawDb;
using vigil::test::TempDir;

namespace {

// A station key beside a log file; for a log on a server, in the test folder.
std::string keyPathFor(const std::string& db, const TempDir& dir) {
  return db.rfind("postgresql://", 0) == 0 ? dir.file("station.key") : StationKey::pathForDatabase(db);
}

struct Exported {
  TempDir dir;
  std::string db;
  std::string file = dir.file("evidence-1.sqlite");
  std::int64_t id = 0;
  std::string fingerprint;
  explicit Exported(Backend backend = Backend::Sqlite) : db(vigil::test::newLog(backend, dir)) {
    IncidentStore store(db);
    Actor root = store.bootstrapUser("root", Role::Admin, kPassword);
    store.addUser(root, "sup", Role::Supervisor, kPassword);
    store.addUser(root, "op", Role::Operator, kPassword);
    Actor op = store.login("op", kPassword);
    store.insert(op, makeIncident(1));
    id = store.insert(op, makeIncident(2));
    store.insert(op, makeIncident(3));
    store.addNote(op, id, "seen on platform 2");
    Actor sup = store.login("sup", kPassword);
    store.setReview(sup, id, ReviewState::Escalated);
    const StationKey key = StationKey::loadOrCreate(keyPathFor(db, dir));
    fingerprint = key.fingerprint();
    EXPECT_THROW(store.exportIncident(op, id, file, key), PermissionError);
    store.exportIncident(sup, id, file, key);
  }
};

// True when verifyFile reports a problem or refuses the file.
bool detected(const std::string& path, std::string* message = nullptr) {
  try {
    const VerifyReport r = verifyFile(path);
    if (!r.ok() && message) *message = r.problems.front();
    return !r.ok();
  } catch (const vigil::InputError& e) {
    if (message) *message = e.what();
    return true;
  }
}

// The export from either backend: the same standalone signed SQLite evidence file.
class ExportFrom : public ::testing::TestWithParam<Backend> {};

}  // namespace

TEST_P(ExportFrom, ExportedFileVerifiesAndIsOwnerOnly) {
  Exported e(GetParam());
  struct stat st {};
  ASSERT_EQ(::stat(e.file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat(keyPathFor(e.db, e.dir).c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  const VerifyReport r = verifyFile(e.file);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.problems.front());
  EXPECT_EQ(r.kind, "evidence file");
  EXPECT_EQ(r.incidents, 1);
  EXPECT_EQ(r.blobs, 6);
  EXPECT_EQ(r.auditRows, 3);  // create, note, review
  EXPECT_EQ(r.stationKeyFingerprint, e.fingerprint);
  // The source database verifies too, and records the export.
  const VerifyReport db = verifyFile(e.db);
  EXPECT_EQ(db.kind, "incident database");
  EXPECT_TRUE(db.ok()) << (db.ok() ? "" : db.problems.front());
  IncidentStore store(e.db);
  const auto trail = store.audit(store.login("sup", kPassword), e.id);
  EXPECT_EQ(trail.back().action, "export");
  // Never overwritten.
  const StationKey key = StationKey::loadOrCreate(keyPathFor(e.db, e.dir));
  EXPECT_THROW(store.exportIncident(store.login("sup", kPassword), e.id, e.file, key), vigil::InputError);
  EXPECT_THROW(store.exportIncident(store.login("sup", kPassword), 999, e.dir.file("x.sqlite"), key),
               vigil::InputError);
}

TEST_P(ExportFrom, FilesExportedBeforeTheAnalysisColumnStillVerify) {
  TempDir dir;
  const std::string db = vigil::test::newLog(GetParam(), dir);
  const std::string file = dir.file("evidence.sqlite");
  IncidentStore store(db);
  Actor root = store.bootstrapUser("root", Role::Admin, kPassword);
  store.addUser(root, "sup", Role::Supervisor, kPassword);
  const std::int64_t id = store.insert(root, makeIncident(3));  // no analysis, as before schema 3
  const StationKey key = StationKey::loadOrCreate(keyPathFor(db, dir));
  store.exportIncident(store.login("sup", kPassword), id, file, key);
  {
    RawDb raw(file);
    ASSERT_EQ(raw.exec("ALTER TABLE incidents DROP COLUMN analysis"), SQLITE_OK);
  }
  // Any change breaks the file's own signature; every field, the record, the evidence and the
  // audit rows still verify against the manifest without the column.
  const VerifyReport r = verifyFile(file);
  ASSERT_EQ(r.problems.size(), 1u) << r.problems.back();
  EXPECT_NE(r.problems.front().find("its bytes differ"), std::string::npos) << r.problems.front();
  EXPECT_EQ(r.incidents, 1);
}

TEST(EvidenceExport, NamesTheFieldThatWasChanged) {
  Exported e;
  const std::string id = std::to_string(e.id);
  struct Case {
    const char* sql;
    std::string want;
  };
  const std::vector<Case> cases = {
      {"UPDATE incidents SET notes = notes || '!'", "incident " + id + ": field notes"},
      {"UPDATE incidents SET confidence = 0.99", "incident " + id + ": field confidence"},
      {"UPDATE evidence SET data = X'00' || data WHERE name = 'light2'", "incident " + id + ": evidence light2: field data"},
      {"UPDATE evidence SET width = 1 WHERE name = 'nx'", "incident " + id + ": evidence nx: field width"},
      {"DELETE FROM evidence WHERE name = 'mask'", "incident " + id + ": evidence mask is missing"},
      {"UPDATE audit SET actor = 'x' WHERE seq = (SELECT min(seq) FROM audit)", "content does not match the manifest"},
      {"UPDATE manifest SET value = replace(value, '\"exported_by\":\"sup\"', '\"exported_by\":\"root\"') WHERE key = 'manifest'",
       "manifest: the signature does not match"},
  };
  for (const Case& c : cases) {
    TempDir t;
    const std::string copy = t.file("copy.sqlite");
    vigil::test::writeFileBytes(copy, vigil::test::readFileBytes(e.file));
    {
      RawDb raw(copy);
      ASSERT_EQ(raw.exec(c.sql), SQLITE_OK) << c.sql;
    }
    const VerifyReport r = verifyFile(copy);
    bool named = false;
    for (const auto& p : r.problems) named = named || p.find(c.want) != std::string::npos;
    EXPECT_TRUE(named) << c.sql << " -> " << (r.ok() ? "no problem" : r.problems.front());
  }
}

TEST(EvidenceExport, HundredRandomFlipsInFieldsAreAllDetected) {
  Exported e;
  const std::string original = vigil::test::readFileBytes(e.file);
  std::mt19937 rng(20261213);
  // Every cell: (table, rowid, column).
  struct Cell {
    std::string table, column;
    long long rowid;
  };
  std::vector<Cell> cells;
  {
    RawDb raw(e.file);
    for (const char* table : {"incidents", "evidence", "audit", "manifest"}) {
      sqlite3_stmt* stmt = nullptr;
      sqlite3_prepare_v2(raw.db, (std::string("SELECT rowid, * FROM ") + table).c_str(), -1, &stmt, nullptr);
      while (sqlite3_step(stmt) == SQLITE_ROW)
        for (int c = 1; c < sqlite3_column_count(stmt); ++c)
          cells.push_back({table, sqlite3_column_name(stmt, c), sqlite3_column_int64(stmt, 0)});
      sqlite3_finalize(stmt);
    }
  }
  ASSERT_GT(cells.size(), 50u);
  int flips = 0, caught = 0, named = 0;
  while (flips < 100) {
    TempDir t;
    const std::string copy = t.file("copy.sqlite");
    vigil::test::writeFileBytes(copy, original);
    const Cell& cell = cells[rng() % cells.size()];
    {
      RawDb raw(copy);
      const std::string where = " FROM " + cell.table + " WHERE rowid = " + std::to_string(cell.rowid);
      sqlite3_stmt* stmt = nullptr;
      sqlite3_prepare_v2(raw.db, ("SELECT typeof(" + cell.column + "), " + cell.column + where).c_str(), -1, &stmt, nullptr);
      ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
      const std::string type = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
      const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt, 1));
      std::string bytes(p ? p : "", static_cast<size_t>(sqlite3_column_bytes(stmt, 1)));
      const long long integer = sqlite3_column_int64(stmt, 1);
      const double real = sqlite3_column_double(stmt, 1);
      sqlite3_finalize(stmt);
      if ((type == "text" || type == "blob") && bytes.empty()) continue;
      const unsigned char mask = static_cast<unsigned char>(1 + rng() % 255);
      sqlite3_stmt* up = nullptr;
      sqlite3_prepare_v2(raw.db, ("UPDATE " + cell.table + " SET " + cell.column + " = ?" +
                                  " WHERE rowid = " + std::to_string(cell.rowid)).c_str(), -1, &up, nullptr);
      if (type == "integer") {
        sqlite3_bind_int64(up, 1, integer ^ (static_cast<long long>(mask) << (8 * (rng() % 4))));
      } else if (type == "real") {
        unsigned char b[sizeof(double)];
        std::memcpy(b, &real, sizeof b);
        b[rng() % 6] ^= mask;  // mantissa bytes: stays a finite number
        double flipped;
        std::memcpy(&flipped, b, sizeof b);
        sqlite3_bind_double(up, 1, flipped);
      } else {
        bytes[rng() % bytes.size()] ^= static_cast<char>(mask);
        if (type == "blob")
          sqlite3_bind_blob(up, 1, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
        else
          sqlite3_bind_text(up, 1, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
      }
      const int rc = sqlite3_step(up);
      sqlite3_finalize(up);
      if (rc != SQLITE_DONE) continue;  // e.g. a duplicate key: not a flip that can be stored
    }
    ++flips;
    std::string message;
    if (detected(copy, &message)) {
      ++caught;
      const bool names = message.find("incident " + std::to_string(e.id)) != std::string::npos ||
                         message.find("manifest") != std::string::npos;
      named += names;
      EXPECT_TRUE(names) << cell.table << "." << cell.column << ": " << message;
    } else {
      ADD_FAILURE() << "undetected flip in " << cell.table << "." << cell.column << " rowid " << cell.rowid;
    }
  }
  std::cout << "field flips: " << caught << " of " << flips << " detected, " << named << " named" << std::endl;
  EXPECT_EQ(caught, 100);
}

TEST(EvidenceExport, HundredRandomRawByteFlipsAnywhereInTheFileAreAllDetected) {
  Exported e;
  const std::string original = vigil::test::readFileBytes(e.file);
  std::mt19937 rng(7);
  int caught = 0, outsideFields = 0;
  for (int k = 0; k < 100; ++k) {
    TempDir t;
    const std::string copy = t.file("copy.sqlite");
    std::string bytes = original;
    const size_t at = rng() % bytes.size();
    bytes[at] ^= static_cast<char>(1 + rng() % 255);
    vigil::test::writeFileBytes(copy, bytes);
    std::string message;
    if (detected(copy, &message)) {
      ++caught;
      outsideFields += message.rfind("file:", 0) == 0;  // only the whole-file signature saw it
    } else {
      ADD_FAILURE() << "undetected flip at byte " << at << " of " << bytes.size();
    }
  }
  std::cout << "raw byte flips: " << caught << " of 100 detected (" << outsideFields
            << " outside any field, caught by the whole-file signature)" << std::endl;
  EXPECT_EQ(caught, 100);
}

TEST(EvidenceExport, MissingOrForeignFileSignatureIsReported) {
  Exported e;
  const std::string bytes = vigil::test::readFileBytes(e.file);
  TempDir t;
  const std::string bare = t.file("bare.sqlite");
  const size_t magic = bytes.rfind("\nVIGIL-EVIDENCE-FILE-SIGNATURE/1\n");
  ASSERT_NE(magic, std::string::npos);
  vigil::test::writeFileBytes(bare, bytes.substr(0, magic));
  std::string message;
  EXPECT_TRUE(detected(bare, &message));
  EXPECT_NE(message.find("whole-file signature is missing"), std::string::npos) << message;
}

TEST(EvidenceExport, StationKeySignsAndRejectsOtherKeys) {
  TempDir t;
  const StationKey a = StationKey::loadOrCreate(t.file("a.key"));
  const StationKey again = StationKey::loadOrCreate(t.file("a.key"));
  const StationKey b = StationKey::loadOrCreate(t.file("b.key"));
  EXPECT_EQ(a.publicKey(), again.publicKey());
  EXPECT_NE(a.publicKey(), b.publicKey());
  const std::string sig = a.sign("manifest");
  EXPECT_TRUE(StationKey::verify(a.publicKey(), "manifest", sig));
  EXPECT_FALSE(StationKey::verify(b.publicKey(), "manifest", sig));
  EXPECT_FALSE(StationKey::verify(a.publicKey(), "manifesT", sig));
  vigil::test::writeFileBytes(t.file("short.key"), "too short");
  EXPECT_THROW(StationKey::loadOrCreate(t.file("short.key")), vigil::InputError);
}

TEST(EvidenceExport, TruncatedFilesAreRefused) {
  Exported e;
  const std::string bytes = vigil::test::readFileBytes(e.file);
  TempDir t;
  const size_t database = bytes.rfind("\nVIGIL-EVIDENCE-FILE-SIGNATURE/1\n");
  ASSERT_NE(database, std::string::npos);
  for (size_t size : {size_t{0}, size_t{50}, size_t{4096}, database / 2, database - 1}) {
    const std::string copy = t.file("cut" + std::to_string(size));
    vigil::test::writeFileBytes(copy, bytes.substr(0, size));
    EXPECT_THROW(verifyFile(copy), SchemaError) << size;
  }
  // Cut inside the file signature: the database reads, the signature does not.
  const std::string copy = t.file("cut-signature");
  vigil::test::writeFileBytes(copy, bytes.substr(0, bytes.size() - 1));
  std::string message;
  EXPECT_TRUE(detected(copy, &message));
  EXPECT_NE(message.find("whole-file signature is damaged"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Backends, ExportFrom, ::testing::Values(Backend::Sqlite, Backend::Postgres),
                         [](const ::testing::TestParamInfo<Backend>& p) { return vigil::test::backendName(p.param); });
