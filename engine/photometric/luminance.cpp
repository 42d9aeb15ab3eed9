#include "vigil/photometric/luminance.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <type_traits>
#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"

namespace vigil {
namespace {

// 8/16-bit, 1/3/4 channels, no channel scaling: one pass per pixel (the general path below
// splits, converts and compares whole planes: a quarter of a rectangle's classification time).
// Agrees with the general path to the last bit of a float (OpenCV may fuse its multiply-adds).
template <typename T, int Cn>
void luminanceRows(const cv::Mat& image, float scale, float sat, cv::Mat& grey) {
  const float wb = 0.114f, wg = 0.587f, wr = 0.299f;
  for (int y = 0; y < image.rows; ++y) {
    const T* __restrict p = image.ptr<T>(y);
    float* __restrict g = grey.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      const T* q = p + Cn * x;
      if constexpr (Cn == 1) {
        const float v = static_cast<float>(q[0]) * scale;
        g[x] = v >= sat ? 1.0f : v;
      } else {
        const float b = static_cast<float>(q[0]) * scale, gr = static_cast<float>(q[1]) * scale,
                    r = static_cast<float>(q[2]) * scale;
        const float v = ((0.0f + b * wb) + gr * wg) + r * wr;
        g[x] = std::max(std::max(b, gr), r) >= sat ? 1.0f : v;
      }
    }
  }
}

// 8-bit: every channel value's weighted share and whether it saturates, from tables of 256
// entries made with the same float operations as luminanceRows, so the result is the same to
// the bit (no multiply per pixel; a rectangle's three images took a tenth of its analysis).
template <int Cn>
void luminanceRowsByte(const cv::Mat& image, float scale, float sat, cv::Mat& grey) {
  const float wb = 0.114f, wg = 0.587f, wr = 0.299f;
  std::array<float, 256> tb{}, tg{}, tr{}, t1{};
  std::array<bool, 256> saturates{};
  for (int k = 0; k < 256; ++k) {
    const float v = static_cast<float>(k) * scale;
    t1[k] = v;
    tb[k] = 0.0f + v * wb;
    tg[k] = v * wg;
    tr[k] = v * wr;
    saturates[k] = v >= sat;
  }
  for (int y = 0; y < image.rows; ++y) {
    const std::uint8_t* __restrict p = image.ptr<std::uint8_t>(y);
    float* __restrict g = grey.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      const std::uint8_t* q = p + Cn * x;
      if constexpr (Cn == 1) {
        g[x] = saturates[q[0]] ? 1.0f : t1[q[0]];
      } else {
        // A channel saturates when the brightest one does (the tables grow with the value).
        const std::uint8_t top = std::max(std::max(q[0], q[1]), q[2]);
        g[x] = saturates[top] ? 1.0f : (tb[q[0]] + tg[q[1]]) + tr[q[2]];
      }
    }
  }
}

template <typename T>
cv::Mat luminanceOnePass(const cv::Mat& image, double saturationLevel, double fullScale) {
  const float scale = static_cast<float>(1.0 / fullScale);
  const float sat = static_cast<float>(saturationLevel);
  cv::Mat grey(image.size(), CV_32F);
  if constexpr (std::is_same_v<T, std::uint8_t>) {
    switch (image.channels()) {
      case 1: luminanceRowsByte<1>(image, scale, sat, grey); break;
      case 3: luminanceRowsByte<3>(image, scale, sat, grey); break;
      default: luminanceRowsByte<4>(image, scale, sat, grey); break;
    }
    return grey;
  }
  switch (image.channels()) {
    case 1: luminanceRows<T, 1>(image, scale, sat, grey); break;
    case 3: luminanceRows<T, 3>(image, scale, sat, grey); break;
    default: luminanceRows<T, 4>(image, scale, sat, grey); break;
  }
  return grey;
}

}  // namespace

cv::Mat toLuminance(const cv::Mat& image, double saturationLevel, const cv::Scalar& channelScale) {
  checkInput(!image.empty(), "the image is empty");
  const int depth = image.depth();
  const int channels = image.channels();
  checkInput(depth == CV_8U || depth == CV_16U || depth == CV_32F,
             "images must be 8-bit, 16-bit or float, got OpenCV depth " + std::to_string(depth));
  checkInput(channels == 1 || channels == 3 || channels == 4,
             "images must have 1, 3 or 4 channels, got " + std::to_string(channels));
  const double fullScale = depth == CV_8U ? 255.0 : depth == CV_16U ? 65535.0 : 1.0;
  if (channelScale == cv::Scalar() && depth == CV_8U)
    return luminanceOnePass<std::uint8_t>(image, saturationLevel, fullScale);
  if (channelScale == cv::Scalar() && depth == CV_16U)
    return luminanceOnePass<std::uint16_t>(image, saturationLevel, fullScale);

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
