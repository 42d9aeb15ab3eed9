// Raise incident: an analysis of the simulated knife scene goes into a real incident log
// (a temporary SQLite file) with its frames, maps and verdict, on the recorder's thread;
// the window offers it only with a logged-in user and an analysis not raised yet, and
// shows the id it got. Without a session nothing is written.
#include "analysis/analysis_run.h"
#include "analysis/incident_recorder.h"
#include "window/main_window.h"
#include "workstation.h"
#include "qt_test_application.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/hw/sim/sim_scene.h"
#include "vigil/widgets/analysis/verdict_panel.h"

#include <gtest/gtest.h>

#include "vigil/record/analysis_record.h"
#include "vigil/vp/vp_detector.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <set>

#include "pg_test_server.h"
#include "vigil/incidents/spool.h"

namespace {

using vigil::gui::AnalysisResult;
using vigil::gui::IncidentRecorder;
namespace inc = vigil::incidents;

class IncidentRecorderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
  QTemporaryDir dir_;
  QString dbPath() const { return dir_.filePath(QStringLiteral("log/incidents.sqlite")); }
};

AnalysisResult knifeAnalysis() {
  vigil::sim::SceneOptions options;
  options.kind = vigil::sim::SceneKind::Knife;
  options.width = 320;
  options.height = 240;
  const vigil::sim::RenderedSet rendered = vigil::sim::renderSet(options);
  vigil::gui::CapturedSet set;
  set.ambient = rendered.ambient;
  set.lit = rendered.lit;
  set.lights = rendered.sim.rig.lights;
  set.focalPx = rendered.sim.camera.intrinsics().fx;
  const cv::Rect box = vigil::sim::visibleBox(rendered.buffers.objectId, rendered.sim.items.front().objectId);
  const QRect roi = QRect(box.x, box.y, box.width, box.height).adjusted(-6, -6, 6, 6) &
                    QRect(0, 0, options.width, options.height);
  QString problem;
  const auto tree = vigil::gui::loadObjectTree(&problem);
  EXPECT_TRUE(tree) << problem.toStdString();
  return vigil::gui::analyseCapture(set, roi, tree.get(), vigil::Progress::none());
}

TEST_F(IncidentRecorderTest, StoresTheFramesMapsAndVerdictAndReportsTheId) {
  const AnalysisResult analysis = knifeAnalysis();
  ASSERT_TRUE(analysis.error.isEmpty()) << analysis.error.toStdString();
  IncidentRecorder recorder;
  QSignalSpy raised(&recorder, &IncidentRecorder::raised);
  QSignalSpy failed(&recorder, &IncidentRecorder::failed);

  recorder.raise(analysis, {});
  ASSERT_EQ(failed.count(), 1);  // no session
  EXPECT_EQ(raised.count(), 0);

  QString error;
  ASSERT_TRUE(recorder.useDemoOperator(dbPath(), &error)) << error.toStdString();
  EXPECT_EQ(recorder.userName(), QStringLiteral("demo"));
  vigil::gui::IncidentContext context;
  context.camera = QStringLiteral("simulated station");
  recorder.raise(analysis, context);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return raised.count() + failed.count() > 1; }, 30000));
  ASSERT_EQ(raised.count(), 1) << failed.back().at(0).toString().toStdString();
  const qint64 id = raised.at(0).at(0).toLongLong();
  EXPECT_GT(id, 0);

  // Read back through a second connection, as the same demo operator.
  inc::IncidentStore store(dbPath().toStdString());
  const inc::Actor actor = store.login("demo", "vigil-demo-operator");
  const inc::Incident stored = store.get(actor, id, true);
  EXPECT_EQ(stored.summary.camera, "simulated station");
  EXPECT_EQ(stored.summary.operatorName, "demo");
  EXPECT_EQ(stored.roi, cv::Rect(analysis.roi.x(), analysis.roi.y(), analysis.roi.width(), analysis.roi.height()));
  EXPECT_EQ(stored.summary.verdict, vigil::toString(analysis.analysis->verdict.label));
  // The VPs and clusters of the analysed frame itself.
  EXPECT_EQ(stored.vpsJson, vigil::vanishingPointsJson(vigil::detectVanishingPoints(analysis.capture.ambient).vps));
  EXPECT_NE(stored.clustersJson, "[]");
  // The engine's account: English reason, its code, the object class of the tree.
  const vigil::VerdictAccount account = vigil::parseAnalysisJson(stored.analysisJson);
  EXPECT_EQ(account.reasonCode, analysis.analysis->verdict.reasonCode);
  EXPECT_EQ(account.reason, analysis.analysis->verdict.reason);
  ASSERT_TRUE(account.objectClass.has_value());
  EXPECT_EQ(*account.objectClass, analysis.analysis->object->objectClass);
  std::set<std::string> names;
  for (const inc::EvidenceBlob& blob : stored.evidence) names.insert(blob.name);
  for (const char* name : {"ambient", "light1", "light2", "nx", "nz", "albedo", "mask"})
    EXPECT_TRUE(names.count(name)) << name;
  for (const inc::EvidenceBlob& blob : stored.evidence)
    if (blob.name == "nx") {
      const cv::Mat nx = blob.decode();
      EXPECT_EQ(cv::norm(nx, analysis.map.nx, cv::NORM_INF), 0.0);  // lossless
    }
}

TEST_F(IncidentRecorderTest, TheWindowOffersItOnceWithAUserAndShowsTheId) {
  vigil::gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  IncidentRecorder recorder;
  vigil::gui::connectIncidents(window, recorder);
  vigil::widgets::StationInfo station;  // the camera an incident is filed under
  station.sourceName = QStringLiteral("sim-station-1");
  station.lightCount = 2;
  window.showStation(station);
  QAction* raise = window.raiseIncidentAction();
  EXPECT_FALSE(raise->isEnabled());

  const AnalysisResult result = knifeAnalysis();
  ASSERT_TRUE(result.hasVerdict()) << result.error.toStdString();
  window.showAnalysisResult(result);
  EXPECT_FALSE(raise->isEnabled());  // nobody logged in

  QString error;
  ASSERT_TRUE(recorder.useDemoOperator(dbPath(), &error)) << error.toStdString();
  EXPECT_TRUE(raise->isEnabled());
  QSignalSpy requested(&window, &vigil::gui::MainWindow::incidentRequested);
  QSignalSpy raised(&recorder, &IncidentRecorder::raised);
  QSignalSpy failed(&recorder, &IncidentRecorder::failed);
  raise->trigger();
  EXPECT_EQ(requested.count(), 1);
  EXPECT_FALSE(raise->isEnabled());  // storing
  ASSERT_TRUE(vigil::test::waitUntil([&] { return raised.count() + failed.count() == 1; }, 30000));
  ASSERT_EQ(failed.count(), 0) << failed.at(0).at(0).toString().toStdString();
  const qint64 id = raised.at(0).at(0).toLongLong();
  EXPECT_EQ(window.lastIncidentId(), id);
  EXPECT_TRUE(window.verdictPanel()->incidentText().contains(QString::number(id)));
  EXPECT_FALSE(raise->isEnabled());  // this analysis is raised

  window.showAnalysisResult(result);  // a new analysis can be raised again
  EXPECT_TRUE(raise->isEnabled());
  EXPECT_TRUE(window.verdictPanel()->incidentText().isEmpty());
  recorder.clearSession();
  EXPECT_FALSE(raise->isEnabled());
}

}  // namespace

// Issue 15: the server goes away mid-session; the incident is kept in the local spool (as the
// same user, whose login the spool adopts) and nothing is lost. Last in this program: it
// stops the test server.
TEST_F(IncidentRecorderTest, AnIncidentRaisedWhileTheServerIsAwayGoesToTheSpool) {
  const AnalysisResult analysis = knifeAnalysis();
  ASSERT_TRUE(analysis.error.isEmpty()) << analysis.error.toStdString();
  const std::string log = vigil::test::PgTestServer::instance().createDatabase();
  QFile::remove(IncidentRecorder::spoolPath());
  IncidentRecorder recorder;
  QString error;
  ASSERT_TRUE(recorder.useDemoOperator(QString::fromStdString(log), &error)) << error.toStdString();
  {
    // What the workstation's online login does: the users into the spool.
    inc::IncidentStore server(log);
    QDir().mkpath(QFileInfo(IncidentRecorder::spoolPath()).absolutePath());
    inc::IncidentStore spool(IncidentRecorder::spoolPath().toStdString());
    inc::refreshSpoolUsers(server, spool);
  }
  QSignalSpy raised(&recorder, &IncidentRecorder::raised);
  QSignalSpy spooled(&recorder, &IncidentRecorder::spooled);
  QSignalSpy failed(&recorder, &IncidentRecorder::failed);
  vigil::test::PgTestServer::instance().stop();  // the server goes away
  vigil::gui::IncidentContext context;
  context.camera = QStringLiteral("simulated station");
  recorder.raise(analysis, context);
  ASSERT_TRUE(vigil::test::waitUntil([&] { return raised.count() + failed.count() > 0; }, 60000));
  ASSERT_EQ(failed.count(), 0) << failed.front().at(0).toString().toStdString();
  ASSERT_EQ(spooled.count(), 1);
  inc::IncidentStore spool(IncidentRecorder::spoolPath().toStdString());
  const inc::Actor demo = spool.login("demo", "vigil-demo-operator");
  EXPECT_EQ(spool.get(demo, spooled.front().at(0).toLongLong(), false).summary.operatorName, "demo");
  EXPECT_TRUE(spool.verify().ok());
}
