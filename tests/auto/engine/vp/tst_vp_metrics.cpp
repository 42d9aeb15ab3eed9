// The evaluation's scores: the thesis ratio (with points at infinity), angular errors, the
// horizon error and its AUC, and the ground-truth CSV reader.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/vp/vp_ground_truth.h"
#include "vigil/vp/vp_metrics.h"

namespace vigil {
namespace {

VanishingPoint P(double x, double y, double w = 1, VpLabel l = VpLabel::Horizontal) {
  return {x, y, w, l, 0};
}

TEST(VpMetrics, ThesisRatio) {
  EXPECT_NEAR(thesisRatio(P(110, 0), P(100, 0), 0, 0), 10.0 / 110.0, 1e-12);
  EXPECT_EQ(thesisRatio(P(1, 0, 0), P(5000, 0), 0, 0), 1.0);  // e at infinity: the limit
  EXPECT_TRUE(std::isinf(thesisRatio(P(5000, 0), P(1, 0, 0), 0, 0)));
  EXPECT_NEAR(thesisRatio(P(1, 0, 0), P(std::cos(0.01), std::sin(0.01), 0), 0, 0), std::sin(0.01), 1e-12);
  EXPECT_EQ(thesisRatio(P(0, 0), P(0, 0), 0, 0), 0.0);
}

TEST(VpMetrics, AngularError) {
  // (1000, 0) and (0, 0) with f = 1000 are 45° apart; a direction at infinity is 90°.
  EXPECT_NEAR(angularErrorDeg(P(1000, 0), P(0, 0), 1000, 0, 0), 45.0, 1e-9);
  EXPECT_NEAR(angularErrorDeg(P(1, 0, 0), P(0, 0), 1000, 0, 0), 90.0, 1e-9);
  EXPECT_NEAR(angularErrorDeg(P(-1, 0, 0), P(1, 0, 0), 1000, 0, 0), 0.0, 1e-6);
}

TEST(VpMetrics, HorizonErrorAndAuc) {
  // Two horizontal VPs on y = 100 in a 640×480 image; ground truth y = 112 at both ends.
  const std::vector<VanishingPoint> d = {P(0, 0, 1, VpLabel::Vertical), P(-500, 100), P(900, 100)};
  const auto e = horizonError(d, 112, 112, 640, 480);
  ASSERT_TRUE(e);
  EXPECT_NEAR(*e, 12.0 / 480.0, 1e-12);
  EXPECT_FALSE(horizonError({P(0, 5000, 1, VpLabel::Vertical)}, 0, 0, 640, 480));
  // One horizontal VP and a vertical one straight below the centre: a level horizon.
  const auto one = horizonError({P(319.5, 9000, 1, VpLabel::Vertical), P(2000, 50)}, 50, 50, 640, 480);
  ASSERT_TRUE(one);
  EXPECT_NEAR(*one, 0.0, 1e-9);
  EXPECT_NEAR(horizonAuc({0.0, 0.125, std::nullopt, 0.5}), (1.0 + 0.5 + 0 + 0) / 4, 1e-12);
  EXPECT_EQ(horizonAuc({}), 0.0);
  EXPECT_NEAR(percentile({3, 1, 2}, 50), 2.0, 1e-12);
}

TEST(VpGroundTruth, MissingColumnsAreNamed) {
  test::TempDir dir;
  const std::string path = (std::filesystem::path(dir.path()) / "gt.csv").string();
  std::ofstream(path) << "image,width,height,kind,vp_x,vp_y\n001.jpg,640,480,vertical,1,2\n";
  try {
    readVpGroundTruth(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vp_hx"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hor_y0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readVpGroundTruth(path + ".absent"), InputError);
  std::ofstream(path) << "image,width,height,kind,vp_hx,vp_hy,vp_hw,hor_y0,hor_yW\n"
                      << "a.jpg,640,480,vertical,0,1,0,10,12\n"
                      << "a.jpg,640,480,horizontal,0.6,0.8,0.001,10,12\n"
                      << "b.jpg,640,480,horizontal,x,0.8,0.001,10,12\n";
  EXPECT_THROW(readVpGroundTruth(path), InputError);  // "x" is not a number
}

TEST(VpGroundTruth, EurasianCities) {
  const std::filesystem::path csv = std::filesystem::path(VIGIL_SHARED_DATA) / "vp/ecd/ecd_gt.csv";
  if (!std::filesystem::exists(csv)) GTEST_SKIP() << "no " << csv << " (shared data absent)";
  const std::vector<GtImage> gt = readVpGroundTruth(csv.string());
  EXPECT_EQ(gt.size(), 103u);
  size_t vps = 0;
  for (const GtImage& g : gt) {
    vps += g.vps.size();
    int vertical = 0;
    for (const VanishingPoint& v : g.vps) vertical += v.label == VpLabel::Vertical ? 1 : 0;
    EXPECT_EQ(vertical, 1) << g.image;
    EXPECT_GE(g.vps.size(), 3u) << g.image;
  }
  EXPECT_EQ(vps, 449u);
}

}  // namespace
}  // namespace vigil
