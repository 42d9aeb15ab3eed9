#pragma once
// Frames of the photometric rig as grey luminance in units of the sensor's full scale.

#include <opencv2/core.hpp>

namespace vigil {

// Converts an 8-bit or 16-bit image (1, 3 or 4 channels, BGR order) to CV_32F luminance in
// [0, 1] of full scale (Rec. 601 weights). A pixel with any channel at or above
// saturationLevel of full scale comes out as exactly 1 (saturated), so a saturated colour
// channel cannot hide inside a moderate grey value. CV_32F input is taken as already in
// full-scale units. Throws InputError on an empty image or another depth/channel count.
// channelScale, when not empty, divides channel c (B, G, R order) before the conversion
// (light intensities of a dataset).
cv::Mat toLuminance(const cv::Mat& image, double saturationLevel = 0.98,
                    const cv::Scalar& channelScale = cv::Scalar());

}  // namespace vigil
