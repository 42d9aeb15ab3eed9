#pragma once
// A VP test bench that differs from the simulated station (issue "VPs that hold on scenes
// nobody tuned for"): station-like man-made scenes built from planar pieces (rails,
// sleepers, platform edge, band, poles, canopy beams, benches, wall joints) seen by a
// pinhole camera with random yaw, pitch (±25°), roll (±15°) and focal length (600–2000 px),
// and drawn either as thin anti-aliased lines of random, often low, contrast ("lines") or as
// filled, textured surfaces whose boundaries are the edges ("textured"). Per scene, at
// random: heavy clutter (random segments and arcs), people-sized occluders, few or short
// lines, a dark frame (low gain, strong noise), and secondary VPs that are not Manhattan:
// an escalator/stair rising at 20–35° (off the horizon) and a wall turned 20–70° about the
// vertical (on the horizon). The VPs are exact: K R d of each direction d.
//
// Two halves drawn from the same distribution with disjoint seeds: `Tuning` may be looked at
// while developing a detector; `HeldBack` must only be scored, never tuned on.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vigil/core/vanishing_point.h"

namespace vigil {

enum class VpBenchHalf { Tuning, HeldBack };

// "tuning", "held-back".
const char* toString(VpBenchHalf half);

struct VpBenchTruth {
  VanishingPoint vp;       // label Tracks, Horizontal, Vertical or Other (secondary)
  std::string name;        // "tracks", "horizontal", "vertical", "stairs", "turned-wall"
  int segments = 0;        // visible edges that run to it (before occlusion)
  double visiblePx = 0.0;  // their total projected length
  // Scored only when the image shows enough of it (≥ 3 edges and ≥ 0.15 diagonals).
  bool scorable = false;
};

struct VpBenchScene {
  cv::Mat image;  // 8-bit grey, width × height
  double focal = 0, cx = 0, cy = 0;  // pixels; principal point at the image centre
  double yawDeg = 0, pitchDeg = 0, rollDeg = 0;
  std::vector<VpBenchTruth> truth;
  Eigen::Vector3d horizon = Eigen::Vector3d::Zero();  // a x + b y + c = 0, (a, b) unit
  std::string render;  // "lines" or "textured"
  bool clutter = false, occluders = false, sparse = false, dark = false;
};

// Scene `index` (0-based) of a half; deterministic. Throws InputError for a size below
// 160×120 or a negative index.
VpBenchScene makeVpBenchScene(VpBenchHalf half, int index, int width = 1280, int height = 960);

}  // namespace vigil
