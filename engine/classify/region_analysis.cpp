#include "vigil/classify/region_analysis.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "any_to_bgr8.h"
#include "vigil/core/error.h"
#include "vigil/core/parallel_tasks.h"

namespace vigil {
namespace {

// The colour the item search looks at, without cast shadows: the ambient frame (lights off)
// when there is one, stretched to full range and smoothed against noise; else the mean lit
// frame.
cv::Mat itemSearchColour(const std::vector<cv::Mat>& crops, const cv::Mat& ambientCrop) {
  cv::Mat colour8;
  if (!ambientCrop.empty()) {
    cv::Mat f;
    detail::anyToBgr8(ambientCrop).convertTo(f, CV_32FC3);
    cv::GaussianBlur(f, f, cv::Size(0, 0), 1.5);
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(f.reshape(1), &lo, &hi);
    f.convertTo(colour8, CV_8UC3, hi > lo ? 255.0 / (hi - lo) : 1.0, hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
    return colour8;
  }
  cv::Mat colour = cv::Mat::zeros(crops.front().size(), CV_32FC3);
  for (const cv::Mat& c : crops) {
    cv::Mat f;
    detail::anyToBgr8(c).convertTo(f, CV_32FC3);
    colour += f;
  }
  colour.convertTo(colour8, CV_8UC3, 1.0 / static_cast<double>(crops.size()));
  return colour8;
}

// Readings a depth median needs over `pixels` colour pixels: 1 % of them, at least 10 (a
// depth camera coarser than the colour frames puts a reading on every few pixels only).
int minDepthReadings(int pixels) { return std::max(10, pixels / 100); }

}  // namespace

NormalMap RegionAnalysis::regionNormals() const {
  const cv::Rect r = regionInPatch() & cv::Rect(0, 0, normals.width(), normals.height());
  auto cut = [&r](const cv::Mat& m) { return m.empty() ? cv::Mat() : m(r).clone(); };
  NormalMap out;
  out.nx = cut(normals.nx);
  out.ny = cut(normals.ny);
  out.nz = cut(normals.nz);
  out.albedo = cut(normals.albedo);
  out.mask = cut(normals.mask);
  out.completed = cut(normals.completed);
  return out;
}

const char* toString(GeometrySource source) {
  switch (source) {
    case GeometrySource::Given: return "given";
    case GeometrySource::Floor: return "floor";
    case GeometrySource::LightsAim: return "lights-aim";
    case GeometrySource::Depth: return "depth";
    case GeometrySource::Uncalibrated: return "uncalibrated";
  }
  return "given";
}

GeometrySource geometrySourceFromString(const std::string& name) {
  for (GeometrySource s : {GeometrySource::Given, GeometrySource::Floor, GeometrySource::LightsAim,
                           GeometrySource::Depth, GeometrySource::Uncalibrated})
    if (name == toString(s)) return s;
  throw InputError("unknown geometry source \"" + name + "\" (given, floor, lights-aim, depth, uncalibrated)");
}

RegionAnalysis analyseRegion(const LightCapture& capture, const cv::Rect& region,
                             const RegionAnalysisOptions& options, Progress& progress) {
  checkInput(!capture.lit.empty() && !capture.lit[0].empty(), "no images to analyse");
  checkInput(capture.lit.size() == capture.lights.size(),
             std::to_string(capture.lit.size()) + " light images for " + std::to_string(capture.lights.size()) +
                 " lights");
  checkSameSize(capture.lit, capture.ambient);
  checkInput(std::isfinite(options.metresPerPixel) && options.metresPerPixel >= 0.0,
             "metres per pixel must be >= 0 (0: not calibrated)");
  const cv::Rect whole(0, 0, capture.lit[0].cols, capture.lit[0].rows);
  checkInput(region.width >= 8 && region.height >= 8,
             "the rectangle is " + sizeToString(region.width, region.height) + ": at least 8×8 needed");
  checkInput((region & whole) == region,
             "the rectangle (" + std::to_string(region.x) + "," + std::to_string(region.y) + " " +
                 sizeToString(region.width, region.height) + ") is not inside the " +
                 sizeToString(whole.width, whole.height) + " image");
  // Each stage is announced, then the work stops there if it was cancelled.
  auto stage = [&progress](double fraction, const char* step) {
    progress.report(fraction, step);
    progress.checkCancelled();
  };
  stage(0.0, "solving the normals");

  RegionAnalysis a;
  a.region = region;
  a.metresPerPixel = options.metresPerPixel;
  a.geometry = options.geometry;
  // Context around the rectangle for the item search: a quarter of its size on each side.
  const int px = std::max(4, region.width / 4), py = std::max(4, region.height / 4);
  a.patch = cv::Rect(region.x - px, region.y - py, region.width + 2 * px, region.height + 2 * py) & whole;
  std::vector<cv::Mat> crops;
  for (const cv::Mat& im : capture.lit) crops.push_back(im(a.patch));
  const cv::Mat ambientCrop = capture.ambient.empty() ? cv::Mat() : capture.ambient(a.patch);
  // Near lights: the whole frame's pinhole, seen from the patch.
  PhotometricOptions o = options.photometric;
  const cv::Point2d principal = o.principalPoint.value_or(cv::Point2d((whole.width - 1) / 2.0, (whole.height - 1) / 2.0));
  o.principalPoint = principal - cv::Point2d(a.patch.x, a.patch.y);
  const bool calibrated = o.focalPx > 0.0 && options.geometry != GeometrySource::Uncalibrated;
  const double colourFocal = o.focalPx;
  if (o.focalPx <= 0.0) o.focalPx = whole.width;
  a.depth.fallback = options.depthMissing;
  a.depth.problem = options.depthMissingDetail;
  if (options.depth) {
    // The region's median depth for the solve; any refusal leaves the given geometry.
    try {
      if (!calibrated)
        throw DepthRefused(DepthFallback::NotCalibrated,
                           "the colour camera is not calibrated: its focal length is needed to register the depth");
      a.depth.registered = registerDepth(*options.depth, {colourFocal, principal}, a.patch);
      cv::Mat inRegion = cv::Mat::zeros(a.patch.size(), CV_8U);
      inRegion(a.regionInPatch()).setTo(255);
      a.depth.distanceM = medianDepth(a.depth.registered, inRegion, minDepthReadings(region.area()), &a.depth.readings);
      a.depth.used = true;
      a.depth.fallback = DepthFallback::None;
      a.depth.problem.clear();
    } catch (const DepthRefused& e) {
      a.depth.fallback = e.code();
      a.depth.problem = e.what();
    }
  }
  auto useDepth = [&](double distance) {
    o.nearDistance = distance;
    a.depth.distanceM = distance;
    a.metresPerPixel = distance / colourFocal;
    a.geometry = GeometrySource::Depth;
  };
  if (a.depth.used) useDepth(a.depth.distanceM);
  // Smoothing (the costliest step) only where the item is measured: inside the rectangle. The
  // context around it feeds the item search's reduced (area-averaged) features only.
  auto solve = [&] { a.normals = PhotometricStereo(capture.lights, o).solveImages(crops, ambientCrop, a.regionInPatch()); };
  if (!options.decide) {
    solve();
    return a;
  }
  // The item search's colour features need no normals: computed while they are solved.
  ItemColour searchColour;
  runTasks(2, [&](int task) {
    if (task == 0) {
      solve();
    } else {
      searchColour = itemColour(itemSearchColour(crops, ambientCrop), a.regionInPatch());
    }
  });
  stage(0.6, "finding the item");
  a.item = findItem(searchColour, a.normals);
  if (a.depth.used && !a.item.fallback) {
    // The item's own readings, when enough land on it: the region's median may be the wall
    // behind a thin item.
    try {
      int readings = 0;
      const double itemDistance =
          medianDepth(a.depth.registered, a.item.mask, minDepthReadings(a.item.pixels()), &readings);
      a.depth.overItem = true;
      a.depth.readings = readings;
      if (std::abs(itemDistance - a.depth.distanceM) > 0.05 * a.depth.distanceM) {
        useDepth(itemDistance);
        solve();
        a.item = findItem(searchColour, a.normals);
      } else {
        a.metresPerPixel = itemDistance / colourFocal;
        a.depth.distanceM = itemDistance;  // within 5 % of the solve's: the light directions barely move
      }
    } catch (const DepthRefused&) {
      // Too few readings on the item itself: the region's median stands.
    }
  }
  stage(0.75, "comparing the shape templates");
  a.fit = fitShapes(a.normals, a.item);
  a.verdict = decide(a.item, a.fit, options.verdict);
  // The tree's features are the fit's: with too few measured pixels, or no template near the
  // item, there is nothing to classify, and a class would only look confident.
  const bool measured = a.verdict.reasonCode != VerdictReason::TooFewValid &&
                        a.verdict.reasonCode != VerdictReason::NoTemplateFits;
  if (options.classifier && measured) {
    stage(0.9, "classifying the object");
    a.object = options.classifier->predict(describeObject(a, capture.lit, capture.ambient, a.metresPerPixel));
  }
  progress.report(1.0, "analysed");
  return a;
}

cv::Rect operatorRectangle(const cv::Rect& item, const cv::Size& frame) {
  const int mx = std::max(2, item.width / 5), my = std::max(2, item.height / 5);
  return cv::Rect(item.x - mx, item.y - my, item.width + 2 * mx, item.height + 2 * my) &
         cv::Rect(cv::Point(0, 0), frame);
}

}  // namespace vigil
