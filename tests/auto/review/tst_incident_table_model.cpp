// The review screen's paged incident model over 10,000 stored incidents: it only ever asks
// the store for pages of 100 (never every row), fetches the pages a view shows, keeps a
// bounded number of them, sorts and filters in the store.
#include "incident_table_model.h"
#include "qt_test_application.h"
#include "temp_dir.h"
#include "vigil/incidents/incident_store.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QHeaderView>
#include <QTableView>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <mutex>

namespace {

using namespace vigil::incidents;
using vigil::gui::IncidentTableModel;

constexpr int kIncidents = 10000;

// 10,000 incidents over 10 cameras, one every 259 s from 2026-01-01, each with one tiny
// frame, inserted through the store (hashes, audit) once for the whole suite.
struct TenThousand {
  vigil::test::TempDir dir;
  std::unique_ptr<IncidentStore> store;
  std::optional<Actor> sup;
  TenThousand() {
    long long tick = 0;
    StoreOptions o;
    o.clock = [tick]() mutable {
      const std::time_t t = 1767225600 + tick++ * 259;
      std::tm tm{};
      gmtime_r(&t, &tm);
      char buf[64];
      std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S.000Z", &tm);
      return std::string(buf);
    };
    store = std::make_unique<IncidentStore>(dir.file("log.db"), o);
    const Actor admin = store->bootstrapUser("root", Role::Admin, "admin password");
    store->addUser(admin, "sup", Role::Supervisor, "super password");
    sup.emplace(store->login("sup", "super password"));
    const cv::Mat frame(6, 8, CV_8UC1, cv::Scalar(90));
    for (int k = 0; k < kIncidents; ++k) {
      NewIncident n;
      n.camera = "cam-" + std::to_string(k % 10);
      n.verdict = k % 3 == 0 ? "knife" : k % 3 == 1 ? "umbrella" : "uncertain";
      n.confidence = (k % 100) / 100.0;
      n.images = {{"ambient", frame}};
      store->insert(*sup, n);
    }
  }
};

TenThousand& log() {
  static TenThousand t;
  return t;
}

// Counts what the model asks for; fails the test on any request that is not one page.
struct CountingFetch {
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> notAPage = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<long long>> slowestUs = std::make_shared<std::atomic<long long>>(0);
  IncidentTableModel::PageFetch fetch() const {
    return [calls = calls, notAPage = notAPage, slowest = slowestUs](const IncidentFilter& f) {
      ++*calls;
      if (f.limit != IncidentTableModel::kPageSize || f.offset % IncidentTableModel::kPageSize != 0) ++*notAPage;
      const auto start = std::chrono::steady_clock::now();
      IncidentPage page = log().store->list(*log().sup, f);
      const long long us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count();
      if (us > *slowest) *slowest = us;
      return page;
    };
  }
  // Shown, not asserted: timing depends on the machine's load.
  void print(const char* what) const {
    std::printf("[ timing ] %s: %d page fetch(es), slowest %.1f ms (store thread)\n", what, calls->load(),
                slowestUs->load() / 1000.0);
  }
};

class IncidentTableModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vigil::test::ensureApplication();
    log();
  }
  void SetUp() override { pool.setMaxThreadCount(1); }
  QThreadPool pool;
};

TEST_F(IncidentTableModelTest, FirstPageGivesTheCountAndTheNewestRows) {
  CountingFetch counter;
  IncidentTableModel model(counter.fetch(), &pool);
  model.setFilter({});
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.rowCount() > 0; }));
  EXPECT_EQ(model.rowCount(), kIncidents);
  EXPECT_EQ(*counter.calls, 1);
  EXPECT_EQ(model.cachedPages(), 1);
  ASSERT_TRUE(model.summaryAt(0));
  EXPECT_EQ(model.summaryAt(0)->id, kIncidents);  // newest first
  EXPECT_EQ(model.summaryAt(99)->id, kIncidents - 99);
  EXPECT_FALSE(model.summaryAt(100));  // not fetched
}

TEST_F(IncidentTableModelTest, RowsFarDownArriveWithTheirPageOnly) {
  CountingFetch counter;
  IncidentTableModel model(counter.fetch(), &pool);
  model.setFilter({});
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.rowCount() > 0; }));
  const QModelIndex far = model.index(7345, IncidentTableModel::Id);
  EXPECT_EQ(model.data(far).toString(), QStringLiteral("…"));
  model.data(model.index(7399, 0));  // same page: no second request
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.summaryAt(7345).has_value(); }));
  EXPECT_EQ(model.data(far).toString(), QString::number(kIncidents - 7345));
  EXPECT_EQ(*counter.calls, 2);
  EXPECT_EQ(*counter.notAPage, 0);
}

TEST_F(IncidentTableModelTest, AViewScrolledToTheEndFetchesOnlyWhatItShows) {
  CountingFetch counter;
  IncidentTableModel model(counter.fetch(), &pool);
  QTableView view;
  view.resize(800, 600);
  view.setModel(&model);
  view.show();
  model.setFilter({});
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.summaryAt(0).has_value(); }));
  for (int row : {2500, 5000, 9999}) {
    view.scrollTo(model.index(row, 0));
    ASSERT_TRUE(vigil::test::waitUntil([&] { return model.summaryAt(row).has_value(); })) << row;
  }
  EXPECT_EQ(model.summaryAt(9999)->id, 1);
  // Four places looked at: at most a page on either side of each.
  EXPECT_LE(*counter.calls, 8);
  EXPECT_EQ(*counter.notAPage, 0);
  EXPECT_LE(model.cachedPages(), IncidentTableModel::kMaxCachedPages);
}

TEST_F(IncidentTableModelTest, ManyPagesVisitedKeepABoundedCache) {
  CountingFetch counter;
  IncidentTableModel model(counter.fetch(), &pool);
  model.setFilter({});
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.rowCount() > 0; }));
  for (int page = 1; page < 40; ++page) {
    model.data(model.index(page * IncidentTableModel::kPageSize, 0));
    ASSERT_TRUE(vigil::test::waitUntil([&] { return !model.loading(); }));
  }
  EXPECT_EQ(*counter.calls, 40);
  EXPECT_LE(model.cachedPages(), IncidentTableModel::kMaxCachedPages);
  counter.print("40 pages of 10,000");
  EXPECT_TRUE(model.summaryAt(39 * IncidentTableModel::kPageSize).has_value());
  EXPECT_FALSE(model.summaryAt(IncidentTableModel::kPageSize).has_value());  // dropped
}

TEST_F(IncidentTableModelTest, SortingAndFilteringHappenInTheStore) {
  CountingFetch counter;
  IncidentTableModel model(counter.fetch(), &pool);
  model.setFilter({});
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.rowCount() > 0; }));
  model.sort(IncidentTableModel::Id, Qt::AscendingOrder);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.summaryAt(0).has_value(); }));
  EXPECT_EQ(model.summaryAt(0)->id, 1);
  model.sort(IncidentTableModel::Confidence, Qt::DescendingOrder);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.summaryAt(0).has_value(); }));
  EXPECT_DOUBLE_EQ(model.summaryAt(0)->confidence, 0.99);

  IncidentFilter f;
  f.camera = "cam-3";
  f.verdict = "knife";
  model.setFilter(f);
  EXPECT_EQ(model.rowCount(), 0);  // until the first page says how many
  ASSERT_TRUE(vigil::test::waitUntil([&] { return model.summaryAt(0).has_value(); }));
  EXPECT_EQ(model.rowCount(), 334);  // k % 10 == 3 and k % 3 == 0: k = 3, 33, ..., 9993
  EXPECT_EQ(model.summaryAt(0)->camera, "cam-3");
  EXPECT_EQ(model.summaryAt(0)->verdict, "knife");
  EXPECT_GE(model.summaryAt(0)->confidence, model.summaryAt(1)->confidence);  // order kept
  EXPECT_EQ(*counter.notAPage, 0);
  counter.print("sorted and filtered pages of 10,000");
}

TEST_F(IncidentTableModelTest, AFailingStoreIsReportedNotFatal) {
  IncidentTableModel model([](const IncidentFilter&) -> IncidentPage { throw std::runtime_error("database is locked"); },
                           &pool);
  QString error;
  QObject::connect(&model, &IncidentTableModel::fetchFailed, [&](const QString& m) { error = m; });
  model.setFilter({});
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !error.isEmpty(); }));
  EXPECT_EQ(error, QStringLiteral("database is locked"));
  EXPECT_EQ(model.rowCount(), 0);
}

}  // namespace
