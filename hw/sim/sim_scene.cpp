#include "vigil/hw/sim/sim_scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "vigil/core/error.h"
#include "sim_builders.h"

namespace vigil::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Object ids of the ground-truth mask.
enum ObjectId : int {
  kBoard = 1, kHalfCylinder = 2, kPrism = 3, kCuboid = 4,
  kWall = 1, kTorso = 2, kHand = 3, kItem = 10, kItemHandle = 11,
  kTrackBed = 1, kPlatform = 2, kBand = 3, kRail = 4, kSleeper = 5, kFarWall = 6,
  kBackWall = 7, kCeiling = 8, kEndWall = 9, kPole = 12, kBench = 13,
  kHolder = 20,
};

Eigen::Matrix3d frameFromAxes(const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
  Eigen::Matrix3d m;
  m.col(0) = x.normalized();
  m.col(1) = y.normalized();
  m.col(2) = m.col(0).cross(m.col(1));
  return m;
}

// Rotation about the world z axis; for the close-up scenes world z points at the camera,
// so this turns an axis counter-clockwise in the image.
Eigen::Matrix3d inImagePlane(double angleDeg) {
  return Eigen::AngleAxisd(angleDeg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Material noisy(double b, double g, double r, double amp, double size, std::uint32_t seed) {
  Material m = Material::plain(b, g, r).textured(Texture::Noise, amp, size);
  m.seed = seed;
  return m;
}

// Lights around the camera in the Vigil frame: the first two left and right (the x–z
// plane, as the thesis's rig), then above, below, then evenly around.
std::vector<Eigen::Vector3d> lightOffsets(int count, double halfBaseline) {
  std::vector<Eigen::Vector3d> out;
  const double angles[] = {180.0, 0.0, 90.0, 270.0, 135.0, 45.0, 225.0, 315.0};
  for (int i = 0; i < count; ++i) {
    const double a = angles[i] * kDeg;
    out.emplace_back(halfBaseline * std::cos(a), halfBaseline * std::sin(a), 0.0);
  }
  return out;
}

}  // namespace

LightRig cameraLightRig(const SceneOptions& o, double halfBaseline, const Eigen::Vector3d& aimVigil,
                        bool nearLights, double intensity) {
  LightRig rig;
  rig.ambient = o.ambient;
  rig.aim = aimVigil;
  for (const Eigen::Vector3d& offset : lightOffsets(o.lightCount, halfBaseline)) {
    if (nearLights) {
      rig.lights.push_back(LightSource::near(offset, aimVigil, intensity));
    } else {
      rig.lights.push_back(LightSource::distant(offset - aimVigil, intensity));
    }
  }
  return rig;
}

void addWorldAxisVps(SimScene& s, VpLabel alongY) {
  s.vps.push_back(VanishingPoint::fromHomogeneous(s.camera.vanishingPoint(Eigen::Vector3d::UnitY()), alongY));
  s.vps.push_back(VanishingPoint::fromHomogeneous(s.camera.vanishingPoint(Eigen::Vector3d::UnitX()),
                                                  VpLabel::Horizontal));
  s.vps.push_back(VanishingPoint::fromHomogeneous(s.camera.vanishingPoint(Eigen::Vector3d::UnitZ()),
                                                  VpLabel::Vertical));
}

Material clothing(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 0.6);
  Material m = Material::plain(u(rng), u(rng), u(rng));
  std::uniform_int_distribution<int> pick(0, 2);
  const Texture kinds[] = {Texture::Plaid, Texture::Stripes, Texture::Noise};
  m.texture = kinds[pick(rng)];
  m.amplitude = 0.35;
  m.scale = 0.05;
  m.seed = rng();
  return m;
}

namespace {

// The held item in a close-up or the station: knife (handle + flat blade) or folded
// umbrella (canopy cylinder + handle). centre is the middle of the analysed part; axis its
// length direction; facing the direction towards the viewer.
void addHeldItem(Scene& scene, bool knife, const Eigen::Vector3d& centre,
                 const Eigen::Vector3d& axis, const Eigen::Vector3d& facing, double scale,
                 std::uint32_t seed, int itemId, int handleId, int handId,
                 const Material& skin) {
  const Eigen::Vector3d across = axis.cross(facing).normalized();
  const Eigen::Vector3d toViewer = across.cross(axis).normalized();
  const Eigen::Matrix3d frame = frameFromAxes(across, axis);  // local z = toViewer
  if (knife) {
    const double halfLen = 0.11 * scale, halfWidth = 0.018 * scale, halfThick = 0.0015;
    addSolid(scene, makeBox(centre, frame, {halfWidth, halfLen, halfThick}), itemId,
             noisy(0.78, 0.78, 0.8, 0.03, 0.01, seed));
    const Eigen::Vector3d handle = centre - axis * (halfLen + 0.055 * scale);
    addSolid(scene, makeBox(handle, frame, {0.014 * scale, 0.055 * scale, 0.01}), handleId,
             noisy(0.12, 0.12, 0.15, 0.1, 0.01, seed + 1));
    addSolid(scene,
             std::make_unique<Ellipsoid>(handle + toViewer * 0.005, frame,
                                         Eigen::Vector3d(0.045, 0.05, 0.035) * scale),
             handId, skin);
  } else {
    const double radius = 0.035 * scale, halfLen = 0.33 * scale;
    Material canopy = Material::plain(0.35, 0.12, 0.1).textured(Texture::Noise, 0.08, 0.02);
    canopy.seed = seed;
    const std::uint32_t colourPick = seed % 3;
    if (colourPick == 1) canopy.albedo = {0.12, 0.12, 0.14};
    if (colourPick == 2) canopy.albedo = {0.1, 0.25, 0.45};
    const Eigen::Matrix3d along = frameFromAxes(toViewer, across);  // local z = axis
    addSolid(scene, std::make_unique<Cylinder>(centre, along, radius, halfLen), itemId, canopy);
    const Eigen::Vector3d handle = centre - axis * (halfLen + 0.06 * scale);
    addSolid(scene,
             std::make_unique<Cylinder>(handle, along, 0.015 * scale, 0.06 * scale), handleId,
             Material::plain(0.1, 0.1, 0.1));
    addSolid(scene,
             std::make_unique<Ellipsoid>(handle + toViewer * 0.01, frame,
                                         Eigen::Vector3d(0.045, 0.05, 0.035) * scale),
             handId, skin);
  }
}


// ---------------------------------------------------------------------------------------
// board
SimScene buildBoard(const SceneOptions& o) {
  SimScene s;
  s.options = o;
  const double focal = 1000.0 * o.width / 1280.0;
  // World = Vigil camera frame: the camera at the origin looking down -z.
  s.camera = PinholeCamera(Intrinsics::centred(o.width, o.height, focal),
                           Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix(),
                           Eigen::Vector3d::Zero());
  const double boardZ = -1.95;  // the thesis's short range
  Scene& scene = s.scene;
  addSolid(scene, makeBox({0.0, 0.0, boardZ - 0.02}, Eigen::Matrix3d::Identity(), {1.8, 1.4, 0.02}),
           kBoard, noisy(0.42, 0.5, 0.55, 0.3, 0.04, o.seed));
  scene.nameObject(kBoard, "board");
  const double angle = o.angleDeg.value_or(0.0);
  const Eigen::Matrix3d turn = inImagePlane(angle);
  const Material shape = noisy(0.72, 0.72, 0.72, 0.04, 0.02, o.seed + 11);
  const double r = 0.08, halfLen = 0.3, spacing = 0.7;
  struct Placed { int id; const char* label; double x; };
  for (const Placed& p : {Placed{kHalfCylinder, "half-cylinder", -spacing},
                          Placed{kPrism, "prism", 0.0}, Placed{kCuboid, "cuboid", spacing}}) {
    const Eigen::Vector3d base(p.x, 0.0, boardZ);
    if (p.id == kHalfCylinder) {
      // A cylinder whose axis lies in the board's face: the board hides its back half.
      addSolid(scene, std::make_unique<Cylinder>(
                                     base, turn * frameFromAxes({0, 0, 1}, {1, 0, 0}), r, halfLen), p.id, shape);
    } else if (p.id == kPrism) {
      addSolid(scene, makePrism(base, turn, r, r, halfLen), p.id, shape);
    } else {
      addSolid(scene, makeBox(base + Eigen::Vector3d(0, 0, r / 2), turn, {r, halfLen, r / 2}),
               p.id, shape);
    }
    scene.nameObject(p.id, p.label);
    ItemTruth item;
    item.objectId = p.id;
    item.label = p.label;
    item.angleDeg = angle;
    item.centre = base;
    item.axis = turn * Eigen::Vector3d::UnitY();
    s.items.push_back(item);
  }
  scene.build();
  const bool nearLights = o.nearLights.value_or(false);
  s.rig = cameraLightRig(o, 0.76, {0.0, 0.0, boardZ}, nearLights, 0.75);
  s.sensor.noiseSigma = o.noiseSigma;
  // The board's own directions lie in the image plane: both VPs at infinity.
  s.vps.push_back(VanishingPoint::fromHomogeneous(
      s.camera.vanishingPoint(turn * Eigen::Vector3d::UnitX()), VpLabel::Horizontal));
  s.vps.push_back(VanishingPoint::fromHomogeneous(
      s.camera.vanishingPoint(turn * Eigen::Vector3d::UnitY()), VpLabel::Vertical));
  return s;
}

// ---------------------------------------------------------------------------------------
// knife / umbrella close-up
SimScene buildCloseUp(const SceneOptions& o, bool knife) {
  SimScene s;
  s.options = o;
  std::mt19937 rng(o.seed);
  const double focal = 2000.0 * o.width / 1280.0;  // a zoomed CCTV view of one person
  s.camera = PinholeCamera(Intrinsics::centred(o.width, o.height, focal),
                           Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix(),
                           Eigen::Vector3d::Zero());
  Scene& scene = s.scene;
  Material tiles = Material::plain(0.6, 0.62, 0.6).textured(Texture::Checker, 0.12, 0.15);
  addSolid(scene, makeBox({0.0, 0.0, -3.05}, Eigen::Matrix3d::Identity(), {3.0, 3.0, 0.05}), kWall,
           tiles);
  scene.nameObject(kWall, "wall");
  addSolid(scene,
           std::make_unique<Ellipsoid>(Eigen::Vector3d(0.0, -0.12, -2.3),
                                       Eigen::Matrix3d::Identity(),
                                       Eigen::Vector3d(0.24, 0.45, 0.16)),
           kTorso, clothing(rng));
  addSolid(scene,
           std::make_unique<Sphere>(Eigen::Vector3d(0.0, 0.47, -2.3), 0.11), kTorso,
           Material::plain(0.45, 0.55, 0.7));
  scene.nameObject(kTorso, "person");
  const double angle = o.angleDeg.value_or(0.0);
  const Eigen::Vector3d axis = inImagePlane(angle) * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d centre(0.0, 0.0, -2.08);
  addHeldItem(scene, knife, centre, axis, Eigen::Vector3d::UnitZ(), 1.0, o.seed, kItem,
              kItemHandle, kHand, Material::plain(0.45, 0.55, 0.7));
  scene.nameObject(kItem, knife ? "knife blade" : "umbrella canopy");
  scene.nameObject(kItemHandle, knife ? "knife handle" : "umbrella handle");
  scene.nameObject(kHand, "hand");
  scene.build();
  s.rig = cameraLightRig(o, 0.76, centre, o.nearLights.value_or(false), 0.75);
  s.sensor.noiseSigma = o.noiseSigma;
  ItemTruth item;
  item.objectId = kItem;
  item.label = knife ? "knife" : "umbrella";
  item.angleDeg = angle;
  item.centre = centre;
  item.axis = axis;
  s.items.push_back(item);
  s.vps.push_back(VanishingPoint::fromHomogeneous(s.camera.vanishingPoint(Eigen::Vector3d::UnitX()),
                                                  VpLabel::Horizontal));
  s.vps.push_back(VanishingPoint::fromHomogeneous(s.camera.vanishingPoint(Eigen::Vector3d::UnitY()),
                                                  VpLabel::Vertical));
  return s;
}

// ---------------------------------------------------------------------------------------
// station (its dimensions and people: sim_builders.h, sim_people.cpp).
SimScene buildStation(const SceneOptions& o) {
  SimScene s;
  s.options = o;
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene& scene = s.scene;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();

  // Track bed with ballast, two rails on sleepers.
  addSolid(scene, makeBox({-2.1, kLength / 2 - 5, -0.05}, I, {2.1, kLength / 2, 0.05}), kTrackBed,
           noisy(0.33, 0.36, 0.38, 0.45, 0.03, o.seed + 1));
  const double trackCentre = -1.7, gauge = 1.435;
  for (double side : {-0.5, 0.5}) {
    addSolid(scene,
             makeBox({trackCentre + side * gauge, kLength / 2 - 5, 0.2}, I,
                     {0.035, kLength / 2, 0.08}),
             kRail, noisy(0.55, 0.56, 0.58, 0.1, 0.05, o.seed + 2));
  }
  Material wood = Material::plain(0.18, 0.25, 0.32).textured(Texture::Stripes, 0.15, 0.08);
  for (double y = -4.5; y < kLength - 5; y += 0.65) {
    addSolid(scene, makeBox({trackCentre, y, 0.06}, I, {1.3, 0.12, 0.06}), kSleeper, wood);
  }
  scene.nameObject(kTrackBed, "track bed");
  scene.nameObject(kRail, "rail");
  scene.nameObject(kSleeper, "sleeper");

  // Platform, its yellow band, walls, ceiling.
  addSolid(scene, makeBox({3.0, kLength / 2 - 5, kPlatformHeight / 2}, I, {3.0, kLength / 2, kPlatformHeight / 2}),
           kPlatform, noisy(0.55, 0.57, 0.58, 0.2, 0.05, o.seed + 3));
  addSolid(scene,
           makeBox({(kBandInner + kBandOuter) / 2, kLength / 2 - 5, kPlatformHeight + 0.002}, I,
                   {(kBandOuter - kBandInner) / 2, kLength / 2, 0.002}),
           kBand, noisy(0.08, 0.78, 0.9, 0.08, 0.02, o.seed + 4));
  s.bandOutline = {{kBandInner, -5.0, kPlatformHeight}, {kBandOuter, -5.0, kPlatformHeight},
                   {kBandOuter, kLength - 5, kPlatformHeight}, {kBandInner, kLength - 5, kPlatformHeight}};
  Material tiles = Material::plain(0.7, 0.68, 0.62).textured(Texture::Checker, 0.1, 0.3);
  addSolid(scene, makeBox({-4.3, kLength / 2 - 5, 2.5}, I, {0.1, kLength / 2, 2.6}), kFarWall, tiles);
  addSolid(scene, makeBox({6.1, kLength / 2 - 5, 2.5}, I, {0.1, kLength / 2, 2.6}), kBackWall, tiles);
  addSolid(scene, makeBox({0.9, kLength / 2 - 5, 5.1}, I, {5.3, kLength / 2, 0.1}), kCeiling,
           noisy(0.5, 0.5, 0.5, 0.15, 0.2, o.seed + 5));
  addSolid(scene, makeBox({0.9, kLength - 4.9, 2.5}, I, {5.3, 0.1, 2.6}), kEndWall,
           noisy(0.25, 0.25, 0.27, 0.2, 0.2, o.seed + 6));
  scene.nameObject(kPlatform, "platform");
  scene.nameObject(kBand, "yellow band");
  scene.nameObject(kFarWall, "far wall");
  scene.nameObject(kBackWall, "back wall");
  scene.nameObject(kCeiling, "ceiling");
  scene.nameObject(kEndWall, "end wall");

  // Poles and benches on the platform.
  const Material steel = noisy(0.45, 0.45, 0.42, 0.05, 0.1, o.seed + 7);
  for (double y = 6.0; y < kLength - 10; y += 9.0) {
    const double h = 5.0 - kPlatformHeight;
    addSolid(scene, std::make_unique<Cylinder>(Eigen::Vector3d(3.2, y, kPlatformHeight + h / 2), I, 0.1, h / 2),
             kPole, steel);
  }
  const Material benchWood = Material::plain(0.15, 0.3, 0.45).textured(Texture::Stripes, 0.1, 0.05);
  for (double y = 14.0; y < 60.0; y += 18.0) {
    addSolid(scene, makeBox({5.2, y, kPlatformHeight + 0.45}, I, {0.25, 0.9, 0.03}), kBench, benchWood);
    addSolid(scene, makeBox({5.45, y, kPlatformHeight + 0.75}, I, {0.03, 0.9, 0.25}), kBench, benchWood);
    for (double dy : {-0.75, 0.75})
      addSolid(scene, makeBox({5.2, y + dy, kPlatformHeight + 0.21}, I, {0.2, 0.03, 0.21}), kBench, steel);
  }
  scene.nameObject(kPole, "pole");
  scene.nameObject(kBench, "bench");

  // Camera on the platform near its edge, looking along the track, with a seeded jitter.
  const double focal = 1000.0 * o.width / 1280.0;
  const Eigen::Vector3d eye(1.4 + 0.3 * u(rng), -3.0, 4.2 + 0.2 * u(rng));
  const Eigen::Vector3d target(-0.4 + 0.8 * u(rng), 30.0, 1.2 + 0.6 * u(rng));
  s.camera = PinholeCamera::lookAt(Intrinsics::centred(o.width, o.height, focal), eye, target,
                                   Eigen::Vector3d::UnitZ(), 2.0 * u(rng));

  // The person holding the item, facing the camera.
  const bool knife = o.item.empty() ? (o.seed % 2 == 0) : o.item == "knife";
  const double angle = o.angleDeg.value_or(40.0 * u(rng));
  const Eigen::Vector3d holderFoot(2.3 + 0.4 * u(rng), 9.0 + 1.5 * u(rng), kPlatformHeight);
  const Eigen::Vector3d toCamera = (eye - holderFoot).normalized();
  const double holderYaw = std::atan2(toCamera.y(), toCamera.x()) - M_PI / 2;
  addPerson(scene, holderFoot, holderYaw, kHolder, clothing(rng), 1.75);
  scene.nameObject(kHolder, "person holding an item");
  const Eigen::Vector3d flatToCamera = Eigen::Vector3d(toCamera.x(), toCamera.y(), 0.0).normalized();
  const Eigen::Vector3d itemCentre = holderFoot + Eigen::Vector3d(0, 0, 1.25) + 0.3 * flatToCamera;
  // The item's axis turns in the plane facing the camera, from the image's vertical.
  const Eigen::Vector3d viewDir = (itemCentre - eye).normalized();
  const Eigen::Vector3d imageUp = -s.camera.cvFromWorld().row(1).transpose();
  const Eigen::Vector3d upInPlane = (imageUp - imageUp.dot(viewDir) * viewDir).normalized();
  const Eigen::Vector3d axis =
      Eigen::AngleAxisd(angle * kDeg, -viewDir).toRotationMatrix() * upInPlane;
  addHeldItem(scene, knife, itemCentre, axis, -viewDir, 1.0, o.seed, kItem, kItemHandle, kHolder,
              Material::plain(0.42, 0.52, 0.68));
  scene.nameObject(kItem, knife ? "knife blade" : "umbrella canopy");
  scene.nameObject(kItemHandle, knife ? "knife handle" : "umbrella handle");
  ItemTruth item;
  item.objectId = kItem;
  item.label = knife ? "knife" : "umbrella";
  item.angleDeg = angle;
  item.centre = s.camera.toVigilPoint(itemCentre);
  item.axis = s.camera.toVigilDirection(axis);
  s.items.push_back(item);
  s.people.push_back({kHolder, holderFoot, false});

  for (const ObjectInfo& info : walkerNames(o.seed)) scene.nameObject(info.id, info.name);
  scene.build();
  s.walkers = buildWalkers(o, o.timeSeconds, &s.people);

  // Long-range rig of the thesis: lights 7.9 m apart beside the camera, aimed at the item.
  s.rig = cameraLightRig(o, 3.95, item.centre, o.nearLights.value_or(true), 0.8);
  s.rig.beamSigmaDeg = 12.0;  // spotlights: they light the target, not the whole station
  s.sensor.noiseSigma = o.noiseSigma;
  addWorldAxisVps(s, VpLabel::Tracks);
  return s;
}

}  // namespace

const char* toString(SceneKind kind) {
  switch (kind) {
    case SceneKind::Board: return "board";
    case SceneKind::Knife: return "knife";
    case SceneKind::Umbrella: return "umbrella";
    case SceneKind::Station: return "station";
    case SceneKind::Furniture: return "furniture";
  }
  return "station";
}

SceneKind sceneKindFromString(const std::string& name) {
  for (SceneKind k : {SceneKind::Board, SceneKind::Knife, SceneKind::Umbrella, SceneKind::Station,
                      SceneKind::Furniture})
    if (name == toString(k)) return k;
  throw InputError("unknown scene \"" + name + "\" (known: board, knife, umbrella, station, furniture)");
}

void SceneOptions::check() const {
  checkInput(width >= 16 && height >= 16 && width <= 8192 && height <= 8192,
             "image size must lie between 16 and 8192 pixels a side, got " +
                 sizeToString(width, height));
  checkInput(lightCount >= 2 && lightCount <= 8,
             "the rig has 2 to 8 lights, got " + std::to_string(lightCount));
  checkInput(ambient >= 0.0 && ambient <= 1.0 && std::isfinite(ambient),
             "ambient must lie in [0, 1], got " + std::to_string(ambient));
  checkInput(noiseSigma >= 0.0 && noiseSigma <= 50.0 && std::isfinite(noiseSigma),
             "noise sigma must lie in [0, 50] grey levels, got " + std::to_string(noiseSigma));
  checkInput(!angleDeg || (std::isfinite(*angleDeg) && std::abs(*angleDeg) <= 360.0),
             "angle must lie in [-360, 360] degrees");
  checkInput(std::isfinite(timeSeconds) && timeSeconds >= 0.0, "time must be >= 0 seconds");
  if (kind == SceneKind::Furniture) {
    checkInput(item.empty() || item == "bench" || item == "shelter" || item == "dustbin",
               "unknown furniture \"" + item + "\" (known: bench, shelter, dustbin)");
  } else {
    checkInput(item.empty() || item == "knife" || item == "umbrella",
               "unknown item \"" + item + "\" (known: knife, umbrella)");
  }
}

SimScene buildScene(const SceneOptions& options) {
  options.check();
  switch (options.kind) {
    case SceneKind::Board: return buildBoard(options);
    case SceneKind::Knife: return buildCloseUp(options, true);
    case SceneKind::Umbrella: return buildCloseUp(options, false);
    case SceneKind::Station: return buildStation(options);
    case SceneKind::Furniture: return buildFurniture(options);
  }
  return buildStation(options);
}

std::optional<double> floorLevel(SceneKind kind) {
  if (kind == SceneKind::Station) return kPlatformHeight;
  return std::nullopt;
}

}  // namespace vigil::sim
