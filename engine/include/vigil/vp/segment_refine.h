#pragma once
// Sub-pixel edge tracing and re-fitting of line segments on the full-resolution image (used
// by the VP detector and by the k1 estimate from line straightness).
//
// LSD runs on a reduced copy, and on aliased near-axis edges its segments lean towards the
// pixel axes; far VPs are decided by a fraction of a pixel over a segment's length. Each
// segment is re-fitted to the edge itself: along its normal, the peak of the directional
// derivative (the edge's own polarity) is found with parabolic sub-pixel interpolation,
// and a weighted total-least-squares line through those edge points, with outliers
// dropped, replaces the segment when it stays within a pixel or two of it.
#include <opencv2/core.hpp>
#include <vector>

namespace vigil {

// The image's derivatives, computed once per image (8-bit grey in, float gradients out).
struct EdgeGradient {
  cv::Mat gx, gy;  // CV_32F, of the lightly smoothed image
};
EdgeGradient edgeGradient(const cv::Mat& grey8);

// A sub-pixel point of an edge and its strength (the derivative's peak, grey levels / px).
struct EdgePoint {
  double x = 0, y = 0, strength = 0;
};

// Edge points along the segment (ax, ay) - (bx, by): up to `maxSamples` positions away from
// its ends, each the peak of the derivative across the segment (the polarity that dominates
// the segment) within `reach` px, interpolated to sub-pixel; peaks weaker than a third of
// the median and positions without an interior peak are left out. A curved edge is traced
// as it is, not as the segment's chord, as long as it stays within `reach`.
std::vector<EdgePoint> traceEdge(const EdgeGradient& g, double ax, double ay, double bx, double by,
                                 int reach = 2, int maxSamples = 96);

// Re-fits each segment (x1, y1, x2, y2 in image pixels) in place; a segment whose edge
// cannot be traced (too weak, too few points, moved too far) is left as it was.
void refineSegments(const EdgeGradient& g, std::vector<cv::Vec4f>& segments);

}  // namespace vigil
