#include "incident_fixture.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace vigil::test {

incidents::NewIncident makeIncident(int seed, int w, int h, const std::string& camera) {
  incidents::NewIncident n;
  n.camera = camera;
  n.roi = cv::Rect(seed % 10, 2, w / 2, h / 2);
  cv::RNG rng(static_cast<std::uint64_t>(seed) + 1);
  for (const char* name : {"ambient", "light1", "light2"}) {
    cv::Mat frame(h, w, CV_8UC3);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    n.images.push_back({name, frame});
  }
  for (const char* name : {"nx", "nz"}) {
    cv::Mat map(h, w, CV_32F);
    rng.fill(map, cv::RNG::UNIFORM, -1.0, 1.0);
    n.images.push_back({name, map});
  }
  cv::Mat mask(h, w, CV_8U, cv::Scalar(255));
  n.images.push_back({"mask", mask});
  n.verdict = seed % 2 ? "knife" : "umbrella";
  n.shape = seed % 2 ? "cuboid" : "half-cylinder";
  n.confidence = 0.5 + 0.01 * (seed % 50);
  n.distancesJson = R"({"cuboid":0.1,"half-cylinder":0.3,"prism":0.4})";
  n.reason = "test";
  n.notes = "note " + std::to_string(seed);
  n.tags = "test,seed" + std::to_string(seed);
  // Every third incident without an analysis, as recorded before schema 3.
  if (seed % 3 != 0) n.analysisJson = R"({"reason_code":"decided","object_class":"knife"})";
  return n;
}

RawDb::RawDb(const std::string& path) {
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK)
    throw std::runtime_error("cannot open " + path);
  sqlite3_busy_timeout(db, 2000);
}

RawDb::~RawDb() { sqlite3_close(db); }

int RawDb::exec(const std::string& sql) { return sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr); }

long long RawDb::scalar(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK)
    throw std::runtime_error(sqlite3_errmsg(db));
  long long value = -1;
  if (sqlite3_step(stmt) == SQLITE_ROW) value = sqlite3_column_int64(stmt, 0);
  sqlite3_finalize(stmt);
  return value;
}

std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace vigil::test

// ---- both backends

#include <libpq-fe.h>

#include "pg_test_server.h"
#include "temp_dir.h"

namespace vigil::test {

std::string backendName(Backend backend) { return backend == Backend::Sqlite ? "sqlite" : "postgresql"; }

std::string newLog(Backend backend, const TempDir& dir, const std::string& file) {
  if (backend == Backend::Sqlite) return dir.file(file);
  return PgTestServer::instance().createDatabase();
}

RawLog::RawLog(Backend backend, const std::string& location) : backend_(backend) {
  if (backend == Backend::Sqlite) {
    sqlite_ = std::make_unique<RawDb>(location);
    return;
  }
  PGconn* c = PQconnectdb(location.c_str());
  if (PQstatus(c) != CONNECTION_OK) {
    const std::string m = PQerrorMessage(c);
    PQfinish(c);
    throw std::runtime_error("cannot connect: " + m);
  }
  PQsetNoticeProcessor(c, [](void*, const char*) {}, nullptr);
  pg_ = c;
}

RawLog::~RawLog() {
  if (pg_) PQfinish(static_cast<PGconn*>(pg_));
}

RawLog::Result RawLog::exec(const std::string& sql) {
  if (sqlite_) {
    const int rc = sqlite_->exec(sql);
    error_ = sqlite_->errmsg();
    return rc == SQLITE_OK ? Ok : (rc & 0xff) == SQLITE_CONSTRAINT ? Refused : Failed;
  }
  PGresult* r = PQexec(static_cast<PGconn*>(pg_), sql.c_str());
  const ExecStatusType st = PQresultStatus(r);
  Result result = Ok;
  error_.clear();
  if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) {
    error_ = PQresultErrorMessage(r);
    const char* s = PQresultErrorField(r, PG_DIAG_SQLSTATE);
    const std::string state = s ? s : "";
    result = state == "P0001" || state == "42501" || state.rfind("23", 0) == 0 ? Refused : Failed;
  }
  PQclear(r);
  return result;
}

long long RawLog::scalar(const std::string& sql) {
  if (sqlite_) return sqlite_->scalar(sql);
  PGresult* r = PQexec(static_cast<PGconn*>(pg_), sql.c_str());
  long long value = -1;
  if (PQresultStatus(r) == PGRES_TUPLES_OK && PQntuples(r) > 0 && !PQgetisnull(r, 0, 0)) {
    const std::string v = PQgetvalue(r, 0, 0);
    value = v == "t" ? 1 : v == "f" ? 0 : std::atoll(v.c_str());
  } else if (PQresultStatus(r) != PGRES_TUPLES_OK) {
    const std::string m = PQresultErrorMessage(r);
    PQclear(r);
    throw std::runtime_error(m);
  }
  PQclear(r);
  return value;
}

}  // namespace vigil::test
