#include "vigil/classify/item_depth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vigil/core/error.h"
#include "vigil/geometry/pinhole_camera.h"

namespace vigil {

const char* toString(DepthFallback f) {
  switch (f) {
    case DepthFallback::None: return "none";
    case DepthFallback::NoFrame: return "no-frame";
    case DepthFallback::BadFrame: return "bad-frame";
    case DepthFallback::BadIntrinsics: return "bad-intrinsics";
    case DepthFallback::NoValidDepth: return "no-valid-depth";
    case DepthFallback::NotCalibrated: return "not-calibrated";
  }
  return "none";
}

DepthFallback depthFallbackFromString(const std::string& name) {
  for (DepthFallback f : {DepthFallback::None, DepthFallback::NoFrame, DepthFallback::BadFrame,
                          DepthFallback::BadIntrinsics, DepthFallback::NoValidDepth, DepthFallback::NotCalibrated})
    if (name == toString(f)) return f;
  throw InputError("unknown depth fallback \"" + name + "\"");
}

void checkDepthImage(const DepthImage& d) {
  if (!d.colourFromDepth.matrix().allFinite())
    throw DepthRefused(DepthFallback::BadIntrinsics, "the depth camera's pose relative to the colour camera is not finite");
  if (d.depthMm.empty()) {
    if (d.cloud.empty()) throw DepthRefused(DepthFallback::BadFrame, "the depth frame is empty");
    return;
  }
  const cv::Mat& m = d.depthMm;
  if (m.type() != CV_16UC1)
    throw DepthRefused(DepthFallback::BadFrame, "the depth frame is not a 16-bit single-channel image of millimetres (type " +
                                                    cv::typeToString(m.type()) + ")");
  if (m.cols < 16 || m.rows < 16)
    throw DepthRefused(DepthFallback::BadFrame, "the depth frame is " + sizeToString(m.cols, m.rows) + ": at least 16×16 needed");
  if (!plausibleDepthFocal(d.fx, d.fy, m.cols) || !principalPointInside(d.cx, d.cy, m.cols, m.rows))
    throw DepthRefused(DepthFallback::BadIntrinsics,
                       "the depth camera's intrinsics (fx " + std::to_string(d.fx) + ", fy " + std::to_string(d.fy) +
                           ", cx " + std::to_string(d.cx) + ", cy " + std::to_string(d.cy) + ") are absurd for a " +
                           sizeToString(m.cols, m.rows) +
                           " frame: focal lengths in [0.2, 20] × the width, the principal point inside the frame");
}

cv::Mat registerDepth(const DepthImage& d, const ColourPinhole& colour, const cv::Rect& area) {
  checkDepthImage(d);
  checkInput(std::isfinite(colour.focalPx) && colour.focalPx > 0, "registering depth needs the colour camera's focal length");
  cv::Mat out(area.size(), CV_32F, cv::Scalar(0));
  const Eigen::Matrix3f R = d.colourFromDepth.linear().cast<float>();
  const Eigen::Vector3f t = d.colourFromDepth.translation().cast<float>();
  const auto f = static_cast<float>(colour.focalPx);
  const auto pcx = static_cast<float>(colour.principal.x - area.x), pcy = static_cast<float>(colour.principal.y - area.y);
  auto land = [&](const Eigen::Vector3f& pDepth) {
    const Eigen::Vector3f p = R * pDepth + t;
    const float z = -p.z();  // along the colour camera's axis
    if (!(z > 0.05f) || !std::isfinite(z)) return;
    const int u = static_cast<int>(std::lround(pcx + f * p.x() / z));
    const int v = static_cast<int>(std::lround(pcy - f * p.y() / z));
    if (u < 0 || v < 0 || u >= out.cols || v >= out.rows) return;
    float& cell = out.at<float>(v, u);
    if (cell == 0.0f || z < cell) cell = z;  // the nearest surface hides the others
  };
  if (d.depthMm.empty()) {
    for (const Eigen::Vector3f& p : d.cloud)
      if (p.allFinite()) land(p);
    return out;
  }
  const auto fx = static_cast<float>(d.fx), fy = static_cast<float>(d.fy);
  const auto cx = static_cast<float>(d.cx), cy = static_cast<float>(d.cy);
  for (int v = 0; v < d.depthMm.rows; ++v) {
    const auto* row = d.depthMm.ptr<std::uint16_t>(v);
    for (int u = 0; u < d.depthMm.cols; ++u) {
      if (row[u] == 0) continue;
      land(depthPixelToPoint(u, v, row[u] * 0.001f, fx, fy, cx, cy));
    }
  }
  return out;
}

double medianDepth(const cv::Mat& registered, const cv::Mat& mask, int minReadings, int* count) {
  checkInput(registered.type() == CV_32F && (mask.empty() || (mask.type() == CV_8U && mask.size() == registered.size())),
             "medianDepth: a CV_32F depth and a CV_8U mask of its size");
  std::vector<float> values;
  for (int v = 0; v < registered.rows; ++v) {
    const float* row = registered.ptr<float>(v);
    const std::uint8_t* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < registered.cols; ++u)
      if (row[u] > 0.0f && std::isfinite(row[u]) && (!m || m[u])) values.push_back(row[u]);
  }
  if (count) *count = static_cast<int>(values.size());
  if (static_cast<int>(values.size()) < std::max(1, minReadings))
    throw DepthRefused(DepthFallback::NoValidDepth, "no valid depth on the region (" + std::to_string(values.size()) +
                                                        " readings, at least " + std::to_string(std::max(1, minReadings)) +
                                                        " needed)");
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace vigil
