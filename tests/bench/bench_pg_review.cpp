// The review page on a log of 100,000 incidents (issue 15): a page of 100 with the review
// screen's filters, through IncidentStore::list (the count of all matches and the page), on
// PostgreSQL (a server of this program, tests/pg/pg_test_server.sh), against the same log on
// SQLite as the baseline. The label shows the server's plan for the page query (EXPLAIN): an
// index scan, never a sequential scan of the table.
//   build/release/tests/bench/vigil_bench_pg
#include <benchmark/benchmark.h>
#include <sqlite3.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "pg_test_server.h"
#include "temp_dir.h"
#include "vigil/incidents/incident_store.h"

namespace {

using namespace vigil::incidents;

const char* kPw = "benchmark password";
constexpr int kIncidents = 100000;

struct Logs {
  vigil::test::TempDir dir;
  std::string pg, sqlite;
  Logs() {
    pg = vigil::test::PgTestServer::instance().createDatabase();
    sqlite = dir.file("review.db");
    for (const std::string& where : {pg, sqlite}) {
      IncidentStore store(where);
      store.bootstrapUser("op", Role::Operator, kPw);
    }
    // The rows straight into the tables (list reads the incidents table only): 10 cameras,
    // 3 verdicts, every 5th reviewed, every 7th tagged, 26 s apart over 30 days.
    const std::string db = pg.substr(pg.rfind('/') + 1);
    const int rc = vigil::test::PgTestServer::instance().psql(db,
        "INSERT INTO incidents (time, operator, camera, roi_x, roi_y, roi_w, roi_h, verdict, shape, confidence, "
        "distances, reason, notes, tags, review, hold, clusters, vps, analysis, record_sha256) "
        "SELECT to_char(timestamp '2026-01-01' + k * interval '26 seconds', 'YYYY-MM-DD\"T\"HH24:MI:SS\".000Z\"'), "
        "'op'::bytea, convert_to('cam-' || (k % 10), 'UTF8'), 0, 0, 10, 10, "
        "convert_to(CASE k % 3 WHEN 0 THEN 'knife' WHEN 1 THEN 'umbrella' ELSE 'uncertain' END, 'UTF8'), "
        "''::bytea, 0.5, '{}'::bytea, ''::bytea, ''::bytea, "
        "convert_to(CASE WHEN k % 7 = 0 THEN 'bench,seen' ELSE 'seen' END, 'UTF8'), "
        "CASE WHEN k % 5 = 0 THEN 'reviewed' ELSE 'new' END, 0, '[]'::bytea, '[]'::bytea, ''::bytea, '' "
        "FROM generate_series(1, " + std::to_string(kIncidents) + ") AS k");
    // (psql -c runs several statements as one transaction, and VACUUM needs its own.)
    if (rc != 0 || vigil::test::PgTestServer::instance().psql(db, "VACUUM ANALYZE incidents") != 0) {
      std::fprintf(stderr, "cannot fill the PostgreSQL log\n");
      std::abort();
    }
    sqlite3* s = nullptr;
    sqlite3_open(sqlite.c_str(), &s);
    const std::string fill =
        "WITH RECURSIVE n(k) AS (SELECT 1 UNION ALL SELECT k + 1 FROM n WHERE k < " + std::to_string(kIncidents) +
        ") INSERT INTO incidents (time, operator, camera, roi_x, roi_y, roi_w, roi_h, verdict, shape, confidence, "
        "distances, reason, notes, tags, review, hold, clusters, vps, analysis, record_sha256) "
        "SELECT strftime('%Y-%m-%dT%H:%M:%S.000Z', 1767225600 + k * 26, 'unixepoch'), 'op', 'cam-' || (k % 10), "
        "0, 0, 10, 10, CASE k % 3 WHEN 0 THEN 'knife' WHEN 1 THEN 'umbrella' ELSE 'uncertain' END, '', 0.5, '{}', "
        "'', '', CASE WHEN k % 7 = 0 THEN 'bench,seen' ELSE 'seen' END, "
        "CASE WHEN k % 5 = 0 THEN 'reviewed' ELSE 'new' END, 0, '[]', '[]', '', '' FROM n; ANALYZE";
    if (sqlite3_exec(s, fill.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) {
      std::fprintf(stderr, "cannot fill the SQLite log: %s\n", sqlite3_errmsg(s));
      std::abort();
    }
    sqlite3_close(s);
  }
};

Logs& logs() {
  static Logs l;
  return l;
}

const char* kLabels[] = {"camera", "camera + since", "verdict", "review state", "all filters"};

IncidentFilter filterFor(int which) {
  IncidentFilter f;
  f.limit = 100;
  if (which == 0 || which == 1) f.camera = "cam-3";
  if (which == 4) f.camera = "cam-5";  // 5 mod 10 is 0 mod 5: reviewed ones exist
  if (which == 1 || which == 4) f.since = "2026-01-15";
  if (which == 2 || which == 4) f.verdict = "umbrella";
  if (which == 3 || which == 4) f.review = ReviewState::Reviewed;
  return f;
}

// The scans of the page query and of the count for this filter, as the server plans them.
std::string pagePlan(int which) {
  std::string where = "WHERE 1 = 1";
  if (which == 0 || which == 1) where += " AND camera = 'cam-3'::bytea";
  if (which == 4) where += " AND camera = 'cam-5'::bytea";
  if (which == 1 || which == 4) where += " AND time >= '2026-01-15'";
  if (which == 2 || which == 4) where += " AND verdict = 'umbrella'::bytea";
  if (which == 3 || which == 4) where += " AND review = 'reviewed'";
  std::string out, count;
  const std::string& pg = logs().pg;
  const std::string db = pg.substr(pg.rfind('/') + 1);
  vigil::test::PgTestServer::instance().psql(
      db,
      "EXPLAIN SELECT id, time, operator, camera, verdict, confidence, review, hold FROM incidents " + where +
          " ORDER BY time DESC, time DESC, id DESC LIMIT 100",
      &out);
  vigil::test::PgTestServer::instance().psql(db, "EXPLAIN SELECT count(*) FROM incidents " + where, &count);
  out = "page:\n" + out + "count:\n" + count;
  std::string scans;
  size_t at = 0;
  while ((at = out.find("Scan", at)) != std::string::npos) {
    size_t from = out.rfind("->", at);
    from = from == std::string::npos || from < out.rfind('\n', at) ? out.rfind('\n', at) + 1 : from + 3;
    const size_t to = out.find("  (", at);
    scans += (scans.empty() ? "" : "; ") + out.substr(from, to - from);
    at = to;
  }
  return scans;
}

void runPage(benchmark::State& state, const std::string& where) {
  IncidentStore store(where);
  const Actor op = store.login("op", kPw);
  const int which = static_cast<int>(state.range(0));
  const IncidentFilter f = filterFor(which);
  std::int64_t total = 0;
  for (auto _ : state) {
    const IncidentPage page = store.list(op, f);
    total = page.total;
    benchmark::DoNotOptimize(page.incidents.data());
  }
  state.SetLabel(std::string(kLabels[which]) + ", " + std::to_string(total) + " matches of 100000" +
                 (store.isPostgres() ? "; plan: " + pagePlan(which) : ""));
}

void BM_ReviewPage100Of100000(benchmark::State& state) { runPage(state, logs().pg); }
BENCHMARK(BM_ReviewPage100Of100000)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly();

void BM_ReviewPage100Of100000_Baseline(benchmark::State& state) { runPage(state, logs().sqlite); }
BENCHMARK(BM_ReviewPage100Of100000_Baseline)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly();

}  // namespace
