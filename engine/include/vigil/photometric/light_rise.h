#pragma once
// How much each light brightened a region over the ambient frame (commissioning's test
// sequence: a light frame that does not show its light is a light that did not switch, or
// a settle time too short for the camera's delay).

#include <opencv2/core.hpp>
#include <vector>

namespace vigil {

struct LightRise {
  double ambientLevel = 0;  // mean grey level of the region in the ambient frame (0..255)
  double litLevel = 0;      // the same in the light's frame
  double rise = 0;          // litLevel − ambientLevel
};

// One per lit frame, over `region` (pixels; clipped to the image). Throws InputError for an
// empty or non-8-bit-BGR ambient, a lit frame of another size or type, or a region that
// leaves nothing inside the image.
std::vector<LightRise> lightRises(const cv::Mat& ambient, const std::vector<cv::Mat>& lit, const cv::Rect& region);

}  // namespace vigil
