// The incident store on a PostgreSQL server, beyond what both backends share
// (tst_incident_store.cpp): another program's database, a statement timeout, the roles the
// server enforces on a workstation's connection, and one audit chain under concurrent writers.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "incident_fixture.h"
#include "pg_test_server.h"
#include "temp_dir.h"
#include "vigil/incidents/incident_store.h"

using namespace vigil::incidents;
using vigil::test::Backend;
using vigil::test::kPassword;
using vigil::test::makeIncident;
using vigil::test::PgTestServer;
using vigil::test::RawLog;
using vigil::test::TempDir;

namespace {

std::string newServerLog() { return PgTestServer::instance().createDatabase(); }

std::string dbName(const std::string& uri) { return uri.substr(uri.rfind('/') + 1); }

// A log with admin "root", supervisor "sup" and operator "op".
void addStaff(IncidentStore& store) {
  const Actor root = store.bootstrapUser("root", Role::Admin, kPassword);
  store.addUser(root, "sup", Role::Supervisor, kPassword);
  store.addUser(root, "op", Role::Operator, kPassword);
}

}  // namespace

TEST(ServerStore, AnotherProgramsDatabaseIsRefusedAndLeftAsItWas) {
  const std::string foreign = newServerLog();
  {
    RawLog other(Backend::Postgres, foreign);
    ASSERT_EQ(other.exec("CREATE TABLE orders (id integer)"), RawLog::Ok);
  }
  try {
    IncidentStore store(foreign);
    FAIL() << "another program's database was taken";
  } catch (const SchemaError& e) {
    EXPECT_NE(std::string(e.what()).find("not a Vigil incident log"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find(PgTestServer::instance().password()), std::string::npos);
  }
  EXPECT_THROW(verifyFile(foreign), SchemaError);
  RawLog other(Backend::Postgres, foreign);
  EXPECT_EQ(other.scalar("SELECT count(*) FROM pg_tables WHERE schemaname = 'public'"), 1);
}

TEST(ServerStore, AStatementTimeoutIsAClearErrorAndLosesNothing) {
  const std::string log = newServerLog();
  StoreOptions quick;
  quick.statementTimeoutMs = 300;
  IncidentStore store(log, quick);
  addStaff(store);
  const Actor op = store.login("op", kPassword);
  const auto first = store.insert(op, makeIncident(1));
  RawLog raw(Backend::Postgres, log);
  ASSERT_EQ(raw.exec("CREATE FUNCTION slow() RETURNS trigger LANGUAGE plpgsql AS $$ BEGIN PERFORM pg_sleep(2); "
                     "RETURN NEW; END $$; CREATE TRIGGER slow BEFORE INSERT ON incidents FOR EACH ROW EXECUTE FUNCTION slow()"),
            RawLog::Ok);
  try {
    store.insert(op, makeIncident(2));
    FAIL() << "a 2 s statement outlived a 300 ms timeout";
  } catch (const StoreBusyError& e) {
    EXPECT_NE(std::string(e.what()).find("did not answer in time"), std::string::npos) << e.what();
  }
  ASSERT_EQ(raw.exec("DROP TRIGGER slow ON incidents"), RawLog::Ok);
  EXPECT_EQ(store.list(op, {}).total, 1);
  EXPECT_GT(store.insert(op, makeIncident(3)), first);
  EXPECT_TRUE(store.verify().ok());
}

TEST(ServerStore, AWorkstationsDatabaseRoleInsertsAndReadsButTheServerRefusesTheRest) {
  const std::string log = newServerLog();
  {
    IncidentStore owner(log);
    addStaff(owner);
  }
  ASSERT_EQ(PgTestServer::instance().psql(dbName(log), "CREATE ROLE ws_store LOGIN PASSWORD 'ws secret 1' "
                                                       "IN ROLE vigil_workstation"),
            0);
  IncidentStore ws(PgTestServer::instance().uriAs(dbName(log), "ws_store", "ws secret 1"));
  const Actor op = ws.login("op", kPassword);
  const auto id = ws.insert(op, makeIncident(1));
  ws.addNote(op, id, "a note from the workstation");
  EXPECT_NE(ws.get(op, id, false).notes.find("a note from the workstation"), std::string::npos);
  for (int k = 0; k < 2; ++k) EXPECT_THROW(ws.login("op", "wrong password"), AuthError);  // counted through the function
  // A supervisor logged in at a workstation: Vigil allows, the server does not.
  const Actor sup = ws.login("sup", kPassword);
  EXPECT_THROW(ws.setReview(sup, id, ReviewState::Reviewed), PermissionError);
  EXPECT_THROW(ws.purge(sup, 0), PermissionError);
  EXPECT_THROW(ws.addUser(ws.login("root", kPassword), "mallory", Role::Admin, kPassword), PermissionError);
  EXPECT_EQ(ws.get(sup, id, false).summary.review, ReviewState::New);
  EXPECT_TRUE(ws.verify().ok()) << ws.verify().problems.front();
}

TEST(ServerStore, ConcurrentWritersKeepOneAuditChain) {
  const std::string log = newServerLog();
  {
    IncidentStore owner(log);
    addStaff(owner);
  }
  constexpr int kWriters = 4, kEach = 6;
  std::vector<std::thread> writers;
  std::vector<std::string> errors(kWriters);
  for (int w = 0; w < kWriters; ++w)
    writers.emplace_back([&, w] {
      try {
        IncidentStore store(log);
        const Actor op = store.login("op", kPassword);
        for (int k = 0; k < kEach; ++k) store.insert(op, makeIncident(w * 100 + k, 32, 24));
      } catch (const std::exception& e) {
        errors[static_cast<size_t>(w)] = e.what();
      }
    });
  for (auto& t : writers) t.join();
  for (const auto& e : errors) EXPECT_EQ(e, "");
  IncidentStore store(log);
  const auto trail = store.audit(store.login("root", kPassword));
  for (size_t k = 1; k < trail.size(); ++k) {
    EXPECT_EQ(trail[k].seq, trail[k - 1].seq + 1);
    EXPECT_EQ(trail[k].prevSha256, trail[k - 1].sha256);
  }
  EXPECT_EQ(store.list(store.login("op", kPassword), {}).total, kWriters * kEach);
  const VerifyReport r = store.verify();
  EXPECT_TRUE(r.ok()) << r.problems.front();
}
