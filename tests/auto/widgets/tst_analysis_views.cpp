// The analysis views: false colour maps values onto its scales (invalid pixels dark), the
// NormalMapView shows one panel per map of an engine NormalMap, and the VerdictPanel shows
// the verdict in its colour, or says plainly that no classifier is built in.
#include "qt_test_application.h"
#include "vigil/widgets/common/false_colour.h"
#include "vigil/widgets/analysis/distance_chart.h"
#include "vigil/widgets/analysis/normal_map_view.h"
#include "vigil/widgets/analysis/profile_chart.h"
#include "vigil/widgets/analysis/verdict_panel.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QBarSet>
#include <QChartView>
#include <QHorizontalBarSeries>
#include <QLineSeries>

#include <cstdlib>

namespace {

using namespace vigil::widgets;

class AnalysisViewsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
};

TEST_F(AnalysisViewsTest, FalseColourFollowsTheScaleAndMasksInvalidPixels) {
  cv::Mat values(1, 4, CV_32F);
  values.at<float>(0, 0) = -1.0f;
  values.at<float>(0, 1) = 0.0f;
  values.at<float>(0, 2) = 1.0f;
  values.at<float>(0, 3) = 5.0f;  // clamped to the top
  cv::Mat mask(1, 4, CV_8U, cv::Scalar(255));
  QImage image = falseColour(values, mask, ColourScale::Diverging, -1.0, 1.0);
  ASSERT_EQ(image.size(), QSize(4, 1));
  EXPECT_EQ(QColor(image.pixel(0, 0)), scaleColour(ColourScale::Diverging, 0.0));
  EXPECT_LT(std::abs(qGreen(image.pixel(1, 0)) - scaleColour(ColourScale::Diverging, 0.5).green()), 3);
  EXPECT_EQ(QColor(image.pixel(2, 0)), scaleColour(ColourScale::Diverging, 1.0));
  EXPECT_EQ(image.pixel(3, 0), image.pixel(2, 0));
  // Blue at -1, near white at 0, red at +1.
  EXPECT_GT(qBlue(image.pixel(0, 0)), qRed(image.pixel(0, 0)));
  EXPECT_GT(qGray(image.pixel(1, 0)), 240);
  EXPECT_GT(qRed(image.pixel(2, 0)), qBlue(image.pixel(2, 0)));

  mask.at<uchar>(0, 1) = 0;
  image = falseColour(values, mask, ColourScale::Grey, 0.0, 1.0);
  EXPECT_EQ(QColor(image.pixel(1, 0)), kInvalidColour);
  EXPECT_TRUE(falseColour(cv::Mat(2, 2, CV_8U), {}, ColourScale::Grey, 0, 1).isNull());
  EXPECT_TRUE(falseColour(values, cv::Mat(2, 2, CV_8U), ColourScale::Grey, 0, 1).isNull());
}

vigil::NormalMap twoLightMap() {
  vigil::NormalMap map;
  map.nx = cv::Mat(30, 20, CV_32F, cv::Scalar(-0.6f));
  map.nz = cv::Mat(30, 20, CV_32F, cv::Scalar(0.8f));
  map.albedo = cv::Mat(30, 20, CV_32F, cv::Scalar(0.5f));
  map.mask = cv::Mat(30, 20, CV_8U, cv::Scalar(255));
  map.mask(cv::Rect(0, 0, 5, 5)).setTo(0);
  return map;
}

TEST_F(AnalysisViewsTest, NormalMapViewShowsOnePanelPerMap) {
  NormalMapView view;
  view.resize(720, 260);
  EXPECT_FALSE(view.hasMaps());
  EXPECT_EQ(view.panelCount(), 0);
  EXPECT_FALSE(view.placeholder().isEmpty());

  view.setNormalMap(twoLightMap());
  ASSERT_EQ(view.panelCount(), 3);
  EXPECT_TRUE(view.panelTitle(0).startsWith(QStringLiteral("N_x")));
  EXPECT_TRUE(view.panelTitle(1).startsWith(QStringLiteral("N_z")));
  EXPECT_EQ(view.panelImage(0).size(), QSize(20, 30));
  const QColor expected = scaleColour(ColourScale::Diverging, 0.2);  // -0.6 on [-1, 1]
  const QColor shown(view.panelImage(0).pixel(10, 10));
  EXPECT_LE(std::abs(shown.red() - expected.red()) + std::abs(shown.blue() - expected.blue()), 4);
  EXPECT_EQ(QColor(view.panelImage(0).pixel(1, 1)), kInvalidColour);
  EXPECT_FALSE(view.grab().isNull());

  vigil::NormalMap full = twoLightMap();
  full.ny = cv::Mat(30, 20, CV_32F, cv::Scalar(0.0f));
  view.setNormalMap(full);
  EXPECT_EQ(view.panelCount(), 4);
  view.clear();
  EXPECT_EQ(view.panelCount(), 0);
}

TEST_F(AnalysisViewsTest, VerdictPanelNeverFakesAVerdict) {
  VerdictPanel panel;
  panel.showPending();
  EXPECT_NE(panel.verdictText(), QStringLiteral("KNIFE"));
  panel.showFailure(QStringLiteral("the lights did not switch"));
  EXPECT_EQ(panel.state(), VerdictPanel::State::Failed);
  EXPECT_NE(panel.verdictText(), QStringLiteral("KNIFE"));

  vigil::VerdictAccount v;
  v.label = vigil::VerdictLabel::Umbrella;
  v.confidence = 0.82;
  v.reasonCode = vigil::VerdictReason::Decided;
  v.shape = vigil::ShapeKind::HalfCylinder;
  panel.showVerdict(v, {{QStringLiteral("half-cylinder"), 0.01}});
  EXPECT_EQ(panel.verdictText(), QStringLiteral("UMBRELLA"));
  EXPECT_EQ(panel.verdictColour(), VerdictPanel::colourFor(vigil::VerdictLabel::Umbrella));
  EXPECT_TRUE(panel.detailText().contains(QStringLiteral("82")));
  EXPECT_TRUE(panel.detailText().contains(QStringLiteral("rounded")));
  EXPECT_NE(VerdictPanel::colourFor(vigil::VerdictLabel::Knife),
            VerdictPanel::colourFor(vigil::VerdictLabel::Uncertain));
  // Without the tree's answer the object line says why; with it, the class and its use.
  EXPECT_TRUE(panel.objectText().isEmpty());
  panel.showVerdict(v, {}, QStringLiteral("no object tree found"));
  EXPECT_TRUE(panel.objectText().contains(QStringLiteral("no object tree found")));
  v.objectClass = vigil::ObjectClass::Umbrella;
  v.objectConfidence = 0.9;
  panel.showVerdict(v);
  EXPECT_TRUE(panel.objectText().contains(QStringLiteral("umbrella"))) << panel.objectText().toStdString();
  EXPECT_TRUE(panel.objectText().contains(QStringLiteral("protection from rain")));
  EXPECT_TRUE(panel.objectText().contains(QStringLiteral("brandished")));
  // An item that was not measured gets no class, and the panel says why.
  vigil::VerdictAccount unmeasured;
  unmeasured.reasonCode = vigil::VerdictReason::TooFewValid;
  panel.showVerdict(unmeasured);
  EXPECT_TRUE(panel.objectText().contains(QStringLiteral("not classified"))) << panel.objectText().toStdString();
}

// The verdict says where the item's distance came from: the depth with its distance, or the
// geometry used instead and why the depth frame was set aside.
TEST_F(AnalysisViewsTest, VerdictPanelSaysDistanceFromDepthOrWhyNot) {
  VerdictPanel panel;
  vigil::VerdictAccount v;
  v.label = vigil::VerdictLabel::Knife;
  v.confidence = 0.9;
  v.reasonCode = vigil::VerdictReason::Decided;
  v.geometry = vigil::GeometrySource::Depth;
  v.depthDistanceM = 2.414;
  panel.showVerdict(v);
  EXPECT_TRUE(panel.detailText().contains(QStringLiteral("Distance from depth: 2.41 m"))) << panel.detailText().toStdString();
  v.geometry = vigil::GeometrySource::LightsAim;
  v.depthDistanceM = 0;
  v.depthFallback = vigil::DepthFallback::NoValidDepth;
  panel.showVerdict(v);
  EXPECT_TRUE(panel.detailText().contains(QStringLiteral("lights' aim"))) << panel.detailText().toStdString();
  EXPECT_TRUE(panel.detailText().contains(QStringLiteral("Depth not used: no valid depth on the region")));
  EXPECT_FALSE(panel.detailText().contains(QStringLiteral("Distance from depth")));
}

// The profile chart draws the measured curve and one dashed curve per template on both charts,
// and says so when the engine gave no profile.
TEST_F(AnalysisViewsTest, ProfileChartDrawsMeasuredAndTemplates) {
  VerdictPanel panel;
  panel.show();  // the "none" text is reported while it is visible
  ProfileChart* chart = panel.profileChart();
  chart->showNone(QStringLiteral("no item found"));
  EXPECT_FALSE(chart->hasProfiles());
  EXPECT_EQ(chart->noneText(), QStringLiteral("no item found"));

  ProfileSet set;
  for (int i = 0; i < 10; ++i) {
    const double t = -0.9 + 0.2 * i;
    set.measuredNx.append({t, 0.02});
    set.measuredNz.append({t, 0.99});
    for (const char* name : {"half-cylinder", "prism", "cuboid"}) {
      set.templateNx[QString::fromLatin1(name)].append({t, t});
      set.templateNz[QString::fromLatin1(name)].append({t, 1.0});
    }
  }
  panel.setProfiles(set);
  EXPECT_TRUE(chart->hasProfiles());
  EXPECT_EQ(chart->seriesCount(0), 4);
  EXPECT_EQ(chart->seriesCount(1), 4);
  EXPECT_TRUE(chart->noneText().isEmpty());
}

// A new verdict on the same templates changes the bars in place: the same series, the new
// values, the new best highlighted; other templates draw the chart anew.
TEST_F(AnalysisViewsTest, DistanceChartChangesItsBarsInPlace) {
  DistanceChart chart;
  const QMap<QString, double> first{{QStringLiteral("cuboid"), 0.4}, {QStringLiteral("half-cylinder"), 0.1},
                                    {QStringLiteral("prism"), 0.3}};
  chart.setDistances(first);
  ASSERT_EQ(chart.chart()->series().size(), 1);
  const QAbstractSeries* drawn = chart.chart()->series().front();
  EXPECT_EQ(chart.bestTemplate(), QStringLiteral("half-cylinder"));

  const QMap<QString, double> second{{QStringLiteral("cuboid"), 0.05}, {QStringLiteral("half-cylinder"), 0.6},
                                     {QStringLiteral("prism"), 0.2}};
  chart.setDistances(second);
  ASSERT_EQ(chart.chart()->series().size(), 1);
  EXPECT_EQ(chart.chart()->series().front(), drawn);
  EXPECT_EQ(chart.bestTemplate(), QStringLiteral("cuboid"));
  const auto* bars = qobject_cast<const QHorizontalBarSeries*>(drawn);
  ASSERT_NE(bars, nullptr);
  ASSERT_EQ(bars->count(), 2);
  const QBarSet* others = bars->barSets()[0];
  const QBarSet* best = bars->barSets()[1];
  // The categories in the map's order: cuboid, half-cylinder, prism.
  EXPECT_DOUBLE_EQ(best->at(0), 0.05);
  EXPECT_DOUBLE_EQ(others->at(0), 0.0);
  EXPECT_DOUBLE_EQ(best->at(1), 0.0);
  EXPECT_DOUBLE_EQ(others->at(1), 0.6);
  EXPECT_DOUBLE_EQ(others->at(2), 0.2);

  chart.setDistances({{QStringLiteral("cuboid"), 0.2}, {QStringLiteral("prism"), 0.1}});
  ASSERT_EQ(chart.chart()->series().size(), 1);
  EXPECT_EQ(qobject_cast<const QHorizontalBarSeries*>(chart.chart()->series().front())->barSets()[0]->count(), 2);
  chart.setDistances({});
  EXPECT_TRUE(chart.chart()->series().isEmpty());
}

// A new profile with the same templates moves the curves' points; the curves stay.
TEST_F(AnalysisViewsTest, ProfileChartMovesItsCurvesInPlace) {
  ProfileChart chart;
  auto profile = [](double level) {
    ProfileSet set;
    for (int i = 0; i < 5; ++i) {
      const double t = -0.8 + 0.4 * i;
      set.measuredNx.append({t, level});
      set.measuredNz.append({t, 1.0 - level});
      for (const char* name : {"half-cylinder", "prism"}) {
        set.templateNx[QString::fromLatin1(name)].append({t, t * level});
        set.templateNz[QString::fromLatin1(name)].append({t, 0.5});
      }
    }
    return set;
  };
  chart.setProfiles(profile(0.1));
  const QList<QChartView*> views = chart.findChildren<QChartView*>();
  ASSERT_EQ(views.size(), 2);
  const QList<QAbstractSeries*> before = views[0]->chart()->series();
  ASSERT_EQ(before.size(), 3);

  chart.setProfiles(profile(0.4));
  EXPECT_EQ(views[0]->chart()->series(), before);
  const auto* measured = qobject_cast<const QLineSeries*>(views[0]->chart()->series().back());
  ASSERT_NE(measured, nullptr);
  ASSERT_EQ(measured->count(), 5);
  EXPECT_DOUBLE_EQ(measured->at(2).y(), 0.4);
  const auto* measuredNz = qobject_cast<const QLineSeries*>(views[1]->chart()->series().back());
  ASSERT_NE(measuredNz, nullptr);
  EXPECT_DOUBLE_EQ(measuredNz->at(2).y(), 0.6);
  const auto* prism = qobject_cast<const QLineSeries*>(views[0]->chart()->series()[1]);
  ASSERT_NE(prism, nullptr);
  EXPECT_DOUBLE_EQ(prism->at(0).y(), -0.8 * 0.4);

  ProfileSet three = profile(0.2);
  three.templateNx[QStringLiteral("cuboid")] = three.measuredNx;
  three.templateNz[QStringLiteral("cuboid")] = three.measuredNz;
  chart.setProfiles(three);
  EXPECT_EQ(chart.seriesCount(0), 4);
  EXPECT_EQ(chart.seriesCount(1), 4);
}

}  // namespace
