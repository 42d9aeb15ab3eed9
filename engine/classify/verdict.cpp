#include "vigil/classify/verdict.h"
#include "any_to_bgr8.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "vigil/core/error.h"

namespace vigil {
namespace {

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

Verdict decide(const ItemRegion& item, const ShapeFit& fit, const VerdictOptions& options) {
  Verdict v;
  v.item = item;
  v.fit = fit;
  v.shape = fit.best;
  v.validFraction = fit.validFraction;
  for (const auto& [kind, d] : fit.distances) v.distances[toString(kind)] = d;
  const double fromVertical = std::abs(item.axisAngleDeg);
  const double obsLimit = std::cos(options.maxAxisFromVerticalDeg * M_PI / 180.0);
  // Pixels one light leaves in attached shadow are evidence (bounds on the normal), so they
  // count with the measured ones; only cast shadows, saturation and darkness are missing.
  const double covered = fit.coveredFraction();
  if (covered < options.minValidFraction || fit.samples < 20) {
    v.reasonCode = VerdictReason::TooFewValid;
    v.reason = "only " + fixed(100.0 * covered, 0) +
               " % of the item's pixels are valid: item in shadow, saturated or too dark";
    v.confidence = 0.0;
    return v;
  }
  if (fit.observability < obsLimit) {
    v.reasonCode = VerdictReason::AlongBaseline;
    v.reason = "item axis lies along the light baseline (" + fixed(fromVertical, 0) +
               " degrees from vertical): curvature not observable with these two lights";
    v.confidence = 0.0;
    return v;
  }
  // Confidence: the template margin, scaled down by weak observability and missing pixels.
  const double obs = std::clamp((fit.observability - obsLimit) / (0.9 - obsLimit), 0.0, 1.0);
  const double valid = std::clamp(covered / 0.7, 0.0, 1.0);
  v.confidence = std::clamp(fit.margin * 2.0, 0.0, 1.0) * (0.5 + 0.5 * obs) * (0.5 + 0.5 * valid);
  const std::string shapeText = std::string(toString(fit.best)) + " fits best (d " +
                                fixed(fit.distances.at(fit.best), 3) + ", curvature " +
                                fixed(fit.curvature, 2) + ")";
  if (fit.distances.at(fit.best) > options.maxBestDistance) {
    v.reasonCode = VerdictReason::NoTemplateFits;
    v.reason = "no template fits the item (nearest: " + std::string(toString(fit.best)) + ", d " +
               fixed(fit.distances.at(fit.best), 3) + ", curvature " + fixed(fit.curvature, 2) +
               "): the item was not found inside the rectangle, or it is another shape";
    v.confidence = 0.0;
    return v;
  }
  // A tilt can make a profile flat (an item found at the wrong angle, curvature across the
  // baseline) but never curved: a blade must look flat without it.
  if (fit.best == ShapeKind::Cuboid && fit.tiltDeg != 0.0 &&
      fit.untiltedDistances.count(ShapeKind::Cuboid) &&
      fit.untiltedDistances.at(ShapeKind::Cuboid) > options.maxBestDistance) {
    v.reasonCode = VerdictReason::FlatOnlyTilted;
    v.reason = "the item looks flat only once tilted by " + fixed(fit.tiltDeg, 0) +
               " degrees (cuboid d " + fixed(fit.distances.at(fit.best), 3) + ", facing the camera " +
               fixed(fit.untiltedDistances.at(ShapeKind::Cuboid), 3) +
               "): a tilted blade cannot be told from a curve the lights do not see";
    v.confidence = 0.0;
    return v;
  }
  if (fit.best == ShapeKind::Prism) {
    v.reasonCode = VerdictReason::Faceted;
    v.reason = shapeText + ": faceted, neither a flat blade nor a rounded canopy";
    v.confidence = 0.0;
    return v;
  }
  if (v.confidence < options.minConfidence) {
    v.reasonCode = VerdictReason::TooClose;
    v.reason = shapeText + ", but the templates are too close to tell (confidence " +
               fixed(v.confidence, 2) + ")";
    return v;
  }
  v.verdict = fit.best == ShapeKind::Cuboid ? "knife" : "umbrella";
  v.reasonCode = VerdictReason::Decided;
  v.reason = shapeText + (fit.best == ShapeKind::Cuboid ? ": flat like a blade" : ": rounded like a folded umbrella");
  return v;
}

Verdict classifyRoi(const PhotometricStereo& solver, const std::vector<cv::Mat>& images,
                    const cv::Mat& ambient, const cv::Rect& roi, const VerdictOptions& options) {
  checkInput(!images.empty() && !images[0].empty(), "no images to classify");
  checkSameSize(images, ambient);
  const cv::Rect whole(0, 0, images[0].cols, images[0].rows);
  checkInput(roi.width >= 8 && roi.height >= 8,
             "the rectangle is " + sizeToString(roi.width, roi.height) + ": at least 8×8 needed");
  checkInput((roi & whole) == roi, "the rectangle (" + std::to_string(roi.x) + "," +
                                       std::to_string(roi.y) + " " +
                                       sizeToString(roi.width, roi.height) +
                                       ") is not inside the " + sizeToString(whole.width, whole.height) +
                                       " image");
  // Context around the rectangle for the item search: a quarter of its size on each side.
  const int px = std::max(4, roi.width / 4), py = std::max(4, roi.height / 4);
  const cv::Rect patch = cv::Rect(roi.x - px, roi.y - py, roi.width + 2 * px, roi.height + 2 * py) & whole;
  std::vector<cv::Mat> crops;
  for (const cv::Mat& im : images) crops.push_back(im(patch));
  const cv::Mat ambientCrop = ambient.empty() ? cv::Mat() : ambient(patch);
  // Near lights: keep the full frame's geometry for the crop.
  PhotometricOptions o = solver.options();
  o.principalX = (o.principalX >= 0.0 ? o.principalX : (whole.width - 1) / 2.0) - patch.x;
  o.principalY = (o.principalY >= 0.0 ? o.principalY : (whole.height - 1) / 2.0) - patch.y;
  if (o.focalPx <= 0.0) o.focalPx = whole.width;
  const PhotometricStereo cropSolver(solver.lights(), o);
  // Smoothing (the costliest step) only where the item is measured: inside the rectangle. The
  // context around it feeds the item search's reduced (area-averaged) features only.
  const cv::Rect local(roi.x - patch.x, roi.y - patch.y, roi.width, roi.height);
  const NormalMap normals = cropSolver.solveImages(crops, ambientCrop, local);

  // The item search looks at colour without cast shadows: the ambient frame (lights off) when
  // there is one, stretched to full range and smoothed against noise; else the mean lit frame.
  cv::Mat colour8;
  if (!ambientCrop.empty()) {
    cv::Mat f;
    detail::anyToBgr8(ambientCrop).convertTo(f, CV_32FC3);
    cv::GaussianBlur(f, f, cv::Size(0, 0), 1.5);
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(f.reshape(1), &lo, &hi);
    f.convertTo(colour8, CV_8UC3, hi > lo ? 255.0 / (hi - lo) : 1.0, hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
  } else {
    cv::Mat colour = cv::Mat::zeros(patch.size(), CV_32FC3);
    for (const cv::Mat& c : crops) {
      cv::Mat f;
      detail::anyToBgr8(c).convertTo(f, CV_32FC3);
      colour += f;
    }
    colour.convertTo(colour8, CV_8UC3, 1.0 / static_cast<double>(crops.size()));
  }
  const ItemRegion item = findItem(colour8, normals, local);
  Verdict v = decide(item, fitShapes(normals, item), options);
  v.patch = patch;
  v.normals = normals;
  return v;
}

}  // namespace vigil
