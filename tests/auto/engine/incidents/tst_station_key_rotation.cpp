// The station key's rotation (issue 19): the old key's public half is kept in the retired
// list (mode 600) before the new key replaces it; identify() names current, retired and
// foreign keys; an export signed before the rotation still verifies; only a supervisor may
// rotate, audited with both fingerprints; a malformed retired list is refused, not ignored.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "temp_dir.h"
#include "incident_fixture.h"
#include "vigil/core/error.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/incidents/station_key.h"
#include "vigil/incidents/store_errors.h"

namespace {

using namespace vigil::incidents;
using vigil::test::TempDir;
namespace fs = std::filesystem;

constexpr fs::perms kOwnerOnly = fs::perms::owner_read | fs::perms::owner_write;

NewIncident small() {
  NewIncident n;
  n.camera = "cam-1";
  n.verdict = "knife";
  n.images.push_back({"ambient", cv::Mat(12, 16, CV_8UC3, cv::Scalar(90, 90, 90))});
  return n;
}

TEST(StationKeyRotation, TheOldKeyIsRetiredAndStillNamed) {
  TempDir t;
  const std::string path = t.file("station.key");
  EXPECT_THROW(StationKey::rotate(path, "sup", "2026-12-20T08:00:00.000Z"), vigil::InputError);
  EXPECT_FALSE(StationKey::loadExisting(path).has_value());
  const StationKey first = StationKey::loadOrCreate(path);
  EXPECT_EQ(StationKey::identify(path, first.fingerprint()).standing, KeyStanding::Current);
  RetiredStationKey retired;
  const StationKey second = StationKey::rotate(path, "sup", "2026-12-20T08:00:00.000Z", &retired);
  EXPECT_NE(second.fingerprint(), first.fingerprint());
  EXPECT_EQ(retired.fingerprint, first.fingerprint());
  EXPECT_EQ(StationKey::loadExisting(path)->fingerprint(), second.fingerprint());
  EXPECT_EQ(fs::status(path).permissions(), kOwnerOnly);
  EXPECT_EQ(fs::status(StationKey::retiredPath(path)).permissions(), kOwnerOnly);
  const KeyIdentity old = StationKey::identify(path, first.fingerprint());
  EXPECT_EQ(old.standing, KeyStanding::Retired);
  EXPECT_EQ(old.retiredUtc, "2026-12-20T08:00:00.000Z");
  EXPECT_EQ(old.retiredBy, "sup");
  EXPECT_EQ(StationKey::identify(path, second.fingerprint()).standing, KeyStanding::Current);
  EXPECT_EQ(StationKey::identify(path, StationKey::loadOrCreate(t.file("other.key")).fingerprint()).standing,
            KeyStanding::Unknown);
  StationKey::rotate(path, "<b>boss</b>", "2026-12-21T08:00:00.000Z");
  const std::vector<RetiredStationKey> list = StationKey::retiredKeys(path);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].fingerprint, first.fingerprint());
  EXPECT_EQ(list[1].fingerprint, second.fingerprint());
  EXPECT_EQ(list[1].retiredBy, "<b>boss</b>");
  // The public half is kept, nothing of the secret one.
  const std::string text = vigil::test::readFileBytes(StationKey::retiredPath(path));
  EXPECT_EQ(text.find("secret"), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

TEST(StationKeyRotation, AMalformedRetiredListIsRefused) {
  TempDir t;
  const std::string path = t.file("station.key");
  const StationKey key = StationKey::loadOrCreate(path);
  vigil::test::writeFileBytes(StationKey::retiredPath(path), "{\"fingerprint\": \"short\"}\n");
  EXPECT_THROW(StationKey::retiredKeys(path), vigil::InputError);
  EXPECT_THROW(StationKey::identify(path, std::string(64, 'a')), vigil::InputError);
  // The current key is still named (it is read first); a rotation never appends to a list it cannot read.
  EXPECT_EQ(StationKey::identify(path, key.fingerprint()).standing, KeyStanding::Current);
  EXPECT_THROW(StationKey::rotate(path, "sup", "2026-12-20T08:00:00.000Z"), vigil::InputError);
  EXPECT_EQ(StationKey::loadExisting(path)->fingerprint(), key.fingerprint());
}

TEST(StationKeyRotation, ASupervisorRotatesAuditedAndOldExportsStillVerify) {
  TempDir t;
  IncidentStore store(t.file("log.db"));
  const Actor admin = store.bootstrapUser("root", Role::Admin, "admin password 1");
  store.addUser(admin, "sup", Role::Supervisor, "super password 1");
  store.addUser(admin, "op", Role::Operator, "operator password 1");
  store.addUser(admin, "tech", Role::Technician, "technician password 1");
  const Actor sup = store.login("sup", "super password 1");
  const Actor op = store.login("op", "operator password 1");
  const Actor tech = store.login("tech", "technician password 1");
  const std::int64_t id = store.insert(op, small());
  const std::string keyPath = StationKey::pathForDatabase(t.file("log.db"));
  const StationKey before = StationKey::loadOrCreate(keyPath);
  store.exportIncident(sup, id, t.file("before.sqlite"), before);

  EXPECT_THROW(store.rotateStationKey(op, keyPath), PermissionError);
  EXPECT_THROW(store.rotateStationKey(tech, keyPath), PermissionError);
  EXPECT_EQ(StationKey::loadExisting(keyPath)->fingerprint(), before.fingerprint());
  EXPECT_FALSE(fs::exists(StationKey::retiredPath(keyPath)));

  const KeyRotation r = store.rotateStationKey(sup, keyPath);
  EXPECT_EQ(r.retiredFingerprint, before.fingerprint());
  EXPECT_EQ(r.newFingerprint, StationKey::loadExisting(keyPath)->fingerprint());
  int rotations = 0;
  for (const AuditRow& row : store.audit(sup))
    if (row.action == "station key rotated") {
      ++rotations;
      EXPECT_EQ(row.actor, "sup");
      EXPECT_NE(row.detail.find("retired " + r.retiredFingerprint + "; new " + r.newFingerprint), std::string::npos);
    }
  EXPECT_EQ(rotations, 1);
  EXPECT_TRUE(store.verify().ok());

  const VerifyReport old = verifyFile(t.file("before.sqlite"));
  EXPECT_TRUE(old.ok());
  EXPECT_EQ(old.stationKeyFingerprint, before.fingerprint());
  EXPECT_FALSE(old.exportedUtc.empty());
  EXPECT_LT(old.exportedUtc, r.retiredUtc);
  EXPECT_EQ(StationKey::identify(keyPath, old.stationKeyFingerprint).standing, KeyStanding::Retired);
  store.exportIncident(sup, id, t.file("after.sqlite"), StationKey::loadOrCreate(keyPath));
  EXPECT_EQ(StationKey::identify(keyPath, verifyFile(t.file("after.sqlite")).stationKeyFingerprint).standing,
            KeyStanding::Current);
}

}  // namespace
