#pragma once
// Internal to engine/vp: LSD segments that continue each other joined into one.
#include <opencv2/core.hpp>
#include <vector>

namespace vigil::vpdetail {

// Joins segments that continue each other: directions within 3°, every endpoint within
// `offset` px of the other's line, gap along the line below max(8 px, 0.25 × the shorter
// length). The joined segment spans the extreme projections on the total-least-squares
// line of the endpoints.
std::vector<cv::Vec4f> joinCollinear(std::vector<cv::Vec4f> in, double offset);

}  // namespace vigil::vpdetail
