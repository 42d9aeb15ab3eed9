// The incident store (engine/incidents): inserting one incident with three 1280x960 frames
// of the simulated station and its maps (nx, nz, albedo float32, mask), committed with
// synchronous=FULL, against a naive insert (OpenCV's default PNG level, every blob in its own
// autocommit transaction); and listing a page of 100 of 10,000 incidents with a filter,
// against the same query forced to scan the table (NOT INDEXED).
// The insert benchmarks report process CPU time (every encoding thread): on a shared machine
// the real time depends on the load, the CPU time does not; on two idle cores an insert takes
// about half its CPU time plus the commit's I/O.
#include <benchmark/benchmark.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "vigil/hw/sim/render_set.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/photometric/photometric_stereo.h"

namespace {

using namespace vigil::incidents;

const char* kPw = "benchmark password";

std::string tempPath(const std::string& name) {
  static const std::string dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "vigil-bench-XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    return pattern;
  }();
  return dir + "/" + name;
}

const NewIncident& stationIncident() {
  static const NewIncident n = [] {
    vigil::sim::SceneOptions o;
    o.seed = 3;
    o.width = 1280;
    o.height = 960;
    const vigil::sim::RenderedSet set = vigil::sim::renderSet(o);
    vigil::PhotometricOptions po;
    po.nearDistance = -set.sim.items.front().centre.z();
    po.focalPx = set.sim.camera.intrinsics().fx;
    const vigil::NormalMap m = vigil::PhotometricStereo(set.sim.rig.lights, po).solveImages(set.lit, set.ambient);
    NewIncident i;
    i.camera = "bench";
    i.roi = cv::Rect(600, 400, 40, 120);
    i.images = {{"ambient", set.ambient}, {"light1", set.lit[0]}, {"light2", set.lit[1]},
                {"nx", m.nx},            {"nz", m.nz},           {"albedo", m.albedo}, {"mask", m.mask}};
    i.verdict = "knife";
    i.confidence = 0.9;
    return i;
  }();
  return n;
}

void BM_IncidentInsert(benchmark::State& state) {
  const std::string path = tempPath("insert.db");
  std::filesystem::remove(path);
  IncidentStore store(path);
  const Actor op = store.bootstrapUser("op", Role::Operator, kPw);
  const NewIncident& n = stationIncident();
  for (auto _ : state) benchmark::DoNotOptimize(store.insert(op, n));
  state.SetLabel("3 frames 1280x960 + nx, nz, albedo, mask");
}
BENCHMARK(BM_IncidentInsert)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(20);

// The same frames with the maps and mask cropped to the ROI plus a 32-pixel margin (what
// the verdict is computed on).
void BM_IncidentInsertRoiMaps(benchmark::State& state) {
  const std::string path = tempPath("roi.db");
  std::filesystem::remove(path);
  IncidentStore store(path);
  const Actor op = store.bootstrapUser("op", Role::Operator, kPw);
  NewIncident n = stationIncident();
  const cv::Rect box = (n.roi + cv::Size(64, 64) - cv::Point(32, 32)) & cv::Rect(0, 0, 1280, 960);
  for (size_t k = 3; k < n.images.size(); ++k) n.images[k].image = n.images[k].image(box).clone();
  for (auto _ : state) benchmark::DoNotOptimize(store.insert(op, n));
}
BENCHMARK(BM_IncidentInsertRoiMaps)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(20);

// Where the time goes: the record alone (0 images), the three frames (3), everything (7).
void BM_IncidentInsertParts(benchmark::State& state) {
  const std::string path = tempPath("parts.db");
  std::filesystem::remove(path);
  IncidentStore store(path);
  const Actor op = store.bootstrapUser("op", Role::Operator, kPw);
  NewIncident n = stationIncident();
  n.images.resize(static_cast<size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(store.insert(op, n));
}
BENCHMARK(BM_IncidentInsertParts)->Arg(0)->Arg(3)->Arg(7)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(10);

void BM_IncidentInsert_Baseline(benchmark::State& state) {
  const std::string path = tempPath("naive.db");
  std::filesystem::remove(path);
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_exec(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; CREATE TABLE b(name TEXT, data BLOB)",
               nullptr, nullptr, nullptr);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO b VALUES (?, ?)", -1, &st, nullptr);
  const NewIncident& n = stationIncident();
  for (auto _ : state) {
    for (const EvidenceImage& e : n.images) {
      std::vector<uchar> bytes;
      cv::imencode(e.image.depth() == CV_32F ? ".tiff" : ".png", e.image, bytes);
      sqlite3_bind_text(st, 1, e.name.c_str(), -1, SQLITE_STATIC);
      sqlite3_bind_blob(st, 2, bytes.data(), static_cast<int>(bytes.size()), SQLITE_STATIC);
      sqlite3_step(st);
      sqlite3_reset(st);
    }
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
}
BENCHMARK(BM_IncidentInsert_Baseline)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(20);

// 10,000 incidents over 10 cameras and 30 days, each with one small frame.
const std::string& tenThousand() {
  static const std::string path = [] {
    const std::string p = tempPath("list.db");
    std::filesystem::remove(p);
    long long tick = 0;
    StoreOptions o;
    o.clock = [&tick] {
      const long long s = 1767225600 + tick * 259;  // 2026-01-01 + 10,000 × 259 s ≈ 30 days
      ++tick;
      char buf[64];
      const std::time_t t = s;
      std::tm tm{};
      gmtime_r(&t, &tm);
      std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S.000Z", &tm);
      return std::string(buf);
    };
    IncidentStore store(p, o);
    const Actor op = store.bootstrapUser("op", Role::Operator, kPw);
    const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(40, 80, 120));
    for (int k = 0; k < 10000; ++k) {
      NewIncident n;
      n.camera = "cam-" + std::to_string(k % 10);
      n.verdict = k % 3 == 0 ? "knife" : k % 3 == 1 ? "umbrella" : "uncertain";
      n.confidence = 0.5;
      n.images = {{"ambient", frame}};
      n.tags = k % 7 == 0 ? "bench,seen" : "seen";
      store.insert(op, n);
    }
    return p;
  }();
  return path;
}

void BM_IncidentList100Of10000(benchmark::State& state) {
  const std::string& path = tenThousand();
  IncidentStore store(path);
  const Actor op = store.login("op", kPw);
  IncidentFilter f;
  f.camera = "cam-3";
  f.since = "2026-01-10";
  f.limit = 100;
  std::int64_t total = 0;
  for (auto _ : state) {
    const IncidentPage page = store.list(op, f);
    total = page.total;
    benchmark::DoNotOptimize(page.incidents.data());
  }
  state.SetLabel("camera + since filter, " + std::to_string(total) + " matches, page of 100");
}
BENCHMARK(BM_IncidentList100Of10000)->Unit(benchmark::kMillisecond)->UseRealTime();

// Every other filter of the review screen, one at a time, and all at once (arg 5); the last
// page of the unfiltered list (arg 6) for the OFFSET cost.
void BM_IncidentListFilters(benchmark::State& state) {
  const std::string& path = tenThousand();
  IncidentStore store(path);
  const Actor op = store.login("op", kPw);
  IncidentFilter f;
  f.limit = 100;
  const char* labels[] = {"no filter", "verdict", "review state", "tag", "until", "all filters", "last page"};
  const int which = static_cast<int>(state.range(0));
  if (which == 1 || which == 5) f.verdict = "umbrella";
  if (which == 2 || which == 5) f.review = ReviewState::New;
  if (which == 3 || which == 5) f.tag = "bench";
  if (which == 4 || which == 5) f.until = "2026-01-20";
  if (which == 5) f.camera = "cam-4";
  if (which == 6) f.offset = 9900;
  std::int64_t total = 0;
  for (auto _ : state) {
    const IncidentPage page = store.list(op, f);
    total = page.total;
    benchmark::DoNotOptimize(page.incidents.data());
  }
  state.SetLabel(std::string(labels[which]) + ", " + std::to_string(total) + " matches");
}
BENCHMARK(BM_IncidentListFilters)->DenseRange(0, 6)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_IncidentList100Of10000_Baseline(benchmark::State& state) {
  const std::string& path = tenThousand();
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* count = nullptr;
  sqlite3_stmt* page = nullptr;
  sqlite3_prepare_v2(db, "SELECT count(*) FROM incidents NOT INDEXED WHERE camera = 'cam-3' AND time >= '2026-01-10'",
                     -1, &count, nullptr);
  sqlite3_prepare_v2(db,
                     "SELECT id, time, operator, camera, verdict, confidence, review, hold FROM incidents "
                     "NOT INDEXED WHERE camera = 'cam-3' AND time >= '2026-01-10' ORDER BY time DESC, id DESC LIMIT 100",
                     -1, &page, nullptr);
  std::vector<std::int64_t> ids;
  for (auto _ : state) {
    sqlite3_step(count);
    benchmark::DoNotOptimize(sqlite3_column_int64(count, 0));
    sqlite3_reset(count);
    ids.clear();
    while (sqlite3_step(page) == SQLITE_ROW) ids.push_back(sqlite3_column_int64(page, 0));
    sqlite3_reset(page);
  }
  // The same page as the store's list.
  {
    IncidentStore store(path);
    IncidentFilter f;
    f.camera = "cam-3";
    f.since = "2026-01-10";
    f.limit = 100;
    std::vector<std::int64_t> listed;
    for (const IncidentSummary& s : store.list(store.login("op", kPw), f).incidents) listed.push_back(s.id);
    if (listed != ids) state.SkipWithError("outputs differ: the plain query's page is not the store's");
  }
  sqlite3_finalize(count);
  sqlite3_finalize(page);
  sqlite3_close(db);
}
BENCHMARK(BM_IncidentList100Of10000_Baseline)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
