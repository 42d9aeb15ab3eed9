// The report library (app/report): stored evidence decoded into pictures (frames, maps,
// false colour), the PDF written whole or not at all, never over an existing file, and
// only for supervisors (the store refuses operators; nothing is left behind).
#include "demo_incidents.h"
#include "evidence_images.h"
#include "incident_report.h"
#include "qt_test_application.h"
#include "report_from_store.h"
#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/incidents/incident_store.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <filesystem>
#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace {

using namespace vigil::incidents;
namespace report = vigil::report;

class IncidentReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  void SetUp() override {
    store = std::make_unique<IncidentStore>(dir.file("log.db"));
    const Actor admin = store->bootstrapUser("root", Role::Admin, "admin password");
    store->addUser(admin, "sup", Role::Supervisor, "super password");
    store->addUser(admin, "op", Role::Operator, "operator password");
    op.emplace(store->login("op", "operator password"));
    sup.emplace(store->login("sup", "super password"));
    vigil::app::DemoIncidentOptions demo;
    demo.width = 128;
    demo.height = 96;
    id = store->insert(*op, vigil::app::makeDemoIncident(0, demo));
  }
  QString file(const char* name) const { return QString::fromStdString(dir.file(name)); }

  vigil::test::TempDir dir;
  std::unique_ptr<IncidentStore> store;
  std::optional<Actor> op, sup;
  std::int64_t id = 0;
};

TEST_F(IncidentReportTest, ImagesKeepTheirPixels) {
  cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));
  QImage image = report::toImage(bgr);
  ASSERT_EQ(image.size(), QSize(3, 2));
  EXPECT_EQ(image.pixel(1, 1), qRgb(30, 20, 10));
  cv::Mat deep(2, 2, CV_16UC1, cv::Scalar(1000));
  deep.at<unsigned short>(0, 0) = 500;
  image = report::toImage(deep);
  EXPECT_EQ(qRed(image.pixel(1, 1)), 255);  // scaled by the maximum
  EXPECT_EQ(qRed(image.pixel(0, 0)), 128);
  EXPECT_TRUE(report::toImage(cv::Mat(2, 2, CV_32F)).isNull());

  cv::Mat values(1, 3, CV_32F);
  values.at<float>(0) = -1;
  values.at<float>(1) = 1;
  values.at<float>(2) = 0;
  cv::Mat mask(1, 3, CV_8U, cv::Scalar(255));
  mask.at<uchar>(2) = 0;
  image = report::mapImage(values, mask, report::Ramp::Diverging, -1, 1);
  EXPECT_GT(qBlue(image.pixel(0, 0)), qRed(image.pixel(0, 0)));
  EXPECT_GT(qRed(image.pixel(1, 0)), qBlue(image.pixel(1, 0)));
  EXPECT_EQ(image.pixel(2, 0), qRgb(0x30, 0x30, 0x34));  // invalid
  EXPECT_TRUE(report::mapImage(values, cv::Mat(2, 2, CV_8U), report::Ramp::Grey, 0, 1).isNull());
}

TEST_F(IncidentReportTest, StoredEvidenceDecodesIntoFramesAndMaps) {
  const Incident inc = store->get(*sup, id, true);
  QStringList problems;
  const auto frames = report::frameImages(inc, &problems);
  ASSERT_EQ(frames.size(), 3);
  EXPECT_EQ(frames[0].first, QStringLiteral("ambient"));
  EXPECT_EQ(frames[0].second.size(), QSize(128, 96));
  const vigil::NormalMap map = report::normalMapOf(inc, &problems);
  // The maps of the operator's rectangle, as the workstation stores them.
  EXPECT_EQ(map.width(), inc.roi.width);
  EXPECT_EQ(map.height(), inc.roi.height);
  EXPECT_EQ(map.nx.size(), map.mask.size());
  EXPECT_TRUE(problems.isEmpty()) << problems.join(QLatin1Char(';')).toStdString();
  EXPECT_FALSE(report::distancesOf(inc).isEmpty());

  // Without the bytes (a listing read), the blobs are named, nothing is made up.
  const Incident bare = store->get(*sup, id, false);
  EXPECT_TRUE(report::frameImages(bare, &problems).isEmpty());
  EXPECT_TRUE(problems.join(QLatin1Char(';')).contains(QStringLiteral("ambient")));
}

TEST_F(IncidentReportTest, TheReportIsWrittenOnceAndAudited) {
  const QString pdf = file("report.pdf");
  std::vector<double> progress;
  const report::ReportResult r =
      report::writeReportFromStore(*store, *sup, id, pdf, std::nullopt, [&](double f) { progress.push_back(f); });
  EXPECT_GE(r.pages, 1);
  QFile f(pdf);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.read(5), QByteArray("%PDF-"));
  EXPECT_GT(f.size(), 20000);
  EXPECT_EQ(std::filesystem::status(pdf.toStdString()).permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);  // 600, like the evidence file
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  bool audited = false;
  for (const AuditRow& a : store->audit(*sup, id))
    audited = audited || (a.action == "report" && a.detail.find(r.sha256.toStdString()) != std::string::npos);
  EXPECT_TRUE(audited);
  EXPECT_THROW(report::writeReportFromStore(*store, *sup, id, pdf, std::nullopt), vigil::InputError);
  EXPECT_TRUE(store->verify().ok());
}

// Issue 19: HTML, a right-to-left override, control characters and 10,000 characters in
// the camera, tags and notes. QPainter never reads markup; the report shows each field
// bounded and breaks long words, so it stays a few pages and is written owner-only.
TEST_F(IncidentReportTest, HostileStoredTextKeepsTheReportShort) {
  vigil::app::DemoIncidentOptions demo;
  demo.width = 64;
  demo.height = 48;
  NewIncident hostile = vigil::app::makeDemoIncident(1, demo);
  hostile.camera = "<b>cam</b> \u202Egpj.exe " + std::string(10000, 'C');
  hostile.tags = "<i>tag</i>,\x1b[31mred," + std::string(10000, 'T');
  hostile.notes = "<script>alert(1)</script> \u202Eevil\n" + std::string(10000, 'N');
  const std::int64_t hostileId = store->insert(*op, hostile);
  const QString pdf = file("hostile.pdf");
  const report::ReportResult r = report::writeReportFromStore(*store, *sup, hostileId, pdf, std::nullopt);
  EXPECT_GE(r.pages, 1);
  EXPECT_LE(r.pages, 6);  // the 10,000-character notes take about two pages; the fields one line each
  EXPECT_EQ(std::filesystem::status(pdf.toStdString()).permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  EXPECT_TRUE(store->verify().ok());
}

TEST_F(IncidentReportTest, OperatorsAndBadTargetsGetNothing) {
  EXPECT_THROW(report::writeReportFromStore(*store, *op, id, file("op.pdf"), std::nullopt), PermissionError);
  EXPECT_THROW(report::writeReportFromStore(*store, *sup, id, file("no/such/r.pdf"), std::nullopt), vigil::InputError);
  EXPECT_THROW(report::writeReportFromStore(*store, *sup, 999, file("r.pdf"), std::nullopt), vigil::InputError);
  EXPECT_THROW(report::IncidentReportWriter::write({}, QString()), vigil::InputError);
  const QStringList left = QDir(QString::fromStdString(dir.path())).entryList({QStringLiteral("*.pdf*")}, QDir::Files);
  EXPECT_TRUE(left.isEmpty()) << left.join(QLatin1Char(' ')).toStdString();
}

}  // namespace
