#pragma once
// One rendered set of the simulated station: the ambient frame, one frame per light and the
// exact ground truth, as `vigil-cli render` writes it:
//   ambient.png light1.png ... lightN.png   8-bit BGR frames (lights off / light k on)
//   gt_normals.tiff  float32, 3 samples per pixel = (x, y, z) of the unit normal in Vigil's
//                    camera frame (x right, y up, z towards the camera); 0 where no surface.
//                    cv::imread returns them in the order (z, y, x), as BGR.
//   gt_mask.png      8-bit object ids (truth.json "objects" names them; 0 = nothing)
//   truth.json       scene, seed, size, K, camera pose, lights, ROI and label of the held
//                    item, all items, vanishing points, objects, people (see truthJson).

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vigil/core/progress.h"
#include "vigil/hw/sim/sim_scene.h"

namespace vigil::sim {

struct RenderedSet {
  SimScene sim;
  GeometryBuffers buffers;
  cv::Mat ambient;              // CV_8UC3
  std::vector<cv::Mat> lit;     // CV_8UC3, one per light
  nlohmann::json truth;
};

// Renders every frame of a set. Noise of frame k is seeded from (seed, k).
RenderedSet renderSet(const SceneOptions& options, Progress& progress = Progress::none());

// The ground truth as JSON (see the file comment).
nlohmann::json truthJson(const SimScene& sim, const GeometryBuffers& buffers);

// Tight box around the visible pixels of an object id; empty when it is not visible.
cv::Rect visibleBox(const cv::Mat& objectIds, int id);

// Writes the set into folder (created if needed), all files or none. Throws OutputError.
void writeRenderSet(const RenderedSet& set, const std::string& folder);

// Noise seed of frame `index` (0 = ambient, k = light k) of a set rendered with `seed`.
std::uint64_t frameNoiseSeed(std::uint32_t seed, int index);

}  // namespace vigil::sim
