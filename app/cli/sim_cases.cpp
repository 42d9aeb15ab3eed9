#include "sim_cases.h"

#include <algorithm>
#include <cmath>

namespace vigil::cli {

std::vector<SimCase> makeSimCases(std::uint32_t seed, int count) {
  std::vector<SimCase> out;
  const sim::SceneKind kinds[3] = {sim::SceneKind::Board, sim::SceneKind::Knife,
                                   sim::SceneKind::Umbrella};
  for (int i = 0; i < 3 * count; ++i) {
    // One generator per case from (seed, i): a case does not depend on the count.
    std::seed_seq seq{seed, static_cast<std::uint32_t>(i), 0x5649u};
    std::mt19937 rng(seq);
    SimCase c;
    c.index = i;
    c.kind = kinds[i % 3];
    c.sceneSeed = rng();
    const double range = c.kind == sim::SceneKind::Board ? 30.0 : 90.0;
    c.angleDeg = std::uniform_real_distribution<double>(-range, range)(rng);
    c.rectSeed = rng();
    out.push_back(c);
  }
  return out;
}

sim::SceneOptions sceneOptions(const SimCase& c, int width, int height, int lights,
                               double ambient, double noise) {
  sim::SceneOptions o;
  o.kind = c.kind;
  o.seed = c.sceneSeed;
  o.angleDeg = c.angleDeg;
  o.width = width;
  o.height = height;
  o.lightCount = lights;
  o.ambient = ambient;
  o.noiseSigma = noise;
  return o;
}

cv::Rect looseRectangle(const cv::Rect& box, std::mt19937& rng, const cv::Size& image,
                        double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  const int left = static_cast<int>(std::round(box.width * u(rng)));
  const int right = static_cast<int>(std::round(box.width * u(rng)));
  const int top = static_cast<int>(std::round(box.height * u(rng)));
  const int bottom = static_cast<int>(std::round(box.height * u(rng)));
  return cv::Rect(box.x - left, box.y - top, box.width + left + right, box.height + top + bottom) &
         cv::Rect(0, 0, image.width, image.height);
}

double meanNormalErrorDeg(const NormalMap& m, const cv::Rect& patch, const sim::RenderedSet& set,
                          int id, int* validOut) {
  double sum = 0.0;
  int valid = 0;
  for (int y = 0; y < patch.height; ++y) {
    for (int x = 0; x < patch.width; ++x) {
      const int gx = x + patch.x, gy = y + patch.y;
      if (set.buffers.objectId.at<std::uint8_t>(gy, gx) != id) continue;
      if (!m.mask.at<std::uint8_t>(y, x)) continue;
      const cv::Vec3f t = set.buffers.normals.at<cv::Vec3f>(gy, gx);
      double c;
      if (m.full3d()) {
        c = m.nx.at<float>(y, x) * t[0] + m.ny.at<float>(y, x) * t[1] + m.nz.at<float>(y, x) * t[2];
      } else {
        const double len = std::hypot(t[0], t[2]);
        if (len < 1e-6) continue;
        c = (m.nx.at<float>(y, x) * t[0] + m.nz.at<float>(y, x) * t[2]) / len;
      }
      sum += std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
      ++valid;
    }
  }
  if (validOut) *validOut = valid;
  return valid ? sum / valid : -1.0;
}

}  // namespace vigil::cli
