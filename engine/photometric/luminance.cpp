#include "vigil/photometric/luminance.h"

#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"

namespace vigil {

cv::Mat toLuminance(const cv::Mat& image, double saturationLevel, const cv::Scalar& channelScale) {
  checkInput(!image.empty(), "the image is empty");
  const int depth = image.depth();
  const int channels = image.channels();
  checkInput(depth == CV_8U || depth == CV_16U || depth == CV_32F,
             "images must be 8-bit, 16-bit or float, got OpenCV depth " + std::to_string(depth));
  checkInput(channels == 1 || channels == 3 || channels == 4,
             "images must have 1, 3 or 4 channels, got " + std::to_string(channels));
  const double fullScale = depth == CV_8U ? 255.0 : depth == CV_16U ? 65535.0 : 1.0;

  cv::Mat f;
  image.convertTo(f, CV_32F, 1.0 / fullScale);
  cv::Mat saturated;  // any channel at or above the level, before scaling by intensities
  if (channels == 1) {
    saturated = f >= saturationLevel;
  } else {
    std::vector<cv::Mat> planes;
    cv::split(f, planes);
    cv::Mat maxPlane = planes[0].clone();
    for (int c = 1; c < std::min(channels, 3); ++c) cv::max(maxPlane, planes[c], maxPlane);
    saturated = maxPlane >= saturationLevel;
  }
  const bool scaled = channelScale != cv::Scalar();
  if (scaled) {
    for (int c = 0; c < std::min(channels, 3); ++c)
      checkInput(channelScale[c] > 0.0, "channel intensities must be positive");
  }
  cv::Mat grey;
  if (channels == 1) {
    grey = scaled ? f / channelScale[0] : f;
  } else {
    std::vector<cv::Mat> planes;
    cv::split(f, planes);
    const double w[3] = {0.114, 0.587, 0.299};  // B, G, R
    grey = cv::Mat::zeros(f.size(), CV_32F);
    for (int c = 0; c < 3; ++c)
      cv::scaleAdd(planes[c], w[c] / (scaled ? channelScale[c] : 1.0), grey, grey);
  }
  grey.setTo(1.0f, saturated);
  return grey;
}

}  // namespace vigil
