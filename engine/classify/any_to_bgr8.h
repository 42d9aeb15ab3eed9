#pragma once
// Private to engine/classify: any image the photometric inputs allow (8/16-bit, grey, BGR or
// BGRA) as 8-bit BGR, for the colour features. (segment::toBgr8 refuses 16-bit input.)
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace vigil::detail {

inline cv::Mat anyToBgr8(const cv::Mat& im) {
  cv::Mat out = im;
  if (im.depth() == CV_16U) im.convertTo(out, CV_8U, 1.0 / 257.0);
  if (out.channels() == 1) cv::cvtColor(out, out, cv::COLOR_GRAY2BGR);
  if (out.channels() == 4) cv::cvtColor(out, out, cv::COLOR_BGRA2BGR);
  return out;
}

}  // namespace vigil::detail
