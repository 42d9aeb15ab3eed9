#pragma once
// The vanishing point of lines a technician draws by hand along edges that should meet (the
// rails, the platform edge), for checking a detected VP at commissioning: the least-squares
// intersection of the segments' lines (the smallest right singular vector of their
// homogeneous line vectors, after moving the origin to the image centre and scaling by the
// diagonal so that the problem is well conditioned; each line weighted by its length).
// Lines that are parallel in the image give a VP at infinity (w = 0). The residual says how
// well the lines agree: the length-weighted RMS distance (pixels) from the VP to the lines
// (for a VP at infinity: the RMS angle between the lines and its direction, converted to
// pixels over half the diagonal).

#include <opencv2/core.hpp>
#include <vector>

#include "vigil/core/vanishing_point.h"

namespace vigil {

struct ManualVp {
  VanishingPoint vp;
  double residualPx = 0.0;
};

// Throws InputError with fewer than two segments, a segment shorter than 2 px or not finite,
// or segments all on one line (no intersection defined).
ManualVp vpFromSegments(const std::vector<cv::Vec4d>& segments, int width, int height);

// The detected VP nearest to `manual` by the angle between their viewing rays (principal
// point at the image centre, focal in pixels), and that angle in degrees. Returns -1 and
// +inf when `detected` is empty.
std::pair<int, double> nearestVp(const VanishingPoint& manual, const std::vector<VanishingPoint>& detected,
                                 double focal, int width, int height);

}  // namespace vigil
