#pragma once
// Small comparisons of images for tests.
#include <opencv2/core.hpp>

namespace vigil::test {

// Number of elements (pixels × channels) where a and b differ.
inline int differingValues(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff = a != b;
  return cv::countNonZero(diff.reshape(1));
}

}  // namespace vigil::test
