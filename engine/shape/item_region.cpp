#include "vigil/shape/item_region.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vigil/core/error.h"

namespace vigil {
namespace {

// The connected component of mask with the most pixels near the rectangle's centre.
cv::Mat centralComponent(const cv::Mat& mask, const cv::Rect& roi) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  if (n <= 1) return mask.clone();
  const cv::Point2d c(roi.x + roi.width / 2.0, roi.y + roi.height / 2.0);
  const double diag = std::hypot(roi.width, roi.height);
  int best = 1;
  double bestScore = -1.0;
  for (int i = 1; i < n; ++i) {
    const double area = stats.at<int>(i, cv::CC_STAT_AREA);
    const double d = std::hypot(centroids.at<double>(i, 0) - c.x, centroids.at<double>(i, 1) - c.y);
    const double score = area / (1.0 + 4.0 * d / diag);
    if (score > bestScore) bestScore = score, best = i;
  }
  return labels == best;
}

}  // namespace

ItemRegion findItem(const cv::Mat& colour, const NormalMap& normals, const cv::Rect& roi) {
  checkInput(!colour.empty() && colour.type() == CV_8UC3, "item search needs an 8-bit BGR patch");
  checkInput(normals.mask.size() == colour.size(), "normal map and colour patch differ in size");
  const cv::Rect patch(0, 0, colour.cols, colour.rows);
  checkInput(roi.width >= 8 && roi.height >= 8 && (roi & patch) == roi,
             "the rectangle must lie inside the patch and be at least 8×8");
  ItemRegion item;
  item.roi = roi;

  // GrabCut on a reduced patch (about 100 px across the rectangle): outside = background.
  const double scale = std::min(1.0, 100.0 / std::max(roi.width, roi.height));
  cv::Mat small;
  cv::resize(colour, small, cv::Size(), scale, scale, cv::INTER_AREA);
  cv::Rect r(cvRound(roi.x * scale), cvRound(roi.y * scale), cvRound(roi.width * scale),
             cvRound(roi.height * scale));
  r &= cv::Rect(0, 0, small.cols, small.rows);
  cv::Mat fg;
  const bool ring = r.x > 1 || r.y > 1 || r.br().x < small.cols - 1 || r.br().y < small.rows - 1;
  if (ring && r.width >= 4 && r.height >= 4) {
    cv::Mat gc(small.size(), CV_8U, cv::Scalar(cv::GC_BGD)), bgd, fgd;
    try {
      cv::grabCut(small, gc, r, bgd, fgd, 3, cv::GC_INIT_WITH_RECT);
      cv::Mat f = (gc == cv::GC_FGD) | (gc == cv::GC_PR_FGD);
      cv::resize(f, fg, colour.size(), 0, 0, cv::INTER_NEAREST);
    } catch (const cv::Exception&) {
      fg.release();  // degenerate colour statistics: fall back below
    }
  }
  cv::Mat inRoi = cv::Mat::zeros(colour.size(), CV_8U);
  inRoi(roi).setTo(255);
  const double roiArea = roi.area();
  if (!fg.empty()) {
    fg &= inRoi;
    fg &= normals.mask;
    cv::morphologyEx(fg, fg, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    if (cv::countNonZero(fg) > 0) fg = centralComponent(fg, roi);
  }
  const int count = fg.empty() ? 0 : cv::countNonZero(fg);
  if (count < 0.02 * roiArea || count > 0.92 * roiArea) {
    // Segmentation failed: the rectangle's inner part (its margin removed).
    item.fallback = true;
    fg = cv::Mat::zeros(colour.size(), CV_8U);
    const int mx = roi.width * 15 / 100, my = roi.height * 15 / 100;
    fg(cv::Rect(roi.x + mx, roi.y + my, roi.width - 2 * mx, roi.height - 2 * my)).setTo(255);
    fg &= normals.mask;
  }
  item.mask = fg;

  // Principal axis from the pixels' second moments.
  const cv::Moments m = cv::moments(fg, true);
  if (m.m00 < 3) {
    item.centre = cv::Point2d(roi.x + roi.width / 2.0, roi.y + roi.height / 2.0);
    item.axisAngleDeg = roi.height >= roi.width ? 0.0 : 90.0;
    item.length = std::max(roi.width, roi.height);
    item.width = std::min(roi.width, roi.height);
    return item;
  }
  item.centre = cv::Point2d(m.m10 / m.m00, m.m01 / m.m00);
  const double mu20 = m.mu20 / m.m00, mu02 = m.mu02 / m.m00, mu11 = m.mu11 / m.m00;
  const double phi = 0.5 * std::atan2(2.0 * mu11, mu20 - mu02);  // major axis from image +x
  const double ax = std::cos(phi), ay = std::sin(phi);            // image coords (y down)
  // Counter-clockwise from the vertical: axis (ax, ay) = (-sin θ, -cos θ) up to sign.
  double theta = std::atan2(-ax, -ay) * 180.0 / M_PI;
  while (theta > 90.0) theta -= 180.0;
  while (theta <= -90.0) theta += 180.0;
  item.axisAngleDeg = theta;
  const double t = theta * M_PI / 180.0;
  const cv::Point2d along(-std::sin(t), -std::cos(t)), across(std::cos(t), -std::sin(t));
  std::vector<double> a, c;
  for (int y = 0; y < fg.rows; ++y)
    for (int x = 0; x < fg.cols; ++x)
      if (fg.at<std::uint8_t>(y, x)) {
        const cv::Point2d d(x - item.centre.x, y - item.centre.y);
        a.push_back(d.dot(along));
        c.push_back(d.dot(across));
      }
  auto pct = [](std::vector<double>& v, double q) {
    const size_t k = static_cast<size_t>(q * (v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
  };
  const double a0 = pct(a, 0.02), a1 = pct(a, 0.98), c0 = pct(c, 0.02), c1 = pct(c, 0.98);
  item.length = a1 - a0 + 1.0;
  item.width = c1 - c0 + 1.0;
  item.crossOffset = 0.5 * (c0 + c1);
  return item;
}

}  // namespace vigil
