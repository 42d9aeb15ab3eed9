#include "analysis/analysis_scene.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vigil::gui {
namespace {

// The ambient frame as 8-bit BGR, whatever its depth and channels (the points' colours).
cv::Mat colourOf(const cv::Mat& frame) {
  if (frame.empty()) return cv::Mat();
  cv::Mat grey = frame;
  if (frame.depth() != CV_8U) cv::normalize(frame, grey, 0, 255, cv::NORM_MINMAX, CV_8U);
  cv::Mat bgr;
  if (grey.channels() == 1) cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  else if (grey.channels() == 4) cv::cvtColor(grey, bgr, cv::COLOR_BGRA2BGR);
  else bgr = grey;
  return bgr;
}

}  // namespace

AnalysisCloud analysisCloud(const AnalysisResult& result, int maxNeedles) {
  AnalysisCloud out;
  if (!result.analysis) return out;
  const RegionAnalysis& a = *result.analysis;
  const CapturedSet& set = result.capture;
  const cv::Size frame = set.ambient.empty() ? (set.lit.empty() ? cv::Size() : set.lit.front().size()) : set.ambient.size();
  if (frame.empty()) return out;
  // The colour camera's pinhole, as the analysis used it.
  const double f = set.focalPx > 0 ? set.focalPx : frame.width;
  const cv::Point2d c = set.principalPoint.value_or(cv::Point2d((frame.width - 1) / 2.0, (frame.height - 1) / 2.0));
  const cv::Rect r = a.regionInPatch() & cv::Rect(0, 0, a.normals.width(), a.normals.height());
  const bool depth = a.depth.used && !a.depth.registered.empty();
  out.source = depth ? AnalysisPointsSource::Depth : AnalysisPointsSource::Plane;
  out.distanceM = depth ? a.depth.distanceM : (a.metresPerPixel > 0 ? a.metresPerPixel * f : set.nearDistance);
  const cv::Mat colour = colourOf(set.ambient.empty() ? set.lit.front() : set.ambient);
  // With depth, the region's readings within 30 % of the item's distance: the background seen
  // past the item (or a stray reading) would shrink the item to a speck in the view.
  auto distanceAt = [&](int x, int y) -> float {  // patch pixel; 0 where no point
    if (!depth) return static_cast<float>(out.distanceM);
    const float z = a.depth.registered.at<float>(y, x);
    return std::abs(z - out.distanceM) <= 0.3 * out.distanceM ? z : 0.0f;
  };
  auto pointAt = [&](int x, int y, float z) {
    const double u = x + a.patch.x, v = y + a.patch.y;
    return widgets::CloudScene::Point{static_cast<float>((u - c.x) * z / f), static_cast<float>(-(v - c.y) * z / f), -z};
  };
  for (int y = r.y; y < r.br().y; ++y)
    for (int x = r.x; x < r.br().x; ++x) {
      const float z = distanceAt(x, y);
      if (!(z > 0.0f)) continue;
      out.scene.points.push_back(pointAt(x, y, z));
      // The picture's colour, lightened: dark clothing would vanish on the view's dark ground.
      const cv::Vec3b bgr = colour.at<cv::Vec3b>(y + a.patch.y, x + a.patch.x);
      auto light = [](std::uint8_t v) { return static_cast<std::uint8_t>(90 + v * 165 / 255); };
      out.scene.colours.push_back({light(bgr[2]), light(bgr[1]), light(bgr[0])});
    }
  // Needles on a grid: about maxNeedles over the region's pixels that have a normal and a point.
  const NormalMap& n = a.normals;
  auto hasNormal = [&](int x, int y) {
    return n.mask.at<std::uint8_t>(y, x) || (!n.completed.empty() && n.completed.at<std::uint8_t>(y, x));
  };
  std::vector<cv::Point> candidates;
  for (int y = r.y; y < r.br().y; ++y)
    for (int x = r.x; x < r.br().x; ++x)
      if (hasNormal(x, y) && distanceAt(x, y) > 0.0f) candidates.emplace_back(x, y);
  if (candidates.empty() || maxNeedles <= 0) return out;
  // Every k-th of them (at least every fourth: the points show between the needles).
  const std::size_t every = std::max<std::size_t>(4, (candidates.size() + maxNeedles - 1) / maxNeedles);
  // Needles about twice their spacing long (at most a third of the region's larger side), in
  // metres at the item.
  const double planned = std::ceil(double(candidates.size()) / every);
  const double lengthPx = std::min(2.0 * std::sqrt(r.area() / planned), std::max(r.width, r.height) / 3.0);
  const float length = static_cast<float>(std::max(0.005, lengthPx * out.distanceM / f));
  for (std::size_t k = 0; k < candidates.size() && out.needles < maxNeedles; k += every) {
    const int x = candidates[k].x, y = candidates[k].y;
    const float nx = n.nx.at<float>(y, x), ny = n.full3d() ? n.ny.at<float>(y, x) : 0.0f, nz = n.nz.at<float>(y, x);
    const float norm = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (!(norm > 0.5f)) continue;
    const bool measured = n.mask.at<std::uint8_t>(y, x) != 0;
    out.scene.arrows.push_back({pointAt(x, y, distanceAt(x, y)), {nx / norm, ny / norm, nz / norm}, length,
                                measured ? QColor(255, 215, 0) : QColor(255, 140, 0)});
    ++out.needles;
  }
  return out;
}

}  // namespace vigil::gui
