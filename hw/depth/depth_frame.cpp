#include <cmath>
#include <limits>

#include "vigil/core/error.h"
#include "vigil/geometry/pinhole_camera.h"
#include "vigil/hw/depth_source.h"

namespace vigil::hw {

void checkDepthIntrinsics(const DepthIntrinsicsPx& k, const std::string& who) {
  checkInput(k.width > 0 && k.height > 0, who + ": the depth intrinsics need the image size");
  checkInput(plausibleDepthFocal(k.fx, k.fy, k.width), who + ": depth focal lengths " + std::to_string(k.fx) + ", " + std::to_string(k.fy) +
                        " px are absurd for a " + std::to_string(k.width) + " px wide image");
  checkInput(principalPointInside(k.cx, k.cy, k.width, k.height), who + ": the depth principal point (" + std::to_string(k.cx) + ", " + std::to_string(k.cy) +
                         ") lies outside the image");
}

void checkDepthFrame(const DepthFrame& f, const std::string& who) {
  if (f.depthMm.empty()) {
    checkInput(!f.cloud.empty(), who + ": the depth frame holds neither a depth image nor points");
  } else {
    checkInput(f.depthMm.type() == CV_16UC1, who + ": the depth image is not 16-bit single-channel (millimetres)");
    checkDepthIntrinsics(f.intrinsics, who);
    checkInput(f.depthMm.cols == f.intrinsics.width && f.depthMm.rows == f.intrinsics.height,
               who + ": the depth image is " + std::to_string(f.depthMm.cols) + "×" + std::to_string(f.depthMm.rows) +
                   " but its intrinsics are for " + std::to_string(f.intrinsics.width) + "×" +
                   std::to_string(f.intrinsics.height));
  }
  checkInput(f.validCount() > 0, who + ": the depth frame has no valid point");
  checkInput(f.colourFromDepth.matrix().allFinite(), who + ": the depth camera's pose is not finite");
}

int DepthFrame::validCount() const {
  if (depthMm.empty()) {
    int n = 0;
    for (const Eigen::Vector3f& p : cloud) n += p.allFinite();
    return n;
  }
  return cv::countNonZero(depthMm);
}

std::vector<Eigen::Vector3f> DepthFrame::organisedPoints() const {
  if (depthMm.empty()) return cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> out(static_cast<std::size_t>(depthMm.total()), Eigen::Vector3f(nan, nan, nan));
  const auto fx = static_cast<float>(intrinsics.fx), fy = static_cast<float>(intrinsics.fy);
  const auto cx = static_cast<float>(intrinsics.cx), cy = static_cast<float>(intrinsics.cy);
  for (int v = 0; v < depthMm.rows; ++v) {
    const auto* row = depthMm.ptr<std::uint16_t>(v);
    for (int u = 0; u < depthMm.cols; ++u) {
      if (row[u] == 0) continue;
      out[static_cast<std::size_t>(v) * depthMm.cols + u] = depthPixelToPoint(u, v, row[u] * 0.001f, fx, fy, cx, cy);
    }
  }
  return out;
}

std::vector<Eigen::Vector3f> DepthFrame::points() const {
  std::vector<Eigen::Vector3f> all = organisedPoints();
  std::vector<Eigen::Vector3f> out;
  out.reserve(all.size());
  for (const Eigen::Vector3f& p : all)
    if (p.allFinite()) out.push_back(p);
  return out;
}

}  // namespace vigil::hw
