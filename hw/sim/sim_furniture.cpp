// The furniture scene (sim_scene.h): a covered platform with a bus shelter, a dustbin and a
// bench, the camera and the long-range two-light rig aimed at one of them (the target). A
// code path of its own: the other scenes render exactly as before.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "sim_builders.h"

namespace vigil::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Object ids of the ground-truth mask (the bench keeps the station's id).
enum FurnitureId : int { kFloor = 1, kWall = 2, kCeiling = 3, kBench = 13, kShelter = 14, kDustbin = 15 };

enum class Piece { Bench, Shelter, Dustbin };

const char* label(Piece p) { return p == Piece::Bench ? "bench" : p == Piece::Shelter ? "shelter" : "dustbin"; }
int idOf(Piece p) { return p == Piece::Bench ? kBench : p == Piece::Shelter ? kShelter : kDustbin; }

void add(Scene& scene, std::unique_ptr<Primitive> prim, int id, const Material& material) {
  prim->objectId = id;
  prim->material = material;
  scene.add(std::move(prim));
}

Material noisy(const Eigen::Vector3d& bgr, double amp, double size, std::uint32_t seed) {
  Material m;
  m.albedo = bgr.cwiseMax(0.0).cwiseMin(1.0);
  m.textured(Texture::Noise, amp, size);
  m.seed = seed;
  return m;
}

// One piece of furniture standing on the floor: where, how it is turned, its size and looks.
struct Placed {
  Piece piece = Piece::Bench;
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();  // world, on the floor
  double yaw = 0.0;                                // about the vertical, rad
  double halfLength = 0.0, halfDepth = 0.0, height = 0.0;  // m, along local x, y, z
  Eigen::Vector3d colour{0.5, 0.5, 0.5};           // main albedo, BGR
  Eigen::Vector3d trim{0.45, 0.45, 0.42};          // legs, frame
  int look = 0;                                    // material family
  std::uint32_t seed = 0;                          // texture seed

  Eigen::Matrix3d frame() const { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
  Eigen::Vector3d at(double x, double y, double z) const { return foot + frame() * Eigen::Vector3d(x, y, z); }
  // Radius of the piece's footprint (for keeping pieces apart).
  double radius() const { return std::hypot(halfLength, halfDepth); }
  Eigen::Vector3d centre() const { return foot + Eigen::Vector3d(0, 0, height / 2); }
};

// Sizes and looks of a piece, drawn from rng (table 27 of the thesis: a medium grey or brown
// bench of wood or metal, a large shelter of glass and metal, a small black, green or metal bin).
Placed drawPiece(Piece piece, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Placed p;
  p.piece = piece;
  p.look = static_cast<int>(rng() % 3);
  p.seed = rng();
  const double shade = 0.8 + 0.4 * u(rng);
  if (piece == Piece::Bench) {
    p.halfLength = 0.75 + 0.25 * u(rng), p.halfDepth = 0.25, p.height = 0.97;
    const Eigen::Vector3d looks[3] = {{0.15, 0.3, 0.45}, {0.45, 0.45, 0.42}, {0.2, 0.4, 0.15}};
    p.colour = shade * looks[p.look];
  } else if (piece == Piece::Shelter) {
    p.halfLength = 1.3 + 0.5 * u(rng), p.halfDepth = 0.6 + 0.2 * u(rng), p.height = 2.3 + 0.3 * u(rng);
    p.colour = shade * Eigen::Vector3d(0.32, 0.34, 0.27);  // glass: dark, a little green
    const Eigen::Vector3d frames[3] = {{0.5, 0.5, 0.5}, {0.12, 0.25, 0.1}, {0.4, 0.25, 0.1}};
    p.trim = frames[p.look];
  } else {
    p.halfLength = p.halfDepth = 0.2 + 0.1 * u(rng), p.height = 0.8 + 0.2 * u(rng);
    const Eigen::Vector3d looks[3] = {{0.1, 0.1, 0.11}, {0.12, 0.28, 0.1}, {0.45, 0.45, 0.45}};
    p.colour = shade * looks[p.look];
  }
  return p;
}

void addBench(Scene& scene, const Placed& p) {
  const Eigen::Matrix3d r = p.frame();
  Material seat = noisy(p.colour, 0.05, 0.1, p.seed);
  if (p.look == 0) seat.textured(Texture::Stripes, 0.1, 0.05);  // wooden slats
  const Material steel = noisy(p.trim, 0.05, 0.1, p.seed + 1);
  add(scene, makeBox(p.at(0, 0, 0.45), r, {p.halfLength, 0.22, 0.03}), kBench, seat);
  add(scene, makeBox(p.at(0, 0.22, 0.75), r, {p.halfLength, 0.03, 0.22}), kBench, seat);
  for (double x : {-1.0, 1.0})
    add(scene, makeBox(p.at(x * (p.halfLength - 0.15), 0, 0.21), r, {0.03, 0.2, 0.21}), kBench, steel);
}

// Back and side panels of glass in a metal frame (posts, rails), under a flat roof; open at
// the front (local -y).
void addShelter(Scene& scene, const Placed& p) {
  const Eigen::Matrix3d r = p.frame();
  const double w = p.halfLength, d = p.halfDepth, h = p.height;
  const Material glass = noisy(p.colour, 0.25, 0.4, p.seed);  // blotches: reflections
  const Material metal = noisy(p.trim, 0.05, 0.1, p.seed + 1);
  const double panelLow = 0.15, panelHalf = (h - 0.3) / 2, panelZ = panelLow + panelHalf;
  add(scene, makeBox(p.at(0, d, panelZ), r, {w - 0.04, 0.01, panelHalf}), kShelter, glass);
  for (double x : {-1.0, 1.0}) {
    add(scene, makeBox(p.at(x * w, 0, panelZ), r, {0.01, d - 0.04, panelHalf}), kShelter, glass);
    for (double y : {-1.0, 1.0})
      add(scene, makeBox(p.at(x * w, y * d, h / 2), r, {0.04, 0.04, h / 2}), kShelter, metal);
  }
  for (double z : {0.1, h - 0.1}) {
    add(scene, makeBox(p.at(0, d, z), r, {w, 0.03, 0.04}), kShelter, metal);
    for (double x : {-1.0, 1.0})
      add(scene, makeBox(p.at(x * w, 0, z), r, {0.03, d, 0.04}), kShelter, metal);
  }
  add(scene, makeBox(p.at(0, 0, h + 0.05), r, {w + 0.1, d + 0.15, 0.05}), kShelter, metal);
}

// An upright cylinder with a slightly wider lid.
void addDustbin(Scene& scene, const Placed& p) {
  const Eigen::Matrix3d r = p.frame();  // local z = world z: the axis stands upright
  const Material body = noisy(p.colour, 0.06, 0.05, p.seed);
  const double radius = p.halfLength, lidHalf = 0.025;
  add(scene, std::make_unique<Cylinder>(p.at(0, 0, (p.height - 2 * lidHalf) / 2), r, radius,
                                        (p.height - 2 * lidHalf) / 2),
      kDustbin, body);
  add(scene, std::make_unique<Cylinder>(p.at(0, 0, p.height - lidHalf), r, radius + 0.015, lidHalf),
      kDustbin, noisy(0.8 * p.colour, 0.04, 0.05, p.seed + 1));
}

// Axis angle in the image, degrees counter-clockwise from the vertical, in (-90, 90].
double imageAngle(const PinholeCamera& camera, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis) {
  const auto a = camera.project(centre), b = camera.project(centre + 0.3 * axis);
  if (!a || !b) return 0.0;
  double angle = std::atan2(-(b->x() - a->x()), -(b->y() - a->y())) / kDeg;
  if (angle > 90.0) angle -= 180.0;
  if (angle <= -90.0) angle += 180.0;
  return angle;
}

}  // namespace

SimScene buildFurniture(const SceneOptions& o) {
  SimScene s;
  s.options = o;
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene& scene = s.scene;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();

  // A covered platform: floor, walls all round, ceiling (every ray meets a surface).
  add(scene, makeBox({0.0, 15.0, -0.05}, I, {20.0, 25.0, 0.05}), kFloor,
      noisy({0.55, 0.57, 0.58}, 0.2, 0.05, o.seed + 1));
  Material tiles = Material::plain(0.7, 0.68, 0.62).textured(Texture::Checker, 0.1, 0.3);
  add(scene, makeBox({0.0, 30.1, 2.6}, I, {20.0, 0.1, 2.7}), kWall, tiles);
  for (double x : {-18.1, 18.1}) add(scene, makeBox({x, 15.0, 2.6}, I, {0.1, 25.0, 2.7}), kWall, tiles);
  add(scene, makeBox({0.0, 15.0, 5.3}, I, {20.0, 25.0, 0.1}), kCeiling,
      noisy({0.5, 0.5, 0.5}, 0.15, 0.2, o.seed + 2));
  scene.nameObject(kFloor, "platform");
  scene.nameObject(kWall, "wall");
  scene.nameObject(kCeiling, "ceiling");

  // The target first, then the two others on either side of it, kept apart by their
  // footprints (no piece hides another); each faces the camera, turned by up to ±40°.
  const Piece pieces[3] = {Piece::Bench, Piece::Shelter, Piece::Dustbin};
  const int target = o.item == "bench" ? 0 : o.item == "shelter" ? 1 : o.item == "dustbin" ? 2
                                                                                       : static_cast<int>(o.seed % 3);
  const Eigen::Vector3d eye(0.3 * (2 * u(rng) - 1), 0.0, 3.0 + 0.5 * u(rng));
  std::vector<Placed> placed;
  double side = u(rng) < 0.5 ? -1.0 : 1.0;
  double azimuth0 = 0.0, half0 = 0.0;
  for (int k = 0; k < 3; ++k) {
    Placed p = drawPiece(pieces[(target + k) % 3], rng);
    const double nearest = p.piece == Piece::Shelter ? 5.0 : 3.0;  // the shelter must fit the frame
    const double distance = nearest + (15.0 - nearest) * u(rng);
    const double half = std::asin(std::min(1.0, p.radius() / distance));
    const double gap = (4.0 + 8.0 * u(rng)) * kDeg;
    double azimuth = (20.0 * u(rng) - 10.0) * kDeg;
    if (k == 0) {
      azimuth0 = azimuth, half0 = half;
    } else {
      azimuth = azimuth0 + side * (half0 + half + gap);
      side = -side;
    }
    const double turn = (80.0 * u(rng) - 40.0) * kDeg;
    p.yaw = -azimuth + (k == 0 && o.angleDeg ? *o.angleDeg * kDeg : turn);
    p.foot = Eigen::Vector3d(eye.x() + distance * std::sin(azimuth), eye.y() + distance * std::cos(azimuth), 0.0);
    if (p.piece == Piece::Bench) addBench(scene, p);
    if (p.piece == Piece::Shelter) addShelter(scene, p);
    if (p.piece == Piece::Dustbin) addDustbin(scene, p);
    scene.nameObject(idOf(p.piece), label(p.piece));
    placed.push_back(p);
  }
  scene.build();
  s.walkers = buildWalkers(o, o.timeSeconds, &s.people);  // none: an empty scene

  const double focal = 1000.0 * o.width / 1280.0;
  const Eigen::Vector3d look = placed[0].centre() + 0.1 * Eigen::Vector3d(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
  s.camera = PinholeCamera::lookAt(Intrinsics::centred(o.width, o.height, focal), eye, look,
                                   Eigen::Vector3d::UnitZ(), 2.0 * (2 * u(rng) - 1));
  for (const Placed& p : placed) {
    const Eigen::Vector3d axis = p.piece == Piece::Dustbin ? Eigen::Vector3d(Eigen::Vector3d::UnitZ()) : Eigen::Vector3d(p.frame().col(0));
    ItemTruth item;
    item.objectId = idOf(p.piece);
    item.label = label(p.piece);
    item.angleDeg = imageAngle(s.camera, p.centre(), axis);
    item.centre = s.camera.toVigilPoint(p.centre());
    item.axis = s.camera.toVigilDirection(axis);
    s.items.push_back(item);
  }

  // The station's long-range rig (7.9 m baseline, spotlights) aimed at the target; its
  // intensity varies from scene to scene.
  s.rig = cameraLightRig(o, 3.95, s.items[0].centre, o.nearLights.value_or(true), 0.65 + 0.3 * u(rng));
  s.rig.beamSigmaDeg = 12.0;
  s.sensor.noiseSigma = o.noiseSigma;
  addWorldAxisVps(s, VpLabel::Other);
  return s;
}

}  // namespace vigil::sim
