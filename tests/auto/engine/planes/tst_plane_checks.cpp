// Planes near corners and against the VPs: the joint refit keeps a box top's offset when a
// dense neighbouring face lies within the threshold along its edge; local normals keep the
// room's planes; the floor's normal and the walls' normals against the VP directions K⁻¹v,
// the camera height from the floor (shifted by the depth camera's offset), the suspect flag
// past 2°, and bad K / no vertical VP named.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "vigil/core/error.h"
#include "vigil/planes/plane_extraction.h"
#include "vigil/planes/vp_agreement.h"

namespace {

using namespace vigil::planes;
using vigil::InputError;
using vigil::VanishingPoint;
using vigil::VpLabel;

// Vigil frame: a floor y = -1.2, a box top y = -0.5 over x in [0, 0.3], and the box's side
// face x = 0.3 from the floor to the top, sampled three times as densely as the top.
std::vector<Eigen::Vector3f> boxByAWall(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < 20000; ++i) p.emplace_back(0.5f + 2.0f * u(rng), -1.2f + noise(rng), -1.5f - 2.0f * u(rng));
  for (int i = 0; i < 20000; ++i) p.emplace_back(0.3f + noise(rng), -1.2f + 0.7f * u(rng), -2.0f - 0.3f * u(rng));
  for (int i = 0; i < 6000; ++i) p.emplace_back(0.3f * u(rng), -0.5f + noise(rng), -2.0f - 0.3f * u(rng));
  return p;
}

// The box top's distance from its true centre (an offset measured where the plane is, not
// at the sensor 2 m away, where a hundredth of a degree of noise moves it by a millimetre).
double topOffsetError(const PlaneResult& r) {
  for (const Plane& p : r.planes)
    if (std::abs(p.b) > 0.99 && std::abs(p.d - 0.5) < 0.1) return std::abs(p.a * 0.15 - p.b * 0.5 - p.c * 2.15 + p.d);
  return 1.0;
}

// The side face's tilt from its true normal (x), degrees.
double sideTiltDeg(const PlaneResult& r) {
  for (const Plane& p : r.planes)
    if (std::abs(p.a) > 0.99) return std::acos(std::min(1.0, std::abs(p.a))) * 180.0 / M_PI;
  return 90.0;
}

TEST(PlaneCorners, TheJointRefitIsNotPulledByTheNeighbouringFace) {
  PlaneOptions o;
  o.maxPlanes = 3;
  o.minInliers = 500;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const std::vector<Eigen::Vector3f> points = boxByAWall(seed);
    o.refitCorners = false;
    const PlaneResult pulled = extractPlanes(points, o);
    o.refitCorners = true;
    const PlaneResult refitted = extractPlanes(points, o);
    // The side face, found first, holds the top's and the floor's strips along its edges.
    // (0.13° to 2.2° over these seeds, whichever of floor and side RANSAC takes first.)
    EXPECT_GT(sideTiltDeg(pulled), 0.1) << "a plain least-squares fit leans towards the top and the floor";
    EXPECT_GT(sideTiltDeg(pulled), 4 * sideTiltDeg(refitted)) << seed;
    EXPECT_LT(sideTiltDeg(refitted), 0.05) << seed;
    EXPECT_LT(topOffsetError(refitted), 0.001) << seed;
  }
}

TEST(PlaneCorners, LocalNormalsKeepTheRoomAndBadValuesAreNamed) {
  PlaneOptions o;
  o.maxPlanes = 3;
  o.minInliers = 500;
  o.normalCell = 0.05;
  const PlaneResult r = extractPlanes(boxByAWall(4), o);
  ASSERT_EQ(r.planes.size(), 3u);
  EXPECT_LT(topOffsetError(r), 0.001);
  o.normalCell = -1;
  EXPECT_THROW(extractPlanes(boxByAWall(4), o), InputError);
  o.normalCell = 0.05;
  o.normalAngleDeg = 90;
  EXPECT_THROW(extractPlanes(boxByAWall(4), o), InputError);
}

// A camera 3 m above the floor pitched down 20°, K with f = 500: the VPs of the world axes
// (x across, y along the view, z up) and the floor and a wall (normal along world x) as the
// depth camera sees them.
struct Rig {
  Eigen::Matrix3d K;
  Eigen::Matrix3d vigilFromWorld;
  std::vector<VanishingPoint> vps;
};

Rig pitchedRig(double pitchDeg) {
  Rig rig;
  rig.K << 500, 0, 320, 0, 500, 240, 0, 0, 1;
  // cv frame: x right, y down, z forward; the camera looks along world y, tilted down.
  Eigen::Matrix3d cvFromWorld;
  cvFromWorld << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  cvFromWorld = Eigen::AngleAxisd(-pitchDeg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix() * cvFromWorld;
  rig.vigilFromWorld = Eigen::Vector3d(1, -1, -1).asDiagonal() * cvFromWorld;
  const VpLabel labels[3] = {VpLabel::Horizontal, VpLabel::Tracks, VpLabel::Vertical};
  for (int axis = 0; axis < 3; ++axis)
    rig.vps.push_back(VanishingPoint::fromHomogeneous(rig.K * cvFromWorld * Eigen::Vector3d::Unit(axis), labels[axis]));
  return rig;
}

Plane planeOf(const Eigen::Vector3d& nVigil, double d, int inliers) {
  Plane p;
  p.a = nVigil.x(), p.b = nVigil.y(), p.c = nVigil.z(), p.d = d, p.inliers = inliers;
  return p;
}

TEST(PlaneVpCheck, FloorAndWallAgreeWithTheVpsAndGiveTheHeight) {
  const Rig rig = pitchedRig(20);
  const std::vector<Plane> planes = {planeOf(rig.vigilFromWorld * Eigen::Vector3d::UnitZ(), 3.0, 5000),
                                     planeOf(rig.vigilFromWorld * -Eigen::Vector3d::UnitX(), 2.0, 3000)};
  const VpAgreement a = checkPlanesAgainstVps(planes, rig.K, rig.vps);
  ASSERT_TRUE(a.floor.has_value());
  EXPECT_EQ(*a.floor, 0);
  ASSERT_EQ(a.angles.size(), 2u);
  EXPECT_EQ(a.angles[0].role, PlaneRole::Floor);
  EXPECT_LT(a.angles[0].angleDeg, 1e-6);
  EXPECT_EQ(a.angles[1].role, PlaneRole::Wall);
  EXPECT_EQ(a.angles[1].vp, 0) << "the wall faces along the horizontal VP";
  EXPECT_LT(a.angles[1].angleDeg, 1e-6);
  EXPECT_FALSE(a.suspect);
  EXPECT_NEAR(*a.cameraHeight, 3.0, 1e-9);
  // The depth camera 5 cm above the colour camera: the colour camera is 5 cm lower.
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation() = Eigen::Vector3d(0, 0.05, 0);
  const VpAgreement shifted = checkPlanesAgainstVps(planes, rig.K, rig.vps, up);
  EXPECT_NEAR(*shifted.depthCameraHeight, 3.0, 1e-9);
  EXPECT_NEAR(*shifted.cameraHeight, 3.0 - 0.05 * (rig.vigilFromWorld * Eigen::Vector3d::UnitZ()).y(), 1e-9);
}

TEST(PlaneVpCheck, AVpThreeDegreesOffIsSuspect) {
  const Rig truth = pitchedRig(20), wrong = pitchedRig(23);  // the VPs of a camera pitched 3° more
  const std::vector<Plane> planes = {planeOf(truth.vigilFromWorld * Eigen::Vector3d::UnitZ(), 3.0, 5000)};
  const VpAgreement a = checkPlanesAgainstVps(planes, truth.K, wrong.vps);
  ASSERT_EQ(a.angles.size(), 1u);
  EXPECT_NEAR(a.angles[0].angleDeg, 3.0, 1e-6);
  EXPECT_TRUE(a.angles[0].suspect);
  EXPECT_TRUE(a.suspect);
  // 1.5° is within the limit.
  EXPECT_FALSE(checkPlanesAgainstVps(planes, truth.K, pitchedRig(21.5).vps).suspect);
}

TEST(PlaneVpCheck, NoFloorNoVerticalVpAndBadIntrinsics) {
  const Rig rig = pitchedRig(10);
  const std::vector<Plane> wallOnly = {planeOf(rig.vigilFromWorld * Eigen::Vector3d::UnitX(), 2.0, 100)};
  const VpAgreement a = checkPlanesAgainstVps(wallOnly, rig.K, rig.vps);
  EXPECT_FALSE(a.floor.has_value());
  EXPECT_FALSE(a.cameraHeight.has_value());
  std::vector<VanishingPoint> noVertical = rig.vps;
  noVertical.pop_back();
  EXPECT_THROW(checkPlanesAgainstVps(wallOnly, rig.K, noVertical), InputError);
  Eigen::Matrix3d bad = rig.K;
  bad(0, 0) = 0;
  EXPECT_THROW(checkPlanesAgainstVps(wallOnly, bad, rig.vps), InputError);
  bad = rig.K;
  bad(1, 1) = std::nan("");
  EXPECT_THROW(checkPlanesAgainstVps(wallOnly, bad, rig.vps), InputError);
}

}  // namespace

namespace {

// Two table tops at one height, 1 m apart: two outlines on the plane, each the tops' square.
TEST(PlaneOutlines, EachRegionGetsItsConvexHullOnThePlane) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 0.6f);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < 2000; ++i) p.emplace_back(-1.6f + u(rng), -0.5f, -2.0f - u(rng));
  for (int i = 0; i < 1000; ++i) p.emplace_back(0.0f + u(rng), -0.5f, -2.0f - u(rng));
  PlaneOptions o;
  o.maxPlanes = 1;
  const PlaneResult r = extractPlanes(p, o);
  ASSERT_EQ(r.regionLabels.size(), p.size());
  EXPECT_EQ(r.regionLabels[0], 0) << "the larger top is region 0";
  EXPECT_EQ(r.regionLabels[2500], 1);
  const std::vector<RegionOutline> outlines = regionOutlines(p, r);
  ASSERT_EQ(outlines.size(), 2u);
  for (const RegionOutline& o2 : outlines) {
    EXPECT_GE(o2.corners.size(), 4u);
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& c : o2.corners) {
      box.extend(c);
      EXPECT_NEAR(c.y(), -0.5, 1e-3) << "on the plane";
    }
    EXPECT_NEAR(box.sizes().x(), 0.6, 0.02);
    EXPECT_NEAR(box.sizes().z(), 0.6, 0.02);
    EXPECT_NEAR(box.min().x(), o2.region == 0 ? -1.6 : 0.0, 0.02);
  }
}

}  // namespace

namespace {

// A floor seen through a quantised depth map: its points come in steps of 7 cm along the
// view ray, so a 2 cm band holds only some of them and the rest look like parallel planes
// at the floor's offset. Merged, the floor is one plane with all its points.
TEST(PlaneLayers, AQuantisedFloorIsOnePlane) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < 30000; ++i) {
    // A point of the floor y = -1.5 seen along its ray, its depth rounded to 3 cm steps.
    const Eigen::Vector3f onFloor(-2.0f + 4.0f * u(rng), -1.5f, -2.0f - 2.0f * u(rng));
    const float depth = onFloor.norm() + noise(rng);
    const float quantised = std::round(depth / 0.07f) * 0.07f;
    p.push_back(onFloor.normalized() * quantised);
  }
  PlaneOptions o;
  o.maxPlanes = 4;
  o.minInliers = 500;
  const PlaneResult merged = extractPlanes(p, o);
  ASSERT_GE(merged.planes.size(), 1u);
  EXPECT_EQ(merged.planes.size(), 1u) << "the layers are the floor's";
  EXPECT_GT(merged.planes[0].inliers, 28000);
  EXPECT_NEAR(merged.planes[0].d, 1.5, 0.01);
  EXPECT_GT(merged.planes[0].b, 0.999);
  o.mergeLayers = false;
  EXPECT_GT(extractPlanes(p, o).planes.size(), 1u) << "unmerged, the layers are planes of their own";
}

}  // namespace
