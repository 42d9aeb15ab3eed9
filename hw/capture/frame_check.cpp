#include "vigil/hw/capture/frame_check.h"

#include <string>

#include "vigil/core/error.h"

namespace vigil::hw {

cv::Rect checkedRegion(const cv::Rect& region, const cv::Size& frame) {
  const cv::Rect whole(0, 0, frame.width, frame.height);
  if (region.empty()) return whole;
  const cv::Rect clipped = region & whole;
  checkInput(!clipped.empty(), "the check region " + std::to_string(region.x) + "," +
                                   std::to_string(region.y) + "," + std::to_string(region.width) +
                                   "," + std::to_string(region.height) + " lies outside the " +
                                   sizeToString(frame.width, frame.height) + " frame");
  return clipped;
}

double brightnessRise(const cv::Mat& frame, const cv::Mat& base, const cv::Rect& region) {
  checkInput(!frame.empty() && !base.empty(), "a brightness rise needs two frames");
  checkInput(frame.size() == base.size() && frame.type() == base.type() && frame.depth() == CV_8U,
             "a brightness rise needs two 8-bit frames of one size and type");
  const cv::Rect r = checkedRegion(region, frame.size());
  const cv::Scalar a = cv::mean(frame(r)), b = cv::mean(base(r));
  double sum = 0.0;
  for (int c = 0; c < frame.channels(); ++c) sum += a[c] - b[c];
  return sum / frame.channels();
}

}  // namespace vigil::hw
