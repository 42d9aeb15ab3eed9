// The station's people (sim_scene.h): the walkers' routes, a pure function of (seed, time),
// their figures, and the yellow band they visit with its ground truth. Split from the scene
// builders because the live station calls buildWalkers for every frame.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "vigil/core/error.h"
#include "sim_builders.h"

namespace vigil::sim {

void addPerson(Scene& scene, const Eigen::Vector3d& foot, double yaw, int id,
               const Material& clothes, double height) {
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double k = height / 1.75;
  const Material trousers = Material::plain(0.2, 0.15, 0.12).textured(Texture::Noise, 0.2, 0.03);
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector3d leg = foot + r * Eigen::Vector3d(0.1 * side * k, 0.0, 0.43 * k);
    addSolid(scene, std::make_unique<Cylinder>(leg, r, 0.075 * k, 0.43 * k), id, trousers);
    const Eigen::Vector3d arm = foot + r * Eigen::Vector3d(0.27 * side * k, 0.0, 1.18 * k);
    addSolid(scene, std::make_unique<Cylinder>(arm, r, 0.05 * k, 0.3 * k), id, clothes);
  }
  addSolid(scene,
           std::make_unique<Ellipsoid>(foot + Eigen::Vector3d(0, 0, 1.2 * k), r,
                                       Eigen::Vector3d(0.22, 0.14, 0.34) * k),
           id, clothes);
  addSolid(scene, std::make_unique<Sphere>(foot + Eigen::Vector3d(0, 0, 1.63 * k), 0.11 * k), id,
           Material::plain(0.42, 0.52, 0.68));
}

namespace {

// Walking people: positions are a pure function of (seed, time). Walkers 2.. stroll along
// lanes well inside the platform. Walkers 0 and 1 ("band crossers") follow a fixed route:
// back and forth along a lane at X = lane between Y = near and Y = far, once every
// kCrossPeriod seconds, and at each near turn they step sideways onto the yellow band
// (X = band centre), stay kDwell seconds and step back. Their near turns are at
// kFirstCrossing + i * kCrossPeriod / 2 + k * kCrossPeriod (walker i), so the two never
// stand on the band together and every visit happens close to the camera, where a foot
// point can be placed on the band. Before their route starts they walk (straight) from
// where the earlier, sinusoidal version of the walkers stood at t = 0, so a station frame
// at t = 0 is unchanged.
constexpr double kCrossPeriod = 24.0;    // s, one near turn (band visit) per period
constexpr double kFirstCrossing = 22.0;  // s, walker 0's first near turn
constexpr double kDwell = 2.0;           // s on the band centre line
constexpr double kSideSpeed = 0.7;       // m/s stepping sideways
constexpr double kBandCentre = 0.5 * (kBandInner + kBandOuter);

struct Walker {
  double lane, weave, weavePeriod, phase, y0, y1, speed;
  double height;
  Material clothes;
  bool crosser = false;
  double nearY = 0.0, farY = 0.0;  // crossers' route
  double firstTurn = 0.0;          // crossers: time of the first near turn
};

std::vector<Walker> makeWalkers(std::uint32_t seed) {
  std::mt19937 rng(seed * 7919u + 17u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Walker> out;
  for (int i = 0; i < 5; ++i) {
    Walker w;
    const bool weaver = i < 2;
    w.lane = weaver ? 1.7 + 0.3 * u(rng) : 2.0 + 3.0 * u(rng);
    w.weave = weaver ? 1.45 + 0.1 * u(rng) : 0.2 * u(rng);
    w.weavePeriod = 20.0 + 15.0 * u(rng);
    w.phase = 2.0 * M_PI * u(rng);
    w.y0 = 5.0 + 5.0 * u(rng);
    w.y1 = 25.0 + 20.0 * u(rng);
    w.speed = 0.9 + 0.6 * u(rng);
    w.height = 1.6 + 0.3 * u(rng);
    w.clothes = clothing(rng);
    if (weaver) {
      // A separate stream, so that the draws above (and the t = 0 frame) stay as they were.
      std::mt19937 route(seed * 104729u + 31u * static_cast<std::uint32_t>(i) + 7u);
      std::uniform_real_distribution<double> v(0.0, 1.0);
      w.crosser = true;
      w.nearY = 6.0 + 2.0 * v(route);
      w.farY = w.nearY + 10.0 + 4.0 * v(route);
      w.firstTurn = kFirstCrossing + 0.5 * kCrossPeriod * i;
    }
    out.push_back(w);
  }
  return out;
}

// The earlier sinusoidal weave; kept for strollers and as the crossers' start at t = 0.
Eigen::Vector2d weaveFoot(const Walker& w, double t, bool* outward) {
  const double span = w.y1 - w.y0;
  const double travel = std::fmod(w.speed * t + w.phase * span, 2.0 * span);
  *outward = travel < span;
  const double y = *outward ? w.y0 + travel : w.y1 - (travel - span);
  const double x = w.lane - w.weave * 0.5 * (1.0 + std::sin(2.0 * M_PI * t / w.weavePeriod + w.phase));
  return {std::max(0.25, x), y};
}

// A band crosser's route from its start (the far end, one half period before its first
// near turn) on.
Eigen::Vector2d crosserRoute(const Walker& w, double t, bool* outward) {
  const double half = 0.5 * kCrossPeriod;
  // Time from the nearest near turn, in [-half, half).
  const double tau = std::fmod(t - w.firstTurn + 100.0 * kCrossPeriod + half, kCrossPeriod) - half;
  *outward = tau >= 0.0;
  const double y = w.nearY + (w.farY - w.nearY) * std::abs(tau) / half;
  const double move = (w.lane - kBandCentre) / kSideSpeed;  // s to step across
  const double a = std::abs(tau) - 0.5 * kDwell;             // s since leaving the centre line
  const double x = a <= 0.0 ? kBandCentre : a >= move ? w.lane : kBandCentre + kSideSpeed * a;
  return {x, y};
}

Eigen::Vector3d walkerFoot(const Walker& w, double t, double* yaw) {
  bool outward = true;
  Eigen::Vector2d p;
  if (!w.crosser) {
    p = weaveFoot(w, t, &outward);
  } else {
    const double routeStart = w.firstTurn - 0.5 * kCrossPeriod;
    if (t >= routeStart) {
      p = crosserRoute(w, t, &outward);
    } else {  // walking from the t = 0 position to the route's start
      bool unused = true;
      const Eigen::Vector2d from = weaveFoot(w, 0.0, &unused);
      const Eigen::Vector2d to = crosserRoute(w, routeStart, &unused);
      p = from + (to - from) * (t / routeStart);
      outward = to.y() >= from.y();
      if (t == 0.0) weaveFoot(w, 0.0, &outward);  // facing as the earlier walkers did
    }
  }
  if (yaw) *yaw = outward ? 0.0 : M_PI;
  return {p.x(), p.y(), kPlatformHeight};
}


}  // namespace

std::vector<ObjectInfo> walkerNames(std::uint32_t seed) {
  std::vector<ObjectInfo> out;
  const size_t n = makeWalkers(seed).size();
  for (size_t i = 0; i < n; ++i)
    out.push_back({kFirstWalker + static_cast<int>(i), "walking person " + std::to_string(i + 1)});
  return out;
}

Scene buildWalkers(const SceneOptions& options, double t, std::vector<PersonTruth>* people) {
  Scene scene;
  if (options.kind != SceneKind::Station) {
    scene.build();
    return scene;
  }
  const std::vector<Walker> walkers = makeWalkers(options.seed);
  for (size_t i = 0; i < walkers.size(); ++i) {
    double yaw = 0.0;
    const Eigen::Vector3d foot = walkerFoot(walkers[i], t, &yaw);
    const int id = kFirstWalker + static_cast<int>(i);
    addPerson(scene, foot, yaw, id, walkers[i].clothes, walkers[i].height);
    if (people) people->push_back({id, foot, true, onYellowBand(foot)});
  }
  scene.build();
  return scene;
}

bool onYellowBand(const Eigen::Vector3d& foot) {
  return foot.x() >= kBandInner && foot.x() <= kBandOuter && foot.y() >= -5.0 &&
         foot.y() <= kLength - 5.0 && std::abs(foot.z() - kPlatformHeight) < 0.05;
}

std::vector<Eigen::Vector2d> bandInImage(const SimScene& scene, double margin) {
  std::vector<Eigen::Vector2d> out;
  if (scene.options.kind != SceneKind::Station) return out;
  const double nearY = std::max(-5.0, scene.camera.centre().y() + 1.0), farY = kLength - 5.0;
  const double inner = kBandInner - margin, outer = kBandOuter + margin;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(inner, nearY, kPlatformHeight), Eigen::Vector3d(outer, nearY, kPlatformHeight),
                                   Eigen::Vector3d(outer, farY, kPlatformHeight), Eigen::Vector3d(inner, farY, kPlatformHeight)}) {
    const auto px = scene.camera.project(p);
    if (!px) return {};
    out.push_back(*px);
  }
  return out;
}

std::vector<BandVisit> bandVisits(const SceneOptions& options, double seconds, double fps) {
  checkInput(std::isfinite(seconds) && seconds >= 0.0 && std::isfinite(fps) && fps > 0.0,
             "band visits need a duration >= 0 s and a frame rate > 0");
  std::vector<BandVisit> visits;
  if (options.kind != SceneKind::Station) return visits;
  const std::vector<Walker> walkers = makeWalkers(options.seed);
  const auto frames = static_cast<long>(std::floor(seconds * fps + 1e-9));
  for (size_t i = 0; i < walkers.size(); ++i) {
    const int id = kFirstWalker + static_cast<int>(i);
    bool inside = false;
    for (long k = 0; k <= frames; ++k) {
      const double t = static_cast<double>(k) / fps;
      const bool now = onYellowBand(walkerFoot(walkers[i], t, nullptr));
      if (now && !inside) visits.push_back({id, k, t, -1, -1.0});
      if (!now && inside) visits.back().lastFrame = k - 1, visits.back().leave = (k - 1) / fps;
      inside = now;
    }
  }
  std::sort(visits.begin(), visits.end(),
            [](const BandVisit& a, const BandVisit& b) { return a.firstFrame < b.firstFrame; });
  return visits;
}

}  // namespace vigil::sim
