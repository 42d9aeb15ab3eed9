#pragma once
// Does a frame show its light? The brightness rise of a frame over another in a region: the
// mean, over the region's pixels and the three channels, of (frame − base) in grey levels.
// The capture sequence refuses a light frame whose rise over ambient is below a margin (a
// frame delivered late shows the old light state), and the test sequence measures each
// light's rise so that the margin can be set. Qt-free.

#include <opencv2/core.hpp>

namespace vigil::hw {

// The region clipped to the frame; an empty region is the whole frame. Throws InputError
// when the region lies outside the frame.
cv::Rect checkedRegion(const cv::Rect& region, const cv::Size& frame);

// Mean of (frame − base) over `region` (clipped; empty: whole frame), all channels. Both
// 8-bit, same size and type (InputError otherwise). Negative when the frame is darker.
double brightnessRise(const cv::Mat& frame, const cv::Mat& base, const cv::Rect& region = {});

}  // namespace vigil::hw
