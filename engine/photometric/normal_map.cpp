#include "vigil/photometric/normal_map.h"

#include <algorithm>

namespace vigil {

double NormalMap::validFraction() const {
  if (mask.empty()) return 0.0;
  return static_cast<double>(cv::countNonZero(mask)) / static_cast<double>(mask.total());
}

double NormalMap::validFraction(const cv::Rect& region) const {
  if (mask.empty()) return 0.0;
  const cv::Rect r = region & cv::Rect(0, 0, mask.cols, mask.rows);
  if (r.empty()) return 0.0;
  return static_cast<double>(cv::countNonZero(mask(r))) / static_cast<double>(r.area());
}

double NormalMap::completedFraction() const {
  if (completed.empty()) return 0.0;
  return static_cast<double>(cv::countNonZero(completed)) / static_cast<double>(completed.total());
}

cv::Mat NormalMap::toColour() const {
  cv::Mat out(mask.size(), CV_8UC3, cv::Scalar::all(0));
  for (int y = 0; y < mask.rows; ++y) {
    const float* x0 = nx.ptr<float>(y);
    const float* z0 = nz.ptr<float>(y);
    const float* y0 = ny.empty() ? nullptr : ny.ptr<float>(y);
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    const std::uint8_t* c = completed.empty() ? nullptr : completed.ptr<std::uint8_t>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (!m[x] && !(c && c[x])) continue;
      auto q = [](float v) {
        return static_cast<std::uint8_t>(std::clamp(std::lround((v + 1.0f) * 127.5f), 0L, 255L));
      };
      o[x] = cv::Vec3b(q(z0[x]), y0 ? q(y0[x]) : 128, q(x0[x]));
    }
  }
  return out;
}

}  // namespace vigil
