// The VP test bench's scenes: deterministic, two disjoint halves, exact truth (the horizon
// through the horizontal VPs, the labelled Manhattan directions orthogonal with the scene's
// focal length), the variety the bench promises, and edges in the image where the truth
// says they run.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <set>

#include "vigil/core/error.h"
#include "vigil/vp/vp_bench_scenes.h"

namespace vigil {
namespace {

Eigen::Vector3d ray(const VanishingPoint& v, const VpBenchScene& s) {
  return Eigen::Vector3d((v.x - s.cx * v.w) / s.focal, (v.y - s.cy * v.w) / s.focal, v.w).normalized();
}

TEST(VpBenchScenes, DeterministicAndTheHalvesDiffer) {
  const VpBenchScene a = makeVpBenchScene(VpBenchHalf::Tuning, 3, 320, 240);
  const VpBenchScene b = makeVpBenchScene(VpBenchHalf::Tuning, 3, 320, 240);
  const VpBenchScene c = makeVpBenchScene(VpBenchHalf::HeldBack, 3, 320, 240);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.focal, b.focal);
  EXPECT_NE(a.focal, c.focal);
  EXPECT_THROW(makeVpBenchScene(VpBenchHalf::Tuning, -1), InputError);
  EXPECT_THROW(makeVpBenchScene(VpBenchHalf::Tuning, 0, 100, 80), InputError);
}

TEST(VpBenchScenes, TruthIsExactAndTheRangesAreCovered) {
  std::set<std::string> renders;
  int clutter = 0, occluders = 0, sparse = 0, dark = 0, secondary = 0;
  double maxRoll = 0, maxPitch = 0, minF = 1e9, maxF = 0;
  for (int i = 0; i < 40; ++i) {
    const VpBenchScene s = makeVpBenchScene(VpBenchHalf::Tuning, i, 320, 240);
    ASSERT_EQ(s.image.size(), cv::Size(320, 240));
    ASSERT_EQ(s.image.type(), CV_8UC1);
    renders.insert(s.render);
    clutter += s.clutter, occluders += s.occluders, sparse += s.sparse, dark += s.dark;
    maxRoll = std::max(maxRoll, std::abs(s.rollDeg)), maxPitch = std::max(maxPitch, std::abs(s.pitchDeg));
    minF = std::min(minF, s.focal * 4), maxF = std::max(maxF, s.focal * 4);  // at 1280 px
    const VanishingPoint* t = nullptr;
    const VanishingPoint* h = nullptr;
    const VanishingPoint* v = nullptr;
    for (const VpBenchTruth& g : s.truth) {
      if (g.vp.label == VpLabel::Tracks) t = &g.vp;
      if (g.vp.label == VpLabel::Horizontal) h = &g.vp;
      if (g.vp.label == VpLabel::Vertical) v = &g.vp;
      if (g.vp.label == VpLabel::Other) ++secondary;
      EXPECT_GE(g.segments, 0);
    }
    ASSERT_TRUE(t && h && v) << i;
    EXPECT_NEAR(ray(*t, s).dot(ray(*h, s)), 0.0, 1e-9) << i;
    EXPECT_NEAR(ray(*t, s).dot(ray(*v, s)), 0.0, 1e-9) << i;
    // The horizon runs through the horizontal VPs (finite ones: on the line; at infinity:
    // along it).
    for (const VanishingPoint* p : {t, h}) {
      const double on = s.horizon.dot(Eigen::Vector3d(p->x, p->y, p->w));
      EXPECT_NEAR(on, 0.0, p->w == 1.0 ? 1e-6 * std::max(1.0, std::hypot(p->x, p->y)) : 1e-9) << i;
    }
  }
  EXPECT_EQ(renders.size(), 2u);
  EXPECT_GT(clutter, 5);
  EXPECT_GT(occluders, 5);
  EXPECT_GT(sparse, 3);
  EXPECT_GT(dark, 5);
  EXPECT_GT(secondary, 10);
  EXPECT_GT(maxRoll, 12.0);
  EXPECT_LE(maxRoll, 15.0);
  EXPECT_GT(maxPitch, 20.0);
  EXPECT_LE(maxPitch, 25.0);
  EXPECT_GE(minF, 600.0);
  EXPECT_LE(maxF, 2000.0);
}

// The long edges of a clean line-only render run to the truth's VPs: of the LSD segments
// longer than 80 px, more than 90 % point at one of them within 1°.
TEST(VpBenchScenes, EdgesRunToTheTruth) {
  int scenes = 0;
  for (int i = 0; i < 40 && scenes < 3; ++i) {
    const VpBenchScene s = makeVpBenchScene(VpBenchHalf::Tuning, i);
    if (s.render != "lines" || s.clutter || s.dark) continue;
    ++scenes;
    cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
    std::vector<cv::Vec4f> segs;
    lsd->detect(s.image, segs);
    int longOnes = 0, explained = 0;
    for (const cv::Vec4f& g : segs) {
      const Eigen::Vector2d a(g[0], g[1]), b(g[2], g[3]);
      if ((b - a).norm() < 80) continue;
      ++longOnes;
      const Eigen::Vector2d mid = (a + b) / 2, dir = (b - a).normalized();
      for (const VpBenchTruth& t : s.truth) {
        const Eigen::Vector2d to = t.vp.w == 1.0 ? Eigen::Vector2d(t.vp.x, t.vp.y) - mid : Eigen::Vector2d(t.vp.x, t.vp.y);
        if (to.norm() > 0 && std::abs(dir.x() * to.y() - dir.y() * to.x()) / to.norm() < std::sin(1.0 * 3.14159265 / 180)) {
          ++explained;
          break;
        }
      }
    }
    ASSERT_GT(longOnes, 10) << i;
    EXPECT_GT(double(explained) / longOnes, 0.9) << i;
  }
  EXPECT_GE(scenes, 2);
}

}  // namespace
}  // namespace vigil
