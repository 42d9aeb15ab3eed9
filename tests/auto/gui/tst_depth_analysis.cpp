// Depth for the operator, through the real capture thread: a camera hung for its simulated
// Kinect-class sensor (commissioned from its own picture) gives the held item's distance from
// depth; a depth folder that goes away between two analyses is said and the colour analysis
// goes on with the lights' aim distance.
#include "analysis/analysis_run.h"
#include "analysis/analysis_scene.h"
#include "depth_station_fixture.h"
#include "station/live_station.h"
#include "qt_test_application.h"

#include "vigil/hw/sim/kinect_model.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/record/analysis_record.h"
#include "vigil/hw/station/simulated_station.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <opencv2/imgcodecs.hpp>

namespace vigil {
namespace {

using gui::AnalysisResult;
using gui::AnalysisRun;
using gui::LiveStation;

// Opens the station, finds the held item and analyses it: the result (or a failure).
AnalysisResult analyseHeldItem(LiveStation& station, AnalysisRun& analysis, QRect* itemOut = nullptr) {
  QRect item;
  bool opened = false;
  QObject guard;  // the connections end with this function
  QObject::connect(station.worker(), &gui::CaptureWorker::heldItemFound, &guard, [&](const QRect& box) { item = box; });
  QObject::connect(station.worker(), &gui::CaptureWorker::opened, &guard, [&] { opened = true; });
  station.start();
  EXPECT_TRUE(test::waitUntil([&] { return opened; }, 60000));
  QMetaObject::invokeMethod(station.worker(), &gui::CaptureWorker::findHeldItem, Qt::QueuedConnection);
  EXPECT_TRUE(test::waitUntil([&] { return !item.isNull(); }, 10000));
  if (itemOut) *itemOut = item;
  QSignalSpy finished(&analysis, &AnalysisRun::finished);
  QSignalSpy failed(&analysis, &AnalysisRun::failed);
  analysis.start(item.adjusted(-item.width() / 5, -item.height() / 5, item.width() / 5, item.height() / 5));
  EXPECT_TRUE(test::waitUntil([&] { return finished.count() + failed.count() > 0; }, 30000));
  if (finished.count() == 0) {
    AnalysisResult r;
    r.error = failed.count() > 0 ? failed.at(0).at(0).toString() : QStringLiteral("no result in time");
    return r;
  }
  return finished.at(0).at(0).value<AnalysisResult>();
}

TEST(DepthAnalysis, TheDepthSensorGivesTheItemsDistance) {
  test::ensureApplication();
  QTemporaryDir dir;
  hw::StationConfig config = test::commissionedStation();
  ASSERT_TRUE(config.cameras[0].calibration.has_value());
  test::recordDepth(config.cameras[0], dir.filePath(QStringLiteral("depth")), 2);
  LiveStation station(config);
  AnalysisRun analysis(station.worker());
  const AnalysisResult result = analyseHeldItem(station, analysis);
  station.stop();
  ASSERT_TRUE(result.error.isEmpty()) << result.error.toStdString();
  ASSERT_TRUE(result.hasVerdict());
  const RegionAnalysis& a = *result.analysis;
  ASSERT_TRUE(a.depth.used) << a.depth.problem;
  EXPECT_EQ(a.geometry, GeometrySource::Depth);
  ASSERT_TRUE(result.capture.depth.has_value());
  // The truth, read only to score: the held item's distance from the colour camera.
  hw::SimStationOptions o;
  o.scene.seed = 2;
  o.scene.width = 1280;
  o.scene.height = 960;
  const hw::SimStation truth(o);
  const double trueDistance = -truth.world().items.front().centre.z();
  EXPECT_NEAR(a.depth.distanceM, trueDistance, 0.05 * trueDistance) << "true " << trueDistance;
  EXPECT_NEAR(a.metresPerPixel, a.depth.distanceM / config.cameras[0].calibration->scaledTo(1280, 960).focalPx, 1e-9);

  // The 3D dock's scene: the depth's points on the region, around the item's distance, with
  // the normals as unit needles on them.
  const gui::AnalysisCloud cloud = gui::analysisCloud(result);
  EXPECT_EQ(cloud.source, gui::AnalysisPointsSource::Depth);
  ASSERT_GE(cloud.scene.points.size(), 10u);
  EXPECT_EQ(cloud.scene.points.size(), cloud.scene.colours.size());
  std::vector<float> depths;
  for (const auto& p : cloud.scene.points) depths.push_back(-p[2]);
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
  EXPECT_NEAR(depths[depths.size() / 2], a.depth.distanceM, 0.1 * a.depth.distanceM);
  ASSERT_GT(cloud.needles, 0);
  EXPECT_LE(cloud.needles, 200);
  EXPECT_EQ(static_cast<int>(cloud.scene.arrows.size()), cloud.needles);
  for (const auto& needle : cloud.scene.arrows) {
    const auto& d = needle.direction;
    EXPECT_NEAR(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0, 1e-4);
    EXPECT_GT(d[2], 0.0f);  // towards the camera
  }
}

TEST(DepthAnalysis, ADepthFolderThatGoesAwayIsSaidAndTheAnalysisGoesOn) {
  test::ensureApplication();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString folder = dir.filePath(QStringLiteral("depth"));
  hw::StationConfig config = test::commissionedStation();
  test::recordDepth(config.cameras[0], folder, 1);
  // The second frame is half the size the intrinsics say.
  ASSERT_TRUE(cv::imwrite(QDir(folder).filePath(QStringLiteral("d001.png")).toStdString(),
                          cv::Mat(240, 320, CV_16U, cv::Scalar(2000))));
  LiveStation station(config);
  AnalysisRun analysis(station.worker());
  QRect item;
  const AnalysisResult first = analyseHeldItem(station, analysis, &item);
  ASSERT_TRUE(first.error.isEmpty()) << first.error.toStdString();
  ASSERT_TRUE(first.analysis->depth.used) << first.analysis->depth.problem;
  auto again = [&]() -> AnalysisResult {
    QSignalSpy finished(&analysis, &AnalysisRun::finished);
    QSignalSpy failed(&analysis, &AnalysisRun::failed);
    analysis.start(item.adjusted(-4, -4, 4, 4));
    EXPECT_TRUE(test::waitUntil([&] { return finished.count() + failed.count() > 0; }, 30000));
    if (finished.count() == 0) return AnalysisResult{};
    return finished.at(0).at(0).value<AnalysisResult>();
  };
  // A frame of the wrong size: set aside, said, the colour analysis goes on.
  const AnalysisResult second = again();
  ASSERT_TRUE(second.hasVerdict());
  EXPECT_FALSE(second.analysis->depth.used);
  EXPECT_EQ(second.analysis->depth.fallback, DepthFallback::BadFrame);
  EXPECT_EQ(second.analysis->geometry, GeometrySource::LightsAim);
  // The sensor unplugged (its folder gone) before the third analysis.
  ASSERT_TRUE(QDir(folder).removeRecursively());
  const AnalysisResult third = again();
  station.stop();
  ASSERT_TRUE(third.hasVerdict());
  EXPECT_FALSE(third.analysis->depth.used);
  EXPECT_EQ(third.analysis->depth.fallback, DepthFallback::NoFrame);
  EXPECT_FALSE(third.analysis->depth.problem.empty());
  EXPECT_EQ(third.analysis->geometry, GeometrySource::LightsAim);
  // The verdict says so.
  EXPECT_TRUE(QString::fromStdString(analysisJson(*third.analysis)).contains(QStringLiteral("no-frame")));
  // Without depth the 3D dock puts the region on a plane facing the camera at the analysis'
  // distance (here the lights' aim), and says so.
  const gui::AnalysisCloud cloud = gui::analysisCloud(third);
  EXPECT_EQ(cloud.source, gui::AnalysisPointsSource::Plane);
  EXPECT_EQ(static_cast<int>(cloud.scene.points.size()), third.roi.width() * third.roi.height());
  EXPECT_NEAR(cloud.distanceM, config.cameras[0].aimDistanceM, 1e-6);
  for (const auto& p : cloud.scene.points) EXPECT_FLOAT_EQ(-p[2], static_cast<float>(cloud.distanceM));
  EXPECT_GT(cloud.needles, 0);
}

}  // namespace
}  // namespace vigil
