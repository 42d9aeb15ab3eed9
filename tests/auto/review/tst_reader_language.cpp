// The verdict is worded in the reader's language when it is shown, never stored translated:
// an operator working in French sees the verdict in French, the incident log stores the
// engine's English reason with its code and numbers, and a supervisor reading in English sees
// that incident in English (and the operator's own panel turns English with the language).
// With VIGIL_SCREENSHOT_DIR set, the test also saves the operator's window in French and
// English and the review screen in English there.
#include "analysis/analysis_run.h"
#include "analysis/incident_recorder.h"
#include "window/main_window.h"
#include "qt_test_application.h"
#include "review_window.h"
#include "temp_dir.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/widgets/review/incident_view.h"
#include "vigil/widgets/analysis/verdict_panel.h"
#include "vigil/widgets/analysis/verdict_wording.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QLocale>
#include <QPushButton>
#include <QTest>
#include <QThreadPool>
#include <QTranslator>

#include <memory>

namespace {

using namespace vigil::incidents;

vigil::gui::AnalysisResult knifeAnalysis(const vigil::ObjectClassifier* tree) {
  vigil::sim::SceneOptions options;
  options.kind = vigil::sim::SceneKind::Knife;
  options.seed = 4;
  const vigil::sim::RenderedSet rendered = vigil::sim::renderSet(options);
  vigil::gui::CapturedSet set;
  set.ambient = rendered.ambient;
  set.lit = rendered.lit;
  set.lights = rendered.sim.rig.lights;
  const auto& r = rendered.truth["roi"];
  const cv::Rect roi = vigil::operatorRectangle(cv::Rect(r[0], r[1], r[2], r[3]), rendered.ambient.size());
  return vigil::gui::analyseCapture(set, QRect(roi.x, roi.y, roi.width, roi.height), tree, vigil::Progress::none());
}

void saveIfAsked(QWidget& w, const char* name) {
  const QString dir = qEnvironmentVariable("VIGIL_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QTest::qWait(200);
  EXPECT_TRUE(w.grab().save(QDir(dir).filePath(QString::fromLatin1(name)))) << name;
}

TEST(ReaderLanguage, AFrenchOperatorsIncidentReadsInEnglish) {
  vigil::test::ensureApplication();
  QString problem;
  const auto tree = vigil::gui::loadObjectTree(&problem);
  ASSERT_TRUE(tree) << problem.toStdString();
  const vigil::gui::AnalysisResult result = knifeAnalysis(tree.get());
  ASSERT_TRUE(result.error.isEmpty()) << result.error.toStdString();
  ASSERT_TRUE(result.hasVerdict());
  ASSERT_EQ(result.analysis->verdict.label, vigil::VerdictLabel::Knife) << result.analysis->verdict.reason;

  // The operator works in French.
  QTranslator french;
  ASSERT_TRUE(french.load(QStringLiteral(":/i18n/vigil_fr.qm")));
  QCoreApplication::installTranslator(&french);
  QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
  vigil::gui::MainWindow window;
  window.setSavesSettingsOnClose(false);
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.showAnalysisResult(result);
  const vigil::widgets::VerdictPanel* panel = window.verdictPanel();
  EXPECT_EQ(panel->verdictText(), QStringLiteral("COUTEAU"));
  EXPECT_TRUE(panel->detailText().contains(QStringLiteral("plat comme une lame"))) << panel->detailText().toStdString();
  EXPECT_TRUE(panel->objectText().contains(QStringLiteral("couteau"))) << panel->objectText().toStdString();
  EXPECT_TRUE(panel->objectText().contains(QStringLiteral("une lame pour couper"))) << panel->objectText().toStdString();
  saveIfAsked(window, "operator-fr.png");

  // The incident stores the engine's English reason, its code and the object class.
  vigil::test::TempDir dir;
  auto store = std::make_shared<IncidentStore>(dir.file("log.db"));
  const Actor admin = store->bootstrapUser("root", Role::Admin, "admin password");
  store->addUser(admin, "sup", Role::Supervisor, "super password");
  store->addUser(admin, "opérateur", Role::Operator, "operator password");
  vigil::gui::IncidentContext context;
  context.camera = QStringLiteral("quai 1");
  const std::int64_t id =
      store->insert(store->login("opérateur", "operator password"), vigil::gui::makeIncident(result, context));
  const Actor sup = store->login("sup", "super password");
  const Incident stored = store->get(sup, id);
  EXPECT_EQ(stored.reason, result.analysis->verdict.reason);
  EXPECT_NE(stored.reason.find("flat like a blade"), std::string::npos) << stored.reason;
  EXPECT_NE(stored.analysisJson.find("\"reason_code\":\"decided\""), std::string::npos) << stored.analysisJson;

  // The supervisor reads in English: the same incident, worded in English.
  QCoreApplication::removeTranslator(&french);
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
  QThreadPool pool;
  pool.setMaxThreadCount(1);
  vigil::gui::ReviewWindow review(store, sup, &pool);
  review.resize(1400, 900);
  review.show();
  ASSERT_TRUE(vigil::test::waitUntil([&] {
    return review.incidentView()->incidentId() == id && review.incidentView()->noteButton()->isEnabled();
  }, 20000));
  const vigil::widgets::VerdictPanel* read = review.incidentView()->verdictPanel();
  EXPECT_EQ(read->verdictText(), QStringLiteral("KNIFE"));
  EXPECT_TRUE(read->detailText().contains(QStringLiteral("flat like a blade"))) << read->detailText().toStdString();
  EXPECT_FALSE(read->detailText().contains(QStringLiteral("lame"))) << read->detailText().toStdString();
  EXPECT_TRUE(read->objectText().contains(QStringLiteral("a blade for cutting"))) << read->objectText().toStdString();
  saveIfAsked(review, "review-en.png");

  // The operator's own panel follows the language too.
  EXPECT_EQ(panel->verdictText(), QStringLiteral("KNIFE"));
  EXPECT_TRUE(panel->detailText().contains(QStringLiteral("flat like a blade"))) << panel->detailText().toStdString();
  saveIfAsked(window, "operator-en.png");
}

}  // namespace

namespace {

// Every text of the engine's functionality table (thesis table 28) has its French: the
// widgets mark the engine's English for translation, and nothing the tree says stays English.
TEST(ReaderLanguage, TheWholeFunctionalityTableReadsInFrench) {
  vigil::test::ensureApplication();
  QTranslator french;
  ASSERT_TRUE(french.load(QStringLiteral(":/i18n/vigil_fr.qm")));
  QCoreApplication::installTranslator(&french);
  for (int c = 0; c < vigil::kObjectClassCount; ++c) {
    const auto cls = static_cast<vigil::ObjectClass>(c);
    const vigil::Functionality& f = vigil::functionalityOf(cls);
    EXPECT_NE(vigil::widgets::objectFunctionText(cls).toStdString(), f.function);
    const QStringList abnormal = vigil::widgets::abnormalBehaviourTexts(cls);
    ASSERT_EQ(static_cast<std::size_t>(abnormal.size()), f.abnormal.size());
    for (std::size_t i = 0; i < f.abnormal.size(); ++i)
      EXPECT_NE(abnormal[static_cast<int>(i)].toStdString(), f.abnormal[i]);
    for (const std::string& text : f.normal)
      EXPECT_NE(QCoreApplication::translate("vigil::Functionality", text.c_str()).toStdString(), text);
    EXPECT_NE(vigil::widgets::objectClassName(cls).toStdString(), vigil::toString(cls));
  }
  QCoreApplication::removeTranslator(&french);
}

}  // namespace
