// IncidentView: shows one incident as it is given (frames, maps, verdict, notes, tags,
// hashes, audit), stored text verbatim; the review actions appear for supervisors only and
// emit requests; export progress is shown.
#include "qt_test_application.h"
#include "vigil/widgets/review/incident_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>
#include <QTreeWidget>

namespace {

using vigil::incidents::ReviewState;
using vigil::widgets::IncidentDetails;
using vigil::widgets::IncidentView;

class IncidentViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
};

IncidentDetails details() {
  IncidentDetails d;
  auto& s = d.incident.summary;
  s.id = 42;
  s.time = "2026-12-13T10:42:22.123Z";
  s.operatorName = "demo";
  s.camera = "sim-station-1";
  s.verdict = "knife";
  s.confidence = 0.87;
  d.incident.roi = cv::Rect(10, 20, 30, 40);
  d.incident.reason = "half-cylinder closest";
  d.incident.notes = "'; DROP TABLE incidents; -- %1 \u202Eevil";
  d.incident.tags = "night,platform";
  d.incident.recordSha256 = std::string(64, 'a');
  d.incident.evidence.push_back({"ambient", "png", 64, 48, "", std::string(64, 'b')});
  d.incident.evidence.push_back({"nx", "png-f32", 30, 40, "", std::string(64, 'c')});
  QImage frame(64, 48, QImage::Format_RGB32);
  frame.fill(Qt::darkGray);
  d.frames = {{QStringLiteral("ambient"), frame}, {QStringLiteral("light1"), frame}};
  d.maps.nx = cv::Mat(40, 30, CV_32F, cv::Scalar(0.3f));
  d.maps.nz = cv::Mat(40, 30, CV_32F, cv::Scalar(0.9f));
  d.maps.albedo = cv::Mat(40, 30, CV_32F, cv::Scalar(0.5f));
  d.maps.mask = cv::Mat(40, 30, CV_8U, cv::Scalar(255));
  d.distances = {{QStringLiteral("half-cylinder"), 0.1}, {QStringLiteral("prism"), 0.4}};
  vigil::incidents::AuditRow row;
  row.seq = 7;
  row.time = s.time;
  row.actor = "demo";
  row.action = "create";
  row.incidentId = 42;
  d.audit = {row, row};
  d.audit[1].seq = 9;
  d.audit[1].action = "view";
  return d;
}

TEST_F(IncidentViewTest, StartsEmptyWithNothingToDo) {
  IncidentView view;
  EXPECT_EQ(view.incidentId(), 0);
  EXPECT_EQ(view.frameCount(), 0);
  EXPECT_FALSE(view.noteButton()->isEnabled());
  EXPECT_FALSE(view.supervisorActionsShown());
}

TEST_F(IncidentViewTest, ShowsWhatItIsGivenVerbatim) {
  IncidentView view;
  view.setIncident(details());
  EXPECT_EQ(view.incidentId(), 42);
  EXPECT_TRUE(view.titleText().contains(QLatin1String("42")));
  EXPECT_TRUE(view.titleText().contains(QLatin1String("sim-station-1")));
  EXPECT_EQ(view.frameCount(), 2);
  EXPECT_EQ(view.notesText(), QString::fromStdString(details().incident.notes));
  EXPECT_EQ(view.hashTree()->topLevelItemCount(), 3);  // record + 2 blobs
  EXPECT_EQ(view.hashTree()->topLevelItem(2)->text(3), QString(64, QLatin1Char('c')));
  EXPECT_EQ(view.auditTree()->topLevelItemCount(), 2);
  EXPECT_EQ(view.auditTree()->topLevelItem(1)->text(3), QStringLiteral("view"));
  // Loading another clears the previous frames.
  IncidentDetails other = details();
  other.frames.clear();
  other.maps = {};
  view.setIncident(other);
  EXPECT_EQ(view.frameCount(), 0);
}

TEST_F(IncidentViewTest, SupervisorActionsAreHiddenFromOperators) {
  IncidentView view;
  view.resize(900, 600);
  view.show();
  view.setIncident(details());
  EXPECT_FALSE(view.reviewedButton()->isVisible());
  EXPECT_FALSE(view.exportButton()->isVisible());
  EXPECT_FALSE(view.tabs()->isTabVisible(3));  // audit trail
  EXPECT_TRUE(view.noteButton()->isEnabled());  // operators may add notes
  view.setSupervisorActions(true);
  EXPECT_TRUE(view.reviewedButton()->isVisible());
  EXPECT_TRUE(view.escalateButton()->isVisible());
  EXPECT_TRUE(view.holdButton()->isVisible());
  EXPECT_TRUE(view.exportButton()->isVisible());
  EXPECT_TRUE(view.tabs()->isTabVisible(3));
}

TEST_F(IncidentViewTest, ButtonsEmitRequestsForTheShownIncident) {
  IncidentView view;
  view.setSupervisorActions(true);
  IncidentDetails d = details();
  d.incident.summary.review = ReviewState::Reviewed;
  d.incident.summary.hold = true;
  view.setIncident(d);
  EXPECT_FALSE(view.reviewedButton()->isEnabled());  // already reviewed
  EXPECT_TRUE(view.escalateButton()->isEnabled());
  QSignalSpy review(&view, &IncidentView::reviewRequested);
  QSignalSpy hold(&view, &IncidentView::holdRequested);
  QSignalSpy exported(&view, &IncidentView::exportRequested);
  QSignalSpy note(&view, &IncidentView::noteRequested);
  QTest::mouseClick(view.escalateButton(), Qt::LeftButton);
  QTest::mouseClick(view.holdButton(), Qt::LeftButton);
  QTest::mouseClick(view.exportButton(), Qt::LeftButton);
  ASSERT_EQ(review.count(), 1);
  EXPECT_EQ(review.at(0).at(0).toLongLong(), 42);
  EXPECT_EQ(review.at(0).at(1).value<ReviewState>(), ReviewState::Escalated);
  ASSERT_EQ(hold.count(), 1);
  EXPECT_FALSE(hold.at(0).at(1).toBool());  // on hold: the button releases it
  EXPECT_EQ(exported.count(), 1);
  view.noteEdit()->setText(QStringLiteral("   "));
  QTest::keyClick(view.noteEdit(), Qt::Key_Return);
  EXPECT_EQ(note.count(), 0);  // blank notes are not sent
  view.noteEdit()->setText(QStringLiteral("seen on camera 2"));
  QTest::keyClick(view.noteEdit(), Qt::Key_Return);
  ASSERT_EQ(note.count(), 1);
  EXPECT_EQ(note.at(0).at(1).toString(), QStringLiteral("seen on camera 2"));
  EXPECT_TRUE(view.noteEdit()->text().isEmpty());
}

TEST_F(IncidentViewTest, ExportProgressIsShownAndTheButtonComesBack) {
  IncidentView view;
  view.setSupervisorActions(true);
  view.setIncident(details());
  view.showExportProgress(0.4, QStringLiteral("writing"));
  EXPECT_EQ(view.exportBar()->value(), 40);
  EXPECT_FALSE(view.exportButton()->isEnabled());
  view.showExportFinished(false, QStringLiteral("disk full"));
  EXPECT_TRUE(view.exportButton()->isEnabled());
}

TEST_F(IncidentViewTest, ErrorsAndLoadingReplaceTheIncident) {
  IncidentView view;
  view.setIncident(details());
  view.showLoading(43);
  EXPECT_EQ(view.incidentId(), 43);
  EXPECT_EQ(view.frameCount(), 0);
  EXPECT_FALSE(view.noteButton()->isEnabled());
  view.showError(QStringLiteral("incident 43 is not in the log"));
  EXPECT_EQ(view.titleText(), QStringLiteral("incident 43 is not in the log"));
}

}  // namespace

// Issue 19: a supervisor's adversary stores HTML, a right-to-left override, control
// characters and 10,000 characters in every text field. Nothing is read as markup, nothing
// reorders or breaks the layout.
TEST_F(IncidentViewTest, HostileStoredTextIsShownAsHarmlessPlainText) {
  const std::string html = "<b>bold</b><img src=x><a href='http://x'>link</a>";
  const std::string rtl = "invoice \u202Egpj.exe";
  const std::string controls = "bell\a esc\x1b[31m new\nline";
  IncidentDetails d = details();
  d.incident.summary.camera = html + std::string(10000, 'W');
  d.incident.summary.operatorName = rtl;
  d.incident.tags = controls;
  d.incident.reason = html;
  d.audit[0].detail = html + " " + rtl + " " + controls;
  IncidentView view;
  view.resize(1200, 800);
  view.setIncident(d);
  view.show();
  QApplication::processEvents();

  bool sawCamera = false, sawOperator = false, sawTags = false;
  for (const QLabel* label : view.findChildren<QLabel*>()) {
    const QString t = label->text();
    if (!t.contains(QLatin1String("<b>")) && !t.contains(QLatin1String("gpj.exe")) && !t.contains(QLatin1String("bell")))
      continue;
    EXPECT_EQ(label->textFormat(), Qt::PlainText) << t.left(80).toStdString();
    EXPECT_FALSE(t.contains(QChar(0x202E))) << "an RTL override reached a label";
    EXPECT_FALSE(t.contains(QLatin1Char('\x1b')) || t.contains(QLatin1Char('\a'))) << t.left(80).toStdString();
    if (t.contains(QLatin1String("bell"))) {
      EXPECT_FALSE(t.contains(QLatin1Char('\n')));  // the tags: one line
    }
    EXPECT_LE(t.size(), 700) << "a stored text was shown at full length";
    sawCamera = sawCamera || t.contains(QLatin1String("<b>bold</b>"));
    sawOperator = sawOperator || t.contains(QStringLiteral("invoice \uFFFDgpj.exe"));
    sawTags = sawTags || t.contains(QStringLiteral("esc\u241b[31m new\u2424line"));
  }
  EXPECT_TRUE(sawCamera && sawOperator && sawTags);
  EXPECT_TRUE(view.titleText().endsWith(QStringLiteral("\u2026")));
  // The window keeps a sane width: a 10,000-character name is elided, not laid out.
  EXPECT_LT(view.minimumSizeHint().width(), 4000);
  // The audit row and its tooltip: plain text, with the markup escaped in the tooltip.
  const QTreeWidgetItem* audit = view.auditTree()->topLevelItem(0);
  EXPECT_TRUE(audit->text(4).startsWith(QString::fromStdString(html)));
  EXPECT_FALSE(audit->text(4).contains(QChar(0x202E)));
  EXPECT_TRUE(audit->toolTip(4).contains(QLatin1String("&lt;b&gt;bold&lt;/b&gt;")));
  EXPECT_FALSE(audit->toolTip(4).contains(QLatin1String("<img")));
}
