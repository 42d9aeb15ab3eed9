// Hostile strings on every screen (issue 19): camera names, user names, notes and tags with
// HTML, a right-to-left override, control characters and 10,000 characters go into an
// incident log; the review screen, the PDF report and the operator view show them. Nothing
// may be read as markup (every label that shows one has an explicit plain text format) and
// nothing may break the layout (the windows keep the size they were given, no label is
// wider than its window). With VIGIL_HOSTILE_SHOTS=DIR the screens are saved there as PNG
// and the report as PDF (tests/auto/review/hostile_screenshots.sh renders its first page and
// runs this under xvfb-run, to look at them).
#include "analysis/analysis_run.h"
#include "demo_incidents.h"
#include "analysis/incident_recorder.h"
#include "station/live_station.h"
#include "window/main_window.h"
#include "qt_test_application.h"
#include "report_from_store.h"
#include "review_window.h"
#include "temp_dir.h"
#include "workstation.h"
#include "vigil/hw/station/simulated_station.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/review/incident_view.h"

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QProcess>
#include <QTabWidget>
#include <QTest>
#include <QThreadPool>

namespace {

using namespace vigil::incidents;

// Pieces no screen may interpret or be broken by.
const std::string kHtml = "<b>bold</b><img src=x onerror=alert(1)><a href=\"http://evil\">link</a>";
const std::string kRtl = "invoice\u202Egpj.exe";
const std::string kControl = "bell\a\x1b[31mred\x7f\b\r";
const std::string kLong = std::string(10000, 'W');

// The markers a label interpreting markup would hide (the tags) or act on (the link).
bool looksLikeOurMarkup(const QString& text) {
  return text.contains(QLatin1String("<b>bold")) || text.contains(QLatin1String("onerror")) ||
         text.contains(QLatin1String("<i>op")) || text.contains(QLatin1String("href="));
}

QString shotsDir() { return qEnvironmentVariable("VIGIL_HOSTILE_SHOTS"); }

void save(QWidget& window, const char* name) {
  if (shotsDir().isEmpty()) return;
  QDir().mkpath(shotsDir());
  // 256 colours, most compression: small enough to keep in the repository.
  const QImage image = window.grab().toImage().convertToFormat(QImage::Format_Indexed8, Qt::ThresholdDither);
  EXPECT_TRUE(image.save(QDir(shotsDir()).filePath(QString::fromLatin1(name)), "PNG", 0));
}

// Every label showing a hostile string shows it as plain text; no widget asks for more
// width than the window was given (a long word in a label widens the whole screen).
void expectPlainAndBounded(QWidget& window, int width) {
  for (QLabel* label : window.findChildren<QLabel*>()) {
    if (!label->isVisibleTo(&window) || !looksLikeOurMarkup(label->text())) continue;
    EXPECT_EQ(label->textFormat(), Qt::PlainText)
        << label->metaObject()->className() << " in " << label->parentWidget()->metaObject()->className()
        << " may read markup: " << label->text().left(80).toStdString();
    EXPECT_FALSE(label->openExternalLinks());
  }
  for (QWidget* w : window.findChildren<QWidget*>())
    if (w->isVisibleTo(&window))
      EXPECT_LE(w->minimumSizeHint().width(), width)
          << w->metaObject()->className() << " '" << w->objectName().toStdString() << "' in "
          << (w->parentWidget() ? w->parentWidget()->metaObject()->className() : "-") << " is too wide";
  // The title goes to the window manager as it is: no bidi override may reach it.
  EXPECT_FALSE(window.windowTitle().contains(QChar(0x202E))) << window.windowTitle().left(80).toStdString();
  EXPECT_LE(window.windowTitle().size(), 260);
}

class HostileScreens : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  void SetUp() override {
    pool.setMaxThreadCount(1);
    store = std::make_shared<IncidentStore>(dir.file("log.db"));
    const Actor admin = store->bootstrapUser("root", Role::Admin, "admin password 1");
    // User names take no spaces or control characters (the store refuses them), but markup
    // and an RTL override they may have, up to 64 characters.
    store->addUser(admin, supervisorName, Role::Supervisor, "super password 1");
    store->addUser(admin, operatorName, Role::Operator, "operator password 1");
    const Actor op = store->login(operatorName, "operator password 1");
    vigil::app::DemoIncidentOptions demo;
    demo.width = 160;
    demo.height = 120;
    NewIncident plain = vigil::app::makeDemoIncident(0, demo);
    store->insert(op, plain);
    NewIncident hostile = vigil::app::makeDemoIncident(1, demo);
    hostile.camera = kHtml + " " + kRtl + " " + kControl + " " + kLong;
    hostile.tags = kHtml + "," + kRtl + "," + kControl + "," + kLong;
    hostile.notes = kHtml + "\n" + kRtl + "\n" + kControl + "\n" + kLong;
    hostileId = store->insert(op, hostile);
    store->addNote(op, hostileId, kHtml + " " + kRtl + " " + kControl + " " + std::string(2000, 'n'));
  }

  const std::string supervisorName = "<b>sup</b>\u202Eevil";
  const std::string operatorName = "<i>op</i>&amp;\u202E" + std::string(40, 'o');
  vigil::test::TempDir dir;
  QThreadPool pool;
  std::shared_ptr<IncidentStore> store;
  std::int64_t hostileId = 0;
};

TEST_F(HostileScreens, TheReviewScreenShowsThemAsPlainTextInItsLayout) {
  vigil::gui::ReviewWindow review(store, store->login(supervisorName, "super password 1"), &pool);
  review.resize(1400, 900);
  review.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&review));
  ASSERT_TRUE(vigil::test::waitUntil([&] { return review.incidentView()->incidentId() == hostileId; }, 20000));
  vigil::test::processEventsFor(300);
  EXPECT_EQ(review.size(), QSize(1400, 900)) << "the hostile incident resized the window";
  EXPECT_LE(review.minimumSizeHint().width(), 1400);
  EXPECT_LE(review.minimumSizeHint().height(), 900);
  expectPlainAndBounded(review, 1400);
  save(review, "review.png");
  // The notes and tags, and the audit trail (the user names), as the supervisor reads them.
  auto* tabs = review.incidentView()->findChild<QTabWidget*>();
  ASSERT_NE(tabs, nullptr);
  for (int tab : {1, 3}) {
    tabs->setCurrentIndex(tab);
    vigil::test::processEventsFor(200);
    EXPECT_EQ(review.size(), QSize(1400, 900));
    expectPlainAndBounded(review, 1400);
  }
  tabs->setCurrentIndex(1);
  vigil::test::processEventsFor(200);
  // The notes' editor is no label: its text must be made harmless too (it showed
  // "invoiceexe.jpg" for "invoice<RLO>gpj.exe").
  const QString notes = review.incidentView()->shownNotesText();
  EXPECT_FALSE(notes.contains(QChar(0x202E))) << "an RTL override reached the notes";
  EXPECT_TRUE(notes.contains(QStringLiteral("invoice\uFFFDgpj.exe")));
  EXPECT_FALSE(notes.contains(QLatin1Char('\x1b')) || notes.contains(QLatin1Char('\a')));
  EXPECT_TRUE(notes.contains(QStringLiteral("<b>bold</b>")));
  EXPECT_TRUE(review.incidentView()->notesText().contains(QChar(0x202E)));  // stored verbatim
  save(review, "review-notes.png");
}

TEST_F(HostileScreens, TheReportIsWrittenAndStaysShort) {
  const QString pdf = shotsDir().isEmpty() ? QString::fromStdString(dir.file("hostile.pdf"))
                                           : QDir(shotsDir()).filePath(QStringLiteral("report.pdf"));
  if (!shotsDir().isEmpty()) {
    QDir().mkpath(shotsDir());
    QFile::remove(pdf);
  }
  const vigil::report::ReportResult r = vigil::report::writeReportFromStore(
      *store, store->login(supervisorName, "super password 1"), hostileId, pdf, std::nullopt);
  EXPECT_GE(r.pages, 1);
  EXPECT_LE(r.pages, 6);
  // Its text as a reader's PDF viewer gives it (pdftotext, poppler-utils): the markup is
  // there as characters, no bidi override reorders a line (the "prepared by" line did).
  QProcess text;
  text.start(QStringLiteral("pdftotext"), {QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")});
  if (!text.waitForStarted(5000)) GTEST_SKIP() << "pdftotext is not installed (packaging/install-deps.sh)";
  ASSERT_TRUE(text.waitForFinished(30000));
  const QString shown = QString::fromUtf8(text.readAllStandardOutput());
  EXPECT_TRUE(shown.contains(QStringLiteral("<b>bold</b>"))) << shown.left(400).toStdString();
  EXPECT_TRUE(shown.contains(QStringLiteral("by <b>sup</b>"))) << shown.left(2000).toStdString();
  EXPECT_FALSE(shown.contains(QChar(0x202E))) << "an RTL override reached the PDF";
}

TEST_F(HostileScreens, TheOperatorViewShowsThemAsPlainTextInItsLayout) {
  vigil::hw::StationConfig config = vigil::hw::simulatedStation({"station", 1, 3, 640, 480, 15.0, false});
  config.cameras[0].name = kHtml + " " + kRtl + " " + kControl + " " + kLong;
  config.cameras[1].name = "<i>op</i>" + kRtl;
  vigil::gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.resize(1600, 1000);
  vigil::gui::LiveStation station{config};
  vigil::gui::AnalysisRun analysis(station.worker());
  vigil::gui::connectWorkstation(window, station, analysis);
  vigil::gui::IncidentRecorder recorder;
  vigil::gui::connectIncidents(window, recorder);
  recorder.setSession(store, store->login(operatorName, "operator password 1"));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  station.start();
  ASSERT_TRUE(vigil::test::waitUntil([&] { return window.cameraView()->hasSignal(); }, 60000));
  vigil::test::processEventsFor(2500);  // the other cameras' previews
  EXPECT_EQ(window.size(), QSize(1600, 1000)) << "a hostile camera name resized the window";
  EXPECT_LE(window.minimumSizeHint().width(), 1600);
  expectPlainAndBounded(window, 1600);
  save(window, "operator.png");
  station.stop();
}

}  // namespace
