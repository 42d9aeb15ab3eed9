#include "vigil/vp/vp_detector.h"

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"
#include "vigil/vp/vp_metrics.h"

namespace vigil {

VpMethod vpMethodFromString(const std::string& name) {
  if (name == "station") return VpMethod::Station;
  if (name == "station-thesis") return VpMethod::StationThesis;
  if (name == "manhattan") return VpMethod::Manhattan;
  throw InputError("unknown VP method \"" + name + "\" (known: station, station-thesis, manhattan)");
}

const char* toString(VpMethod method) {
  switch (method) {
    case VpMethod::Station: return "station";
    case VpMethod::StationThesis: return "station-thesis";
    case VpMethod::Manhattan: return "manhattan";
  }
  return "manhattan";
}

const char* toString(HorizonSource source) {
  switch (source) {
    case HorizonSource::Zenith: return "zenith";
    case HorizonSource::Vps: return "vps";
    case HorizonSource::OneVp: return "one-vp";
  }
  return "vps";
}

std::optional<VanishingPoint> imageVp(const Eigen::Vector3d& h, int width, int height,
                                      VpLabel label, double vote) {
  if (!h.allFinite() || h.norm() == 0.0) return std::nullopt;
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
  const double diag = std::hypot(double(width), double(height));
  // Shift to the centre so that "far" is measured from the image, not from its corner.
  const Eigen::Vector3d c(h.x() - cx * h.z(), h.y() - cy * h.z(), h.z());
  const double planar = std::hypot(c.x(), c.y());
  VanishingPoint vp;
  if (std::abs(c.z()) * kMaxFiniteDiagonals * diag > planar && c.z() != 0.0) {
    vp.x = c.x() / c.z() + cx;
    vp.y = c.y() / c.z() + cy;
    vp.w = 1.0;
  } else {
    if (planar == 0.0) return std::nullopt;
    double dx = c.x() / planar, dy = c.y() / planar;
    if (dx < 0.0 || (dx == 0.0 && dy < 0.0)) dx = -dx, dy = -dy;
    vp.x = dx, vp.y = dy, vp.w = 0.0;
  }
  vp.label = label;
  vp.vote = std::isfinite(vote) ? vote : 0.0;
  return vp;
}

cv::Mat readVpImage(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  checkInput(probe.good(), "cannot open image \"" + path + "\" (no such file or not readable)");
  probe.close();
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();
  }
  checkInput(!image.empty(), "\"" + path + "\" is not an image OpenCV can decode (corrupt or unknown format)");
  return image;
}

namespace {

// Any image → 8-bit grey. Full-range 16-bit images are divided by 257; others (12-bit data,
// float) are scaled by their own range.
cv::Mat toGrey8(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else if (image.channels() == 1) {
    grey = image;
  } else {
    throw InputError("a VP image needs 1, 3 or 4 channels, this one has " +
                     std::to_string(image.channels()));
  }
  if (grey.depth() == CV_8U) return grey;
  cv::Mat f;
  grey.convertTo(f, CV_32F);
  cv::patchNaNs(f, 0.0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(f, &lo, &hi);
  cv::Mat out;
  if (!(hi > lo) || !std::isfinite(hi - lo)) return cv::Mat::zeros(grey.size(), CV_8U);
  if (grey.depth() == CV_16U && hi > 255.0 * 16) {  // full-range 16 bit: as its 8-bit twin
    grey.convertTo(out, CV_8U, 1.0 / 257.0);
    return out;
  }
  f.convertTo(out, CV_8U, 255.0 / (hi - lo), -lo * 255.0 / (hi - lo));
  return out;
}

}  // namespace

VpResult detectVanishingPoints(const cv::Mat& image, const VpOptions& options) {
  if (options.focal)
    checkInput(std::isfinite(*options.focal) && *options.focal > 0.0,
               "the focal length must be a positive number of pixels, got " +
                   std::to_string(*options.focal));
  VpResult empty;
  empty.method = options.method;
  empty.width = image.cols;
  empty.height = image.rows;
  // Too small to hold a line worth a vanishing point: the documented empty result.
  if (image.empty() || image.cols < 16 || image.rows < 16) return empty;
  cv::Mat grey = toGrey8(image);
  // Huge frames (an 8000×6000 still): detect on a 1600 px copy, scale the answer back. The
  // thesis's method as written keeps the full image (its thresholds assume it).
  double factor = 1.0;
  if (std::max(grey.cols, grey.rows) > 2000 && options.method != VpMethod::StationThesis) {
    factor = 1600.0 / std::max(grey.cols, grey.rows);
    cv::Mat small;
    cv::resize(grey, small, cv::Size(), factor, factor, cv::INTER_AREA);
    grey = small;
  }
  std::optional<double> focal = options.focal;
  if (focal) *focal *= factor;
  VpResult r = options.method == VpMethod::Manhattan
                   ? detectManhattan(grey, focal)
                   : detectStation(grey, options.method == VpMethod::Station);
  if (factor != 1.0) {
    // Pixel centres: x_full = (x_small + 0.5) / factor - 0.5.
    auto back = [&](double v) { return (v + 0.5) / factor - 0.5; };
    for (VanishingPoint& vp : r.vps)
      if (!vp.atInfinity()) vp.x = back(vp.x), vp.y = back(vp.y);
    for (VpLine& l : r.lines) l.x1 = back(l.x1), l.y1 = back(l.y1), l.x2 = back(l.x2), l.y2 = back(l.y2);
    if (r.focal) *r.focal /= factor;
    if (r.horizon) {
      // a·x_small + b·y_small + c with x_small = factor·(x + 0.5) − 0.5.
      Eigen::Vector3d& l = r.horizon->line;
      l = Eigen::Vector3d(l.x() * factor, l.y() * factor, l.z() + (l.x() + l.y()) * (0.5 * factor - 0.5));
      l /= std::hypot(l.x(), l.y());
    }
  }
  if (!r.horizon) {
    bool two = false;
    if (const std::optional<Eigen::Vector3d> l = horizonThroughVps(r.vps, image.cols, image.rows, &two))
      r.horizon = VpHorizon{*l, two ? HorizonSource::Vps : HorizonSource::OneVp};
  }
  r.support.assign(r.vps.size(), 0);
  for (const VpLine& l : r.lines)
    if (l.vp >= 0 && l.vp < int(r.vps.size())) ++r.support[l.vp];
  r.method = options.method;
  r.width = image.cols;
  r.height = image.rows;
  return r;
}

}  // namespace vigil
