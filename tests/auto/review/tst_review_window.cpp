// The review window on a few demo incidents (frames and maps from the simulated station):
// the newest is shown on open, the arrow keys move through the list, a supervisor marks
// reviewed / holds / adds a note (stored, audited, the row updated), exports the evidence
// file and the PDF with progress; a bad export target fails cleanly with nothing left; an
// operator sees no supervisor action. Every store call runs on the store's thread.
#include "demo_incidents.h"
#include "pg_test_server.h"
#include "incident_table_model.h"
#include "qt_test_application.h"
#include "review_window.h"
#include "vigil/incidents/station_key.h"
#include "temp_dir.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/widgets/review/incident_filter_bar.h"

#include <gtest/gtest.h>

#include <QMenuBar>

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QTreeWidget>

#include <chrono>
#include <memory>

namespace {

using namespace vigil::incidents;
using vigil::gui::ReviewWindow;

class ReviewWindowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  void SetUp() override {
    pool.setMaxThreadCount(1);
    store = std::make_shared<IncidentStore>(dir.file("log.db"));
    const Actor admin = store->bootstrapUser("root", Role::Admin, "admin password");
    store->addUser(admin, "sup", Role::Supervisor, "super password");
    store->addUser(admin, "op", Role::Operator, "operator password");
    const Actor op = store->login("op", "operator password");
    vigil::app::DemoIncidentOptions demo;
    demo.width = 160;
    demo.height = 120;
    for (int i = 0; i < 3; ++i) store->insert(op, vigil::app::makeDemoIncident(i, demo));
  }
  std::unique_ptr<ReviewWindow> open(const char* user, const char* password) {
    auto w = std::make_unique<ReviewWindow>(store, store->login(user, password), &pool);
    w->show();
    return w;
  }
  bool waitShown(ReviewWindow& w, qint64 id) {
    return vigil::test::waitUntil([&] { return w.incidentView()->incidentId() == id &&
                                               w.incidentView()->noteButton()->isEnabled(); }, 10000);
  }

  vigil::test::TempDir dir;
  QThreadPool pool;
  std::shared_ptr<IncidentStore> store;
};

TEST_F(ReviewWindowTest, OpensOnTheNewestAndTheArrowKeysMove) {
  auto w = open("sup", "super password");
  ASSERT_TRUE(waitShown(*w, 3));
  EXPECT_EQ(w->model()->rowCount(), 3);
  EXPECT_GE(w->incidentView()->frameCount(), 2);
  EXPECT_FALSE(w->incidentView()->auditTree()->topLevelItemCount() == 0);
  EXPECT_EQ(w->filterBar()->cameraBox()->count(), 2);  // all + sim-station-1
  w->table()->setFocus();
  QTest::keyClick(w->table(), Qt::Key_Down);
  ASSERT_TRUE(waitShown(*w, 2));
  QTest::keyClick(w->table(), Qt::Key_End, Qt::ControlModifier);
  ASSERT_TRUE(waitShown(*w, 1));
}

TEST_F(ReviewWindowTest, ReviewHoldAndNoteAreStoredAndShown) {
  auto w = open("sup", "super password");
  ASSERT_TRUE(waitShown(*w, 3));
  QTest::mouseClick(w->incidentView()->reviewedButton(), Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return !w->incidentView()->reviewedButton()->isEnabled() &&
                                                   w->incidentView()->noteButton()->isEnabled(); }, 10000));
  QTest::mouseClick(w->incidentView()->holdButton(), Qt::LeftButton);
  ASSERT_TRUE(vigil::test::waitUntil([&] {
    return w->model()->data(w->model()->index(0, vigil::gui::IncidentTableModel::Hold)).toString() == QStringLiteral("hold");
  }, 10000));
  w->incidentView()->noteEdit()->setText(QStringLiteral("'; DROP TABLE audit; -- \u202Eok"));
  QTest::keyClick(w->incidentView()->noteEdit(), Qt::Key_Return);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return w->incidentView()->notesText().contains(QStringLiteral("DROP TABLE audit")); }, 10000));
  pool.waitForDone();
  const Actor sup = store->login("sup", "super password");
  const Incident inc = store->get(sup, 3, false);
  EXPECT_EQ(inc.summary.review, ReviewState::Reviewed);
  EXPECT_TRUE(inc.summary.hold);
  EXPECT_NE(inc.notes.find("'; DROP TABLE audit; -- \u202Eok"), std::string::npos);
  EXPECT_TRUE(store->verify().ok());
}

TEST_F(ReviewWindowTest, ExportWritesTheEvidenceFileAndTheReportWithProgress) {
  auto w = open("sup", "super password");
  ASSERT_TRUE(waitShown(*w, 3));
  QSignalSpy finished(w.get(), &ReviewWindow::exportFinished);
  const QString evidence = QString::fromStdString(dir.file("incident-3.sqlite"));
  const QString pdf = QString::fromStdString(dir.file("incident-3.pdf"));
  w->startExport(3, evidence, pdf);
  EXPECT_TRUE(w->exporting());
  EXPECT_TRUE(w->incidentView()->exportBar()->isVisible());
  ASSERT_TRUE(vigil::test::waitUntil([&] { return finished.count() == 1; }, 60000));
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << finished.at(0).at(1).toString().toStdString();
  EXPECT_EQ(w->incidentView()->exportBar()->value(), 100);
  QFile file(pdf);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  EXPECT_TRUE(file.read(4) == "%PDF");
  EXPECT_TRUE(verifyFile(evidence.toStdString()).ok());
  const Actor sup = store->login("sup", "super password");
  int reports = 0;
  for (const AuditRow& r : store->audit(sup, 3)) reports += r.action == "report";
  EXPECT_EQ(reports, 1);
}

TEST_F(ReviewWindowTest, ABadExportTargetFailsWithNothingLeft) {
  auto w = open("sup", "super password");
  ASSERT_TRUE(waitShown(*w, 3));
  QSignalSpy finished(w.get(), &ReviewWindow::exportFinished);
  const QString evidence = QString::fromStdString(dir.file("e.sqlite"));
  w->startExport(3, evidence, QString::fromStdString(dir.file("missing/folder/r.pdf")));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return finished.count() == 1; }, 30000));
  EXPECT_FALSE(finished.at(0).at(0).toBool());
  EXPECT_TRUE(finished.at(0).at(1).toString().contains(QStringLiteral("does not exist")));
  EXPECT_FALSE(QFileInfo::exists(evidence));
  EXPECT_TRUE(w->incidentView()->exportButton()->isEnabled());
}

TEST_F(ReviewWindowTest, OperatorsSeeNoSupervisorAction) {
  auto w = open("op", "operator password");
  ASSERT_TRUE(waitShown(*w, 3));
  EXPECT_FALSE(w->supervisor());
  EXPECT_FALSE(w->incidentView()->exportButton()->isVisible());
  EXPECT_FALSE(w->incidentView()->reviewedButton()->isVisible());
  EXPECT_EQ(w->incidentView()->auditTree()->topLevelItemCount(), 0);
}

// Issue 19: the supervisor rotates the station key from the review (Evidence menu), audited;
// an operator has no such menu and the store refuses them anyway.
TEST_F(ReviewWindowTest, ASupervisorRotatesTheStationKeyAndAnOperatorCannot) {
  const std::string keyPath = StationKey::pathForDatabase(dir.file("log.db"));
  const std::string before = StationKey::loadOrCreate(keyPath).fingerprint();
  {
    auto op = open("op", "operator password");
    EXPECT_FALSE(op->menuBar()->actions().first()->isVisible());  // no Evidence menu
    QSignalSpy refused(op.get(), &ReviewWindow::keyRotated);
    op->startKeyRotation();
    ASSERT_TRUE(refused.wait(20000));
    EXPECT_FALSE(refused.at(0).at(0).toBool());
    EXPECT_TRUE(refused.at(0).at(1).toString().contains(QStringLiteral("rotate the station key")))
        << refused.at(0).at(1).toString().toStdString();
    EXPECT_EQ(StationKey::loadExisting(keyPath)->fingerprint(), before);
  }
  auto w = open("sup", "super password");
  ASSERT_TRUE(waitShown(*w, 3));
  EXPECT_TRUE(w->menuBar()->actions().first()->isVisible());
  QSignalSpy rotated(w.get(), &ReviewWindow::keyRotated);
  w->startKeyRotation();
  ASSERT_TRUE(rotated.wait(20000));
  ASSERT_TRUE(rotated.at(0).at(0).toBool()) << rotated.at(0).at(1).toString().toStdString();
  const std::string after = StationKey::loadExisting(keyPath)->fingerprint();
  EXPECT_NE(after, before);
  EXPECT_TRUE(rotated.at(0).at(1).toString().contains(QString::fromStdString(after)));
  EXPECT_EQ(StationKey::identify(keyPath, before).standing, KeyStanding::Retired);
  bool audited = false;
  for (const AuditRow& row : store->audit(store->login("sup", "super password")))
    audited = audited || (row.action == "station key rotated" && row.actor == "sup");
  EXPECT_TRUE(audited);
}

TEST_F(ReviewWindowTest, FiltersNarrowTheList) {
  auto w = open("sup", "super password");
  ASSERT_TRUE(waitShown(*w, 3));
  w->filterBar()->reviewBox()->setCurrentIndex(w->filterBar()->reviewBox()->findData(QStringLiteral("escalated")));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return w->model()->rowCount() == 0 && !w->model()->loading(); }));
  EXPECT_EQ(w->incidentView()->incidentId(), 0);
  w->filterBar()->clearFilters();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return w->model()->rowCount() == 3; }));
}

}  // namespace

// A control room on one PostgreSQL server: the supervisor's review screen is open; another
// workstation (its own connection) commits an incident; it is in the list within a second.
TEST(ReviewWindowLive, AnotherWorkstationsIncidentAppearsWithinASecond) {
  vigil::test::ensureApplication();
  const std::string log = vigil::test::PgTestServer::instance().createDatabase();
  QThreadPool pool;
  pool.setMaxThreadCount(1);
  auto store = std::make_shared<IncidentStore>(log);
  const Actor admin = store->bootstrapUser("root", Role::Admin, "admin password");
  store->addUser(admin, "sup", Role::Supervisor, "super password");
  store->addUser(admin, "op", Role::Operator, "operator password");
  vigil::app::DemoIncidentOptions demo;
  demo.width = 160;
  demo.height = 120;
  IncidentStore workstation(log);  // the other workstation
  const Actor op = workstation.login("op", "operator password");
  workstation.insert(op, vigil::app::makeDemoIncident(0, demo));
  ReviewWindow w(store, store->login("sup", "super password"), &pool);
  w.show();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return w.model()->rowCount() == 1; }, 10000));
  for (int k = 1; k <= 3; ++k) {
    const auto committed = std::chrono::steady_clock::now();
    workstation.insert(op, vigil::app::makeDemoIncident(k, demo));
    ASSERT_TRUE(vigil::test::waitUntil([&] { return w.model()->rowCount() == k + 1; }, 1000))
        << "incident " << k + 1 << " not in the review list 1 s after its commit";
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - committed);
    std::printf("live review: incident %d listed %lld ms after its commit\n", k + 1, static_cast<long long>(ms.count()));
  }
  pool.waitForDone();
}
