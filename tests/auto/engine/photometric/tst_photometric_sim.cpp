// Photometric stereo on the simulated station's renders (20 % ambient, noise σ = 2, 8-bit,
// textured board/clothing, cast shadows) against their exact ground-truth normals.

#include <gtest/gtest.h>
#include <cmath>
#include <iostream>

#include "vigil/hw/sim/render_set.h"
#include "vigil/photometric/luminance.h"
#include "vigil/photometric/photometric_stereo.h"

namespace vigil {
namespace {

struct ErrorStats {
  double mean = 0.0;
  double validFraction = 0.0;
};

// Mean angle between the estimate and the truth over the valid pixels of object `id`
// (two lights: both in the x–z plane, normalised).
ErrorStats errorOn(const NormalMap& m, const sim::RenderedSet& set, int id) {
  ErrorStats s;
  int total = 0, valid = 0;
  double sum = 0.0;
  for (int y = 0; y < m.height(); ++y) {
    for (int x = 0; x < m.width(); ++x) {
      if (set.buffers.objectId.at<std::uint8_t>(y, x) != id) continue;
      ++total;
      if (!m.mask.at<std::uint8_t>(y, x)) continue;
      const cv::Vec3f t = set.buffers.normals.at<cv::Vec3f>(y, x);
      double c;
      if (m.full3d()) {
        c = m.nx.at<float>(y, x) * t[0] + m.ny.at<float>(y, x) * t[1] + m.nz.at<float>(y, x) * t[2];
      } else {
        c = (m.nx.at<float>(y, x) * t[0] + m.nz.at<float>(y, x) * t[2]) / std::hypot(t[0], t[2]);
      }
      sum += std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
      ++valid;
    }
  }
  s.mean = valid ? sum / valid : 180.0;
  s.validFraction = total ? static_cast<double>(valid) / total : 0.0;
  return s;
}

NormalMap solveSet(const sim::RenderedSet& set, PhotometricOptions o = {}) {
  o.nearDistance = -set.sim.items.front().centre.z();
  o.focalPx = set.sim.camera.intrinsics().fx;
  return PhotometricStereo(set.sim.rig.lights, o).solveImages(set.lit, set.ambient);
}

sim::SceneOptions scene(sim::SceneKind kind, double angle, int lights = 2, bool nearLights = false) {
  sim::SceneOptions o;
  o.kind = kind;
  o.seed = 7;
  o.angleDeg = angle;
  o.width = 640;
  o.height = 480;
  o.lightCount = lights;
  o.nearLights = nearLights;
  return o;
}

TEST(PhotometricSim, BoardCurvedShapesWithinTwoDegrees) {
  for (double angle : {0.0, 25.0}) {
    const sim::RenderedSet set = sim::renderSet(scene(sim::SceneKind::Board, angle));
    const NormalMap m = solveSet(set);
    for (int id : {2, 3, 4}) {  // half-cylinder, prism, cuboid
      const ErrorStats e = errorOn(m, set, id);
      std::cout << "board angle " << angle << " object " << id << ": mean error " << e.mean
                << " deg over " << 100 * e.validFraction << " % valid" << std::endl;
      EXPECT_LE(e.mean, 2.0) << "object " << id << " angle " << angle;
      EXPECT_GT(e.validFraction, 0.8) << "object " << id << " angle " << angle;
    }
  }
}

TEST(PhotometricSim, HeldUmbrellaAndKnifeWithinTwoDegrees) {
  for (auto kind : {sim::SceneKind::Umbrella, sim::SceneKind::Knife}) {
    for (double angle : {0.0, 60.0}) {
      const sim::RenderedSet set = sim::renderSet(scene(kind, angle));
      const ErrorStats e = errorOn(solveSet(set), set, 10);
      std::cout << toString(kind) << " angle " << angle << ": mean error " << e.mean
                << " deg over " << 100 * e.validFraction << " % valid" << std::endl;
      EXPECT_LE(e.mean, 2.0) << toString(kind) << " " << angle;
      EXPECT_GT(e.validFraction, 0.8);
    }
  }
}

TEST(PhotometricSim, EdgePreservingSmoothingIsWhatBringsDarkCanopiesUnderTwoDegrees) {
  const sim::RenderedSet set = sim::renderSet(scene(sim::SceneKind::Umbrella, 0.0));
  PhotometricOptions raw;
  raw.smoothSigma = 0.0;
  const ErrorStats a = errorOn(solveSet(set, raw), set, 10), b = errorOn(solveSet(set), set, 10);
  std::cout << "umbrella canopy: " << a.mean << " deg unsmoothed, " << b.mean << " deg smoothed"
            << std::endl;
  EXPECT_GT(a.mean, 2.0 * b.mean);
}

TEST(PhotometricSim, NearLightsAndFourLights) {
  {
    const sim::RenderedSet set = sim::renderSet(scene(sim::SceneKind::Board, 0.0, 2, true));
    const ErrorStats e = errorOn(solveSet(set), set, 2);
    std::cout << "board near lights, half-cylinder: " << e.mean << " deg" << std::endl;
    EXPECT_LE(e.mean, 2.0);
  }
  {
    const sim::RenderedSet set = sim::renderSet(scene(sim::SceneKind::Board, 10.0, 4));
    const NormalMap m = solveSet(set);
    ASSERT_TRUE(m.full3d());
    const ErrorStats e = errorOn(m, set, 2);
    std::cout << "board 4 lights, half-cylinder (3D): " << e.mean << " deg" << std::endl;
    EXPECT_LE(e.mean, 2.0);
    EXPECT_GT(e.validFraction, 0.8);
  }
}

// A full frame solved again into its own buffers streams its stores (SSE2); a crop's solve
// does not. Both must give the same bits: 1280×960 and a 101-column crop of it.
TEST(PhotometricSim, StreamedFrameEqualsTheCropSolve) {
  sim::SceneOptions o = scene(sim::SceneKind::Board, 0.0);
  o.width = 1280;
  o.height = 960;
  const sim::RenderedSet set = sim::renderSet(o);
  PhotometricOptions raw;
  raw.smoothSigma = 0.0;
  const PhotometricStereo ps(set.sim.rig.lights, raw);
  std::vector<cv::Mat> frames;
  for (const cv::Mat& im : set.lit) frames.push_back(toLuminance(im));
  const cv::Mat ambient = toLuminance(set.ambient);
  NormalMap whole;
  ps.solve(frames, ambient, whole);
  ps.solve(frames, ambient, whole);  // into its own buffers again: the streamed path
  const cv::Rect crop(333, 211, 101, 77);
  std::vector<cv::Mat> parts;
  for (const cv::Mat& im : set.lit) parts.push_back(im(crop).clone());
  std::vector<cv::Mat> partFrames;
  for (const cv::Mat& im : parts) partFrames.push_back(toLuminance(im));
  const NormalMap part = ps.solve(partFrames, toLuminance(set.ambient(crop).clone()));
  EXPECT_EQ(cv::norm(whole.nx(crop), part.nx, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(whole.nz(crop), part.nz, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(whole.albedo(crop), part.albedo, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(whole.mask(crop), part.mask, cv::NORM_INF), 0.0);
  EXPECT_GT(whole.validFraction(), 0.5);
}

// Smoothing restricted to a region: the same normals there as smoothing everything (the
// filter reads the real pixels around the region; its range table spans the region's values,
// hence float rounding), unsmoothed ones outside it.
TEST(PhotometricSim, SmoothingRegionMatchesTheWholeImageInside) {
  const sim::RenderedSet set = sim::renderSet(scene(sim::SceneKind::Umbrella, 0.0));
  const PhotometricStereo ps(set.sim.rig.lights);
  PhotometricOptions raw;
  raw.smoothSigma = 0.0;
  const NormalMap all = ps.solveImages(set.lit, set.ambient);
  const NormalMap none = PhotometricStereo(set.sim.rig.lights, raw).solveImages(set.lit, set.ambient);
  const cv::Rect region(200, 120, 160, 200);
  const NormalMap some = ps.solveImages(set.lit, set.ambient, region);
  EXPECT_LT(cv::norm(all.nx(region), some.nx(region), cv::NORM_INF), 1e-5);
  EXPECT_LT(cv::norm(all.nz(region), some.nz(region), cv::NORM_INF), 1e-5);
  const cv::Rect outside(0, 0, 150, 100);
  EXPECT_EQ(cv::norm(none.nx(outside), some.nx(outside), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(all.nx(outside), some.nx(outside), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace vigil
