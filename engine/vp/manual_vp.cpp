#include "vigil/vp/manual_vp.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "vigil/core/error.h"
#include "vigil/vp/vp_detector.h"
#include "vigil/vp/vp_metrics.h"

namespace vigil {

ManualVp vpFromSegments(const std::vector<cv::Vec4d>& segments, int width, int height) {
  checkInput(width > 0 && height > 0, "the image size must be positive");
  checkInput(segments.size() >= 2, "draw at least two lines to define a vanishing point (got " +
                                       std::to_string(segments.size()) + ")");
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
  const double scale = std::hypot(width, height) / 2.0;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(segments.size()), 3);
  std::vector<double> lengths;
  for (size_t i = 0; i < segments.size(); ++i) {
    const cv::Vec4d& s = segments[i];
    checkInput(std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]) && std::isfinite(s[3]),
               "line " + std::to_string(i + 1) + " has a coordinate that is not a number");
    const double len = std::hypot(s[2] - s[0], s[3] - s[1]);
    checkInput(len >= 2.0, "line " + std::to_string(i + 1) + " is shorter than 2 pixels");
    const Eigen::Vector3d p((s[0] - cx) / scale, (s[1] - cy) / scale, 1.0);
    const Eigen::Vector3d q((s[2] - cx) / scale, (s[3] - cy) / scale, 1.0);
    Eigen::Vector3d l = p.cross(q);
    l /= l.head<2>().norm();  // (a, b) unit: l·x is the distance to the line
    a.row(static_cast<Eigen::Index>(i)) = std::sqrt(len) * l.transpose();
    lengths.push_back(len);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  // min(lines, 3) singular values: two lines give two (ASan: a Vector3d read past them).
  const Eigen::VectorXd sv = svd.singularValues();
  // All lines through one pair of points: the two smallest singular values vanish together.
  checkInput(sv(1) > 1e-9 * std::max(1.0, sv(0)), "the lines lie on one line; draw lines along different edges");
  Eigen::Vector3d h = svd.matrixV().col(2);
  double sum = 0.0, wsum = 0.0;
  const bool infinite = std::abs(h.z()) < 1e-12 * h.norm();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const Eigen::Vector3d l = a.row(i).transpose() / std::sqrt(lengths[static_cast<size_t>(i)]);
    double d;
    if (!infinite) {
      d = std::abs(l.dot(h / h.z())) * scale;  // pixels
    } else {
      const Eigen::Vector2d dir = h.head<2>().normalized();
      d = std::abs(l.head<2>().dot(dir)) * scale;  // sin of the angle, over half the diagonal
    }
    sum += lengths[static_cast<size_t>(i)] * d * d;
    wsum += lengths[static_cast<size_t>(i)];
  }
  // Back to pixel coordinates: x_pix = scale x + c.
  const Eigen::Matrix3d back = (Eigen::Matrix3d() << scale, 0, cx, 0, scale, cy, 0, 0, 1).finished();
  const std::optional<VanishingPoint> vp = imageVp(back * h, width, height, VpLabel::Other, 0.0);
  checkInput(vp.has_value(), "the lines give no vanishing point");
  return {*vp, std::sqrt(sum / wsum)};
}

std::pair<int, double> nearestVp(const VanishingPoint& manual, const std::vector<VanishingPoint>& detected,
                                 double focal, int width, int height) {
  checkInput(std::isfinite(focal) && focal > 0.0, "the focal length must be positive");
  int best = -1;
  double bestAngle = std::numeric_limits<double>::infinity();
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
  for (size_t i = 0; i < detected.size(); ++i) {
    const double a = angularErrorDeg(manual, detected[i], focal, cx, cy);
    if (a < bestAngle) bestAngle = a, best = static_cast<int>(i);
  }
  return {best, bestAngle};
}

}  // namespace vigil
