#pragma once
// The item inside an operator's loose rectangle (10–25 % margin, over clothing or a textured
// wall): its pixels, principal axis and extent. The items are bars (blades, folded umbrellas,
// the thesis's shapes): the search scores oriented bands through the rectangle's middle by how
// homogeneous their colour and texture are and how much they differ from both sides (bands
// mostly in shadow excluded), keeps the band's pixels that resemble the bar more than either
// side, and trims the ends (hands, handles) to the slices as wide as the bar.
#include <opencv2/core.hpp>
#include <vector>

#include "vigil/photometric/normal_map.h"

namespace vigil {

struct ItemRegion {
  cv::Mat mask;          // CV_8U over the analysed patch: 255 on the item
  cv::Rect roi;          // the operator's rectangle, in patch coordinates
  cv::Point2d centre;    // patch coordinates
  // Principal axis in the image, degrees counter-clockwise from the vertical, in (-90, 90].
  double axisAngleDeg = 0.0;
  double length = 0.0;   // extent along the axis (px, 2nd–98th percentile)
  double width = 0.0;    // extent across it (px)
  double crossOffset = 0.0;  // middle of the cross extent relative to centre (px)
  bool fallback = false;     // segmentation failed: the rectangle's inner part was used
  int pixels() const { return mask.empty() ? 0 : cv::countNonZero(mask); }
};

// colour: 8-bit BGR patch (the mean of the lit frames) containing roi with some context
// around it; normals: the same patch's normal map. Throws InputError on an empty or outside
// roi.
ItemRegion findItem(const cv::Mat& colour, const NormalMap& normals, const cv::Rect& roi);

// The same in two steps: what the search takes from the colour alone (its colour and texture
// features, full size and reduced), which needs no normals and so can be computed while they
// are solved; then the search with the normals. findItem(colour, normals, roi) is
// findItem(itemColour(colour, roi), normals).
struct ItemColour {
  cv::Mat colour;                  // the patch (shared, not copied)
  cv::Rect roi;
  std::vector<cv::Mat> planes;     // CV_32F B, G, R, texture, each over its spread
  std::vector<cv::Mat> reduced;    // the same on the search's reduced grid
};
ItemColour itemColour(const cv::Mat& colour, const cv::Rect& roi);
ItemRegion findItem(const ItemColour& colour, const NormalMap& normals);

}  // namespace vigil
