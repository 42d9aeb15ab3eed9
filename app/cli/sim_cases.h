#pragma once
// Randomised simulated cases shared by classify-eval and train-classifier: board shapes at
// ±30°, a knife or umbrella held at -90..90°, loose operator rectangles (10–25 % margin drawn
// per side), 20 % ambient and noise σ = 2 by default. Case i of a run depends only on (seed, i),
// so any single case can be rendered again with `vigil-cli render`.
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "vigil/hw/sim/render_set.h"
#include "vigil/photometric/normal_map.h"

namespace vigil::cli {

struct SimCase {
  int index = 0;
  sim::SceneKind kind = sim::SceneKind::Board;
  std::uint32_t sceneSeed = 1;
  double angleDeg = 0.0;
  std::uint32_t rectSeed = 0;  // draws the rectangles' margins
};

// `count` cases of each of board, knife and umbrella, interleaved, from `seed`.
std::vector<SimCase> makeSimCases(std::uint32_t seed, int count);

// Scene options of a case (lights, size, ambient, noise as given).
sim::SceneOptions sceneOptions(const SimCase& c, int width, int height, int lights,
                               double ambient, double noise);

// A loose rectangle around box: each side moved out by U(lo, hi) of the box's size along it,
// clipped to the image.
cv::Rect looseRectangle(const cv::Rect& box, std::mt19937& rng, const cv::Size& image,
                        double lo = 0.10, double hi = 0.25);

// Mean angle (degrees) between the estimated and true normals over the valid estimated pixels
// of object `id` inside `patch` (two lights: the truth projected into the x–z plane);
// *valid (optional) gets the count. Returns -1 when no pixel is valid.
double meanNormalErrorDeg(const NormalMap& normals, const cv::Rect& patch,
                          const sim::RenderedSet& set, int id, int* valid = nullptr);

}  // namespace vigil::cli
