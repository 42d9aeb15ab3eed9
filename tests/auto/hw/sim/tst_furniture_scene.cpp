// The furniture scene: a shelter, a dustbin and a bench of the right sizes (measured from the
// rendered depth, not from the builder's numbers), the chosen target in the middle of the
// frame, whole, lit by the rig, at 3-15 m; the option checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"

namespace vigil::sim {
namespace {

struct Extent {
  double top = 0.0;        // highest visible point above the floor, m
  double footprint = 0.0;  // widest horizontal distance between two visible points, m
  double distance = 0.0;   // median horizontal distance from the camera, m
  int pixels = 0;
};

// The world points of an object's visible pixels, from the depth buffer.
Extent measure(const RenderedSet& set, int id) {
  std::vector<Eigen::Vector3d> points;
  const PinholeCamera& cam = set.sim.camera;
  for (int y = 0; y < set.buffers.objectId.rows; ++y)
    for (int x = 0; x < set.buffers.objectId.cols; ++x)
      if (set.buffers.objectId.at<std::uint8_t>(y, x) == id)
        points.push_back(cam.centre() + set.buffers.depth.at<float>(y, x) * cam.rayDirection(x, y));
  Extent e;
  e.pixels = static_cast<int>(points.size());
  if (points.empty()) return e;
  std::vector<double> distances;
  for (const Eigen::Vector3d& p : points) {
    e.top = std::max(e.top, p.z());
    distances.push_back((p - cam.centre()).head<2>().norm());
  }
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  e.distance = distances[distances.size() / 2];
  // Widest pair over a subsample (the footprint's diameter).
  const size_t step = std::max<size_t>(1, points.size() / 600);
  for (size_t i = 0; i < points.size(); i += step)
    for (size_t j = i + step; j < points.size(); j += step)
      e.footprint = std::max(e.footprint, (points[i] - points[j]).head<2>().norm());
  return e;
}

TEST(FurnitureScene, EachTargetHasItsSizeAndIsWholeLitAndCentred) {
  for (const char* target : {"bench", "shelter", "dustbin"}) {
    for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
      SceneOptions o;
      o.kind = SceneKind::Furniture;
      o.seed = seed;
      o.item = target;
      o.width = 640, o.height = 480;
      const RenderedSet set = renderSet(o);
      const std::string what = std::string(target) + " seed " + std::to_string(seed);
      ASSERT_EQ(set.sim.items.size(), 3u) << what;
      EXPECT_EQ(set.truth.at("label"), target) << what;
      std::set<std::string> labels;
      for (const ItemTruth& t : set.sim.items) {
        labels.insert(t.label);
        EXPECT_EQ(set.sim.scene.objectName(t.objectId), t.label) << what;
      }
      EXPECT_EQ(labels, (std::set<std::string>{"bench", "shelter", "dustbin"})) << what;

      const int id = set.sim.items[0].objectId;
      const Extent e = measure(set, id);
      EXPECT_GT(e.pixels, 300) << what;
      EXPECT_GE(e.distance, 2.5) << what;
      EXPECT_LE(e.distance, 16.0) << what;
      const std::string t = target;
      if (t == "dustbin") {
        EXPECT_GT(e.top, 0.78) << what;
        EXPECT_LT(e.top, 1.02) << what;
        EXPECT_GT(e.footprint, 0.35) << what;
        EXPECT_LT(e.footprint, 0.66) << what;
      } else if (t == "shelter") {
        EXPECT_GT(e.top, 2.3) << what;
        EXPECT_LT(e.top, 2.75) << what;
        EXPECT_GT(e.footprint, 2.6) << what;
      } else {
        EXPECT_GT(e.top, 0.9) << what;
        EXPECT_LT(e.top, 1.0) << what;
        EXPECT_GT(e.footprint, 1.45) << what;
        EXPECT_LT(e.footprint, 2.2) << what;
      }
      // Whole in the frame (its box touches no border) and near the middle.
      const cv::Rect box = visibleBox(set.buffers.objectId, id);
      EXPECT_GT(box.x, 0) << what;
      EXPECT_GT(box.y, 0) << what;
      EXPECT_LT(box.br().x, o.width) << what;
      EXPECT_LT(box.br().y, o.height) << what;
      const cv::Point middle = (box.tl() + box.br()) / 2;
      EXPECT_LT(std::abs(middle.x - o.width / 2), o.width / 6) << what;
      // Each light (aimed at the target) brightens it to at least twice the ambient frame.
      const cv::Mat mask = set.buffers.objectId == id;
      const double ambient = cv::mean(set.ambient, mask)[1];
      for (const cv::Mat& lit : set.lit) EXPECT_GT(cv::mean(lit, mask)[1], 2.0 * ambient + 1.0) << what;
    }
  }
}

TEST(FurnitureScene, SameSeedSameSceneAndTheTargetFollowsTheSeed) {
  SceneOptions o;
  o.kind = SceneKind::Furniture;
  o.width = 160, o.height = 120;
  const RenderedSet a = renderSet(o), b = renderSet(o);
  EXPECT_EQ(cv::countNonZero(a.lit[0].reshape(1) != b.lit[0].reshape(1)), 0);
  EXPECT_EQ(a.truth.dump(), b.truth.dump());
  std::set<std::string> targets;
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    o.seed = seed;
    targets.insert(buildScene(o).items.at(0).label);
  }
  EXPECT_EQ(targets.size(), 3u) << "an unset target is drawn from the seed";
}

TEST(FurnitureScene, BadTargetIsRejectedWithTheChoices) {
  EXPECT_EQ(sceneKindFromString("furniture"), SceneKind::Furniture);
  EXPECT_STREQ(toString(SceneKind::Furniture), "furniture");
  SceneOptions o;
  o.kind = SceneKind::Furniture;
  o.item = "knife";
  try {
    buildScene(o);
    ADD_FAILURE() << "a knife is no furniture";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bench, shelter, dustbin"), std::string::npos) << e.what();
  }
  o.kind = SceneKind::Station;
  o.item = "bench";
  EXPECT_THROW(buildScene(o), InputError);
}

}  // namespace
}  // namespace vigil::sim
