// Core types: homogeneous vanishing points, lights, the all-or-nothing output folder.
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/core/light.h"
#include "vigil/core/output_folder.h"
#include "vigil/core/progress.h"
#include "vigil/core/vanishing_point.h"

namespace vigil {
namespace {

TEST(VanishingPoint, FinitePointsAreDehomogenised) {
  const auto vp = VanishingPoint::fromHomogeneous({200.0, -50.0, 0.5}, VpLabel::Tracks);
  EXPECT_EQ(vp.w, 1.0);
  EXPECT_DOUBLE_EQ(vp.x, 400.0);
  EXPECT_DOUBLE_EQ(vp.y, -100.0);
  EXPECT_STREQ(toString(vp.label), "tracks");
}

TEST(VanishingPoint, ParallelLinesGiveADirectionNotHugeNumbers) {
  const auto vp = VanishingPoint::fromHomogeneous({-3.0, 4.0, 0.0}, VpLabel::Vertical);
  EXPECT_EQ(vp.w, 0.0);
  EXPECT_DOUBLE_EQ(vp.x, 0.6);  // sign fixed: first component positive
  EXPECT_DOUBLE_EQ(vp.y, -0.8);
  const auto almost = VanishingPoint::fromHomogeneous({1.0, 0.0, 1e-12}, VpLabel::Horizontal);
  EXPECT_EQ(almost.w, 0.0);
  EXPECT_TRUE(std::isfinite(almost.x));
  EXPECT_THROW(VanishingPoint::fromHomogeneous({0, 0, 0}, VpLabel::Other), InputError);
  EXPECT_THROW(VanishingPoint::fromHomogeneous({NAN, 0, 1}, VpLabel::Other), InputError);
}

TEST(LightSource, DirectionsAreUnitAndZeroIsRejected) {
  const auto l = LightSource::distant({3.0, 0.0, 4.0});
  EXPECT_DOUBLE_EQ(l.direction.norm(), 1.0);
  EXPECT_FALSE(l.isNear());
  EXPECT_THROW(LightSource::distant({0, 0, 0}), InputError);
  const auto n = LightSource::near({1.0, 0.0, 0.0}, {0.0, 0.0, -2.0});
  EXPECT_TRUE(n.isNear());
  EXPECT_NEAR(n.direction.dot(Eigen::Vector3d(1, 0, 2).normalized()), 1.0, 1e-12);
  EXPECT_THROW(LightSource::near({0, 0, -2.0}, {0.0, 0.0, -2.0}), InputError);
  // Huge but finite (a fuzzed --light pos:.55E253,550,0): still a unit direction, not zero.
  const auto far = LightSource::near({0.55e253, 550.0, 0.0}, {0.0, 0.0, -2.0});
  EXPECT_NEAR(far.direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(far.direction.x(), 1.0, 1e-12);
  EXPECT_NEAR(LightSource::distant({1e300, 1e300, 0.0}).direction.x(), std::sqrt(0.5), 1e-12);
  EXPECT_THROW(LightSource::distant({1.0, std::nan(""), 0.0}), InputError);
}

TEST(OutputFolder, CommitMovesFilesInAndRemovesTheStaging) {
  test::TempDir dir;
  {
    OutputFolder out(dir.file("a"));
    out.writeText("x.txt", "hello");
    out.writeImage("y.png", cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
    out.commit();
  }
  EXPECT_TRUE(std::filesystem::exists(dir.file("a/x.txt")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("a/y.png")));
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("a"))) (void)e, ++entries;
  EXPECT_EQ(entries, 2);
}

TEST(OutputFolder, WithoutCommitNothingIsLeft) {
  test::TempDir dir;
  {
    OutputFolder out(dir.file("b"));
    out.writeText("x.txt", "hello");
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("b")));
  std::filesystem::create_directory(dir.file("c"));
  {
    OutputFolder out(dir.file("c"));
    out.writeText("x.txt", "hello");
  }
  EXPECT_TRUE(std::filesystem::exists(dir.file("c")));  // it was there before: kept, empty
  EXPECT_TRUE(std::filesystem::is_empty(dir.file("c")));
}

TEST(OutputFolder, UnwritablePlacesAreOutputErrors) {
  test::TempDir dir;
  std::ofstream(dir.file("f")) << "x";
  EXPECT_THROW(OutputFolder(dir.file("f")), OutputError);
  EXPECT_THROW(OutputFolder(dir.file("f/g")), OutputError);
  EXPECT_THROW(OutputFolder(""), OutputError);
  OutputFolder out(dir.file("h"));
  EXPECT_THROW(out.writeImage("bad.png", cv::Mat()), OutputError);
}

TEST(Progress, CancelIsSeenAndThrows) {
  CancellableProgress p;
  EXPECT_NO_THROW(p.checkCancelled());
  p.cancel();
  EXPECT_THROW(p.checkCancelled(), Cancelled);
  EXPECT_FALSE(Progress::none().cancelled());
}

}  // namespace
}  // namespace vigil
