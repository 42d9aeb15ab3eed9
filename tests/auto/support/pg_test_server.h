#pragma once
// The test suites' PostgreSQL server (tests/pg/pg_test_server.sh): started on first use in a
// fresh folder as an unprivileged user, on a free port of 127.0.0.1, and stopped when the
// test program ends (normally, on a failed assertion, or killed: a watchdog stops it).

#include <string>

namespace vigil::test {

class PgTestServer {
 public:
  // The one server of this test program (started on first call; throws when it cannot).
  static PgTestServer& instance();
  ~PgTestServer();
  PgTestServer(const PgTestServer&) = delete;
  PgTestServer& operator=(const PgTestServer&) = delete;

  int port() const { return port_; }
  const std::string& dir() const { return dir_; }
  const std::string& password() const { return password_; }
  // URI of database `db` as the cluster's owner (vigiltest).
  std::string uri(const std::string& db) const;
  // URI of database `db` as role `user` with `password`.
  std::string uriAs(const std::string& db, const std::string& user, const std::string& password) const;
  // A new, empty database; returns its URI as the owner.
  std::string createDatabase();
  // SQL as the owner on database `db` (psql -v ON_ERROR_STOP=1); returns psql's exit status.
  int psql(const std::string& db, const std::string& sql, std::string* output = nullptr) const;
  void stop();

 private:
  PgTestServer();
  std::string dir_, password_;
  int port_ = 0;
  int databases_ = 0;
};

}  // namespace vigil::test
