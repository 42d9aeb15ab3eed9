// The simulated scenes' ground truth: unit normals, vanishing points that the rendered
// lines really converge on, item boxes, determinism, option checks, the written files.

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "mat_compare.h"
#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"

namespace vigil::sim {
namespace {

SceneOptions small(SceneKind kind, std::uint32_t seed = 1) {
  SceneOptions o;
  o.kind = kind;
  o.seed = seed;
  return o;
}

int idOf(const SimScene& s, const std::string& name) {
  for (const auto& o : s.scene.objects())
    if (o.name == name) return o.id;
  return -1;
}

TEST(StationTruth, NormalsAreUnitOnSurfacesAndZeroElsewhere) {
  for (SceneKind kind : {SceneKind::Board, SceneKind::Knife, SceneKind::Umbrella, SceneKind::Station}) {
    SceneOptions o = small(kind);
    o.width = 320, o.height = 240;
    const RenderedSet set = renderSet(o);
    int surfaces = 0;
    for (int y = 0; y < o.height; ++y) {
      for (int x = 0; x < o.width; ++x) {
        const cv::Vec3f n = set.buffers.normals.at<cv::Vec3f>(y, x);
        const double len = std::sqrt(n.dot(n));
        if (set.buffers.objectId.at<std::uint8_t>(y, x) == 0) {
          EXPECT_EQ(len, 0.0);
        } else {
          EXPECT_NEAR(len, 1.0, 1e-5);
          // A visible surface faces the camera: its normal points against the viewing ray.
          const Intrinsics& in = set.sim.camera.intrinsics();
          const Eigen::Vector3d ray((x - in.cx) / in.fx, -(y - in.cy) / in.fy, -1.0);
          EXPECT_LT(Eigen::Vector3d(n[0], n[1], n[2]).dot(ray), 1e-6);
          ++surfaces;
        }
      }
    }
    EXPECT_GT(surfaces, o.width * o.height / 2) << toString(kind);
  }
}

// Sub-pixel x of the edges of each run of `mask` pixels along a row: the midpoint between
// the last pixel outside and the first inside.
std::vector<std::pair<double, double>> runs(const cv::Mat& mask, int y) {
  std::vector<std::pair<double, double>> out;
  const auto* row = mask.ptr<std::uint8_t>(y);
  for (int x = 1; x < mask.cols; ++x) {
    if (row[x] && !row[x - 1]) out.emplace_back(x - 0.5, 0.0);
    if (!row[x] && row[x - 1] && !out.empty()) out.back().second = x - 0.5;
  }
  if (!out.empty() && out.back().second == 0.0) out.pop_back();  // runs off the image
  return out;
}

// Total least-squares line a·x + b·y + c = 0 through the points.
Eigen::Vector3d fitLine(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d n = eig.eigenvectors().col(0);
  return {n.x(), n.y(), -n.dot(mean)};
}

TEST(StationTruth, RailsAndBandConvergeOnTheTracksVanishingPoint) {
  for (std::uint32_t seed : {1u, 2u, 5u}) {
    SceneOptions o = small(SceneKind::Station, seed);
    o.noiseSigma = 0.0;
    const SimScene sim = buildScene(o);
    const GeometryBuffers b = renderGeometry(sim.scene, sim.camera, sim.rig);
    const VanishingPoint& vp = sim.vps.at(0);
    ASSERT_EQ(vp.label, VpLabel::Tracks);
    ASSERT_EQ(vp.w, 1.0);
    std::vector<Eigen::Vector3d> lines;
    // Rails: two runs per row; their four edges are four lines along the track.
    const cv::Mat rails = b.objectId == idOf(sim, "rail");
    std::vector<Eigen::Vector2d> edges[4];
    for (int y = 0; y < o.height; ++y) {
      const auto r = runs(rails, y);
      if (r.size() != 2 || r[0].second - r[0].first < 3 || r[1].second - r[1].first < 3) continue;
      edges[0].emplace_back(r[0].first, y), edges[1].emplace_back(r[0].second, y);
      edges[2].emplace_back(r[1].first, y), edges[3].emplace_back(r[1].second, y);
    }
    for (const auto& e : edges) {
      ASSERT_GT(e.size(), 100u) << "seed " << seed;
      lines.push_back(fitLine(e));
    }
    // The yellow band: one run per row, two edges.
    const cv::Mat band = b.objectId == idOf(sim, "yellow band");
    std::vector<Eigen::Vector2d> bandEdges[2];
    for (int y = 0; y < o.height; ++y) {
      const auto r = runs(band, y);
      if (r.size() != 1 || r[0].second - r[0].first < 3) continue;
      bandEdges[0].emplace_back(r[0].first, y), bandEdges[1].emplace_back(r[0].second, y);
    }
    for (const auto& e : bandEdges) {
      ASSERT_GT(e.size(), 100u);
      lines.push_back(fitLine(e));
    }
    // Least-squares intersection of the six normalised lines, and each line's distance.
    Eigen::MatrixXd a(lines.size(), 2);
    Eigen::VectorXd rhs(lines.size());
    for (size_t i = 0; i < lines.size(); ++i) {
      const Eigen::Vector3d l = lines[i] / lines[i].head<2>().norm();
      a.row(i) = l.head<2>().transpose();
      rhs[i] = -l.z();
      EXPECT_LT(std::abs(l.x() * vp.x + l.y() * vp.y + l.z()), 1.0) << "seed " << seed << " line " << i;
    }
    const Eigen::Vector2d meet = a.colPivHouseholderQr().solve(rhs);
    const double error = (meet - Eigen::Vector2d(vp.x, vp.y)).norm();
    std::cout << "seed " << seed << ": rail and band edges meet " << error
              << " px from the ground-truth tracks VP\n";
    EXPECT_LT(error, 1.0) << "seed " << seed;
  }
}

TEST(StationTruth, VanishingPointsAreProjectionsOfTheSceneAxes) {
  const SimScene sim = buildScene(small(SceneKind::Station, 3));
  ASSERT_EQ(sim.vps.size(), 3u);
  // A far point along each axis projects close to its vanishing point.
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d far = sim.camera.centre() + 1e7 * axes[i];
    auto px = sim.camera.project(far);
    if (!px) px = sim.camera.project(sim.camera.centre() - 1e7 * axes[i]);
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->x(), sim.vps[i].x, 1e-2 * std::max(1.0, std::abs(sim.vps[i].x)) * 1e-2);
    EXPECT_NEAR(px->y(), sim.vps[i].y, 1e-2 * std::max(1.0, std::abs(sim.vps[i].y)) * 1e-2);
  }
  // The board lies in the image plane: its directions vanish at infinity.
  const SimScene board = buildScene(small(SceneKind::Board));
  for (const auto& vp : board.vps) {
    EXPECT_EQ(vp.w, 0.0);
    EXPECT_NEAR(std::hypot(vp.x, vp.y), 1.0, 1e-12);
  }
}

TEST(StationTruth, ItemBoxesContainTheItemAndNothingElseIsThere) {
  for (SceneKind kind : {SceneKind::Knife, SceneKind::Umbrella, SceneKind::Station}) {
    for (double angle : {0.0, 30.0, -60.0, 90.0}) {
      SceneOptions o = small(kind, 4);
      o.angleDeg = angle;
      const RenderedSet set = renderSet(o);
      const auto& roi = set.truth.at("roi");
      ASSERT_TRUE(roi.is_array()) << toString(kind);
      const cv::Rect r(roi[0], roi[1], roi[2], roi[3]);
      const int id = set.sim.items[0].objectId;
      const cv::Mat item = set.buffers.objectId == id;
      EXPECT_EQ(cv::countNonZero(item(r)), cv::countNonZero(item));
      EXPECT_GT(cv::countNonZero(item), kind == SceneKind::Station ? 20 : 2000);
      EXPECT_EQ(set.truth.at("label"), kind == SceneKind::Knife      ? "knife"
                                       : kind == SceneKind::Umbrella ? "umbrella"
                                                                     : set.sim.items[0].label);
      // The item's axis in the image turns with the angle: the box's aspect follows.
      if (kind != SceneKind::Station && angle == 0.0) {
        EXPECT_GT(r.height, 3 * r.width);
      }
      if (kind != SceneKind::Station && angle == 90.0) {
        EXPECT_GT(r.width, 3 * r.height);
      }
    }
  }
}

TEST(StationTruth, SameSeedSameFramesOtherSeedOtherNoise) {
  SceneOptions o = small(SceneKind::Knife, 9);
  o.width = 200, o.height = 150;
  const RenderedSet a = renderSet(o), b = renderSet(o);
  o.seed = 10;
  const RenderedSet c = renderSet(o);
  EXPECT_EQ(test::differingValues(a.lit[0], b.lit[0]), 0);
  EXPECT_EQ(test::differingValues(a.ambient, b.ambient), 0);
  EXPECT_EQ(a.truth.dump(), b.truth.dump());
  EXPECT_GT(test::differingValues(a.lit[0], c.lit[0]), 100);
}

TEST(StationTruth, EachLightLightsItsOwnSide) {
  // Light 1 stands left of the camera, light 2 right: on the board's half-cylinder the
  // left half is brighter under light 1.
  const RenderedSet set = renderSet(small(SceneKind::Board));
  const int id = set.sim.items[0].objectId;
  const cv::Rect r = visibleBox(set.buffers.objectId, id);
  cv::Mat g1, g2;
  cv::cvtColor(set.lit[0], g1, cv::COLOR_BGR2GRAY);
  cv::cvtColor(set.lit[1], g2, cv::COLOR_BGR2GRAY);
  const cv::Rect left(r.x + 2, r.y + r.height / 4, r.width / 3, r.height / 2);
  const cv::Rect right(r.x + r.width - r.width / 3 - 2, r.y + r.height / 4, r.width / 3, r.height / 2);
  EXPECT_GT(cv::mean(g1(left))[0], cv::mean(g2(left))[0] + 20);
  EXPECT_GT(cv::mean(g2(right))[0], cv::mean(g1(right))[0] + 20);
  EXPECT_LT(set.truth["lights"][0]["direction"][0].get<double>(), 0.0);
  EXPECT_GT(set.truth["lights"][1]["direction"][0].get<double>(), 0.0);
}

TEST(StationTruth, BadOptionsAreRejectedWithAReason) {
  EXPECT_THROW(sceneKindFromString("garden"), InputError);
  SceneOptions o;
  o.lightCount = 1;
  EXPECT_THROW(buildScene(o), InputError);
  o = SceneOptions{};
  o.width = 0;
  EXPECT_THROW(buildScene(o), InputError);
  o = SceneOptions{};
  o.item = "banana";
  EXPECT_THROW(buildScene(o), InputError);
  o = SceneOptions{};
  o.noiseSigma = std::nan("");
  EXPECT_THROW(buildScene(o), InputError);
  try {
    sceneKindFromString("garden");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("station"), std::string::npos) << "names the choices";
  }
}

TEST(StationTruth, WrittenSetReadsBackExactly) {
  test::TempDir dir;
  SceneOptions o = small(SceneKind::Board);
  o.width = 160, o.height = 120, o.lightCount = 3;
  const RenderedSet set = renderSet(o);
  writeRenderSet(set, dir.file("out"));
  for (const char* f : {"ambient.png", "light1.png", "light2.png", "light3.png", "gt_normals.tiff",
                        "gt_mask.png", "truth.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.file("out") + "/" + f)) << f;
  const cv::Mat normals = cv::imread(dir.file("out/gt_normals.tiff"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(normals.type(), CV_32FC3);
  // cv::imread gives (z, y, x): the file's samples are (x, y, z).
  const cv::Vec3f n = normals.at<cv::Vec3f>(60, 80), gt = set.buffers.normals.at<cv::Vec3f>(60, 80);
  EXPECT_EQ(n[0], gt[2]);
  EXPECT_EQ(n[1], gt[1]);
  EXPECT_EQ(n[2], gt[0]);
  const cv::Mat l1 = cv::imread(dir.file("out/light1.png"), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(test::differingValues(l1, set.lit[0]), 0);
  const cv::Mat mask = cv::imread(dir.file("out/gt_mask.png"), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::countNonZero(mask != set.buffers.objectId), 0);
  EXPECT_EQ(std::filesystem::directory_iterator(dir.file("out"))->path().filename().string()[0] != '.', true);
}

TEST(StationTruth, UnwritableFolderLeavesNothingBehind) {
  test::TempDir dir;
  std::ofstream(dir.file("file")) << "x";
  SceneOptions o = small(SceneKind::Board);
  o.width = 64, o.height = 48;
  const RenderedSet set = renderSet(o);
  EXPECT_THROW(writeRenderSet(set, dir.file("file/sub")), OutputError);
  EXPECT_THROW(writeRenderSet(set, dir.file("file")), OutputError);
  size_t entries = 0;
  for (auto it = std::filesystem::directory_iterator(dir.path()); it != std::filesystem::directory_iterator(); ++it) ++entries;
  EXPECT_EQ(entries, 1u);
}

}  // namespace
}  // namespace vigil::sim
