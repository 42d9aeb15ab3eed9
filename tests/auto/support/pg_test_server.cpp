#include "pg_test_server.h"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#ifndef VIGIL_PG_TEST_SERVER
#error "VIGIL_PG_TEST_SERVER (the path of tests/pg/pg_test_server.sh) must be defined"
#endif

namespace vigil::test {

namespace {

std::string run(const std::string& command, int* status) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + command);
  std::array<char, 4096> buffer{};
  size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), p)) > 0) out.append(buffer.data(), n);
  const int rc = ::pclose(p);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
  return out;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

PgTestServer& PgTestServer::instance() {
  static PgTestServer server;
  return server;
}

PgTestServer::PgTestServer() {
  // Directly in /tmp: every folder on the way must be open to the server's unprivileged user.
  std::string pattern = "/tmp/vigil-pg-XXXXXX";
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  dir_ = pattern;
  ::chmod(dir_.c_str(), 0755);
  int status = 0;
  // The script's folder is this one: its stop (or its watchdog, after a kill) removes it all.
  const std::string out = run(std::string("bash ") + VIGIL_PG_TEST_SERVER + " start " + quoted(dir_) + " " +
                                  std::to_string(::getpid()) + " 2>&1",
                              &status);
  if (status != 0) {
    stop();
    throw std::runtime_error("the PostgreSQL test server did not start: " + out);
  }
  port_ = std::atoi(out.c_str());
  std::ifstream pw(dir_ + "/password");
  std::getline(pw, password_);
}

PgTestServer::~PgTestServer() { stop(); }

void PgTestServer::stop() {
  if (dir_.empty()) return;
  int status = 0;
  run(std::string("bash ") + VIGIL_PG_TEST_SERVER + " stop " + quoted(dir_) + " 2>&1", &status);
  dir_.clear();
}

std::string PgTestServer::uri(const std::string& db) const { return uriAs(db, "vigiltest", password_); }

std::string PgTestServer::uriAs(const std::string& db, const std::string& user, const std::string& password) const {
  return "postgresql://" + user + ":" + password + "@127.0.0.1:" + std::to_string(port_) + "/" + db;
}

std::string PgTestServer::createDatabase() {
  const std::string name = "vigil_t" + std::to_string(::getpid()) + "_" + std::to_string(++databases_);
  if (psql("postgres", "CREATE DATABASE " + name) != 0) throw std::runtime_error("cannot create database " + name);
  return uri(name);
}

int PgTestServer::psql(const std::string& db, const std::string& sql, std::string* output) const {
  int status = 0;
  const std::string out = run("psql -X -q -A -t -v ON_ERROR_STOP=1 " + quoted(uri(db)) + " -c " + quoted(sql) + " 2>&1",
                              &status);
  if (output) *output = out;
  return status;
}

}  // namespace vigil::test
