#pragma once
// Sub-pixel re-fitting of line segments on the full-resolution image (internal to engine/vp).
//
// LSD runs on a reduced copy, and on aliased near-axis edges its segments lean towards the
// pixel axes; far VPs are decided by a fraction of a pixel over a segment's length. Each
// segment is re-fitted to the edge itself: along its normal, the peak of the directional
// derivative (the edge's own polarity) is found with parabolic sub-pixel interpolation,
// and a weighted total-least-squares line through those edge points, with outliers
// dropped, replaces the segment when it stays within a pixel or two of it.
#include <opencv2/core.hpp>
#include <vector>

namespace vigil::vp_detail {

// The image's derivatives, computed once per image (8-bit grey in, float gradients out).
struct EdgeGradient {
  cv::Mat gx, gy;  // CV_32F, of the lightly smoothed image
};
EdgeGradient edgeGradient(const cv::Mat& grey8);

// Re-fits each segment (x1, y1, x2, y2 in image pixels) in place; a segment whose edge
// cannot be traced (too weak, too few points, moved too far) is left as it was.
void refineSegments(const EdgeGradient& g, std::vector<cv::Vec4f>& segments);

}  // namespace vigil::vp_detail
