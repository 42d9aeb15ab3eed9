#include "vigil/enhance/multi_frame.h"

#include <opencv2/imgproc.hpp>
#include <cmath>

#include "vigil/core/error.h"

namespace vigil {
namespace {

cv::Mat toGreyFloat(const cv::Mat& m) {
  cv::Mat grey, f;
  if (m.channels() == 3) cv::cvtColor(m, grey, cv::COLOR_BGR2GRAY);
  else grey = m;
  grey.convertTo(f, CV_32F);
  return f;
}

// Translates by (dx, dy) pixels: out(x, y) = in(x − dx, y − dy).
cv::Mat shifted(const cv::Mat& in, double dx, double dy) {
  const cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::Mat out;
  cv::warpAffine(in, out, t, in.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  return out;
}

// Observation model: the high-resolution estimate moved by frame k's shift (in fine
// pixels), then area-averaged down to the frame's grid.
cv::Mat observe(const cv::Mat& fine, const cv::Point2d& shift, int scale, const cv::Size& coarse) {
  cv::Mat moved = shifted(fine, shift.x * scale, shift.y * scale), down;
  cv::resize(moved, down, coarse, 0, 0, cv::INTER_AREA);
  return down;
}

}  // namespace

void EnhanceOptions::check() const {
  checkInput(scale >= 1 && scale <= 4, "scale must lie in 1..4, got " + std::to_string(scale));
  checkInput(iterations >= 0 && iterations <= 100, "iterations must lie in 0..100");
  checkInput(step > 0.0 && step <= 2.0, "the back-projection step must lie in (0, 2]");
  checkInput(std::isfinite(k1) && std::abs(k1) < 1.0, "k1 must lie in (-1, 1)");
}

EnhanceResult enhanceFrames(const std::vector<cv::Mat>& frames, const EnhanceOptions& options,
                            Progress& progress) {
  options.check();
  checkInput(frames.size() >= 2 && frames.size() <= 16,
             "enhancement needs 2 to 16 frames (5 to 7 work best), got " + std::to_string(frames.size()));
  const cv::Mat& first = frames[0];
  checkInput(!first.empty() && first.cols >= 16 && first.rows >= 16,
             "frame 1 is empty or smaller than 16×16");
  for (size_t k = 0; k < frames.size(); ++k) {
    const cv::Mat& f = frames[k];
    checkInput(f.depth() == CV_8U && (f.channels() == 1 || f.channels() == 3),
               "frame " + std::to_string(k + 1) + " is not an 8-bit grey or colour image");
    checkInput(f.size() == first.size(),
               "frame " + std::to_string(k + 1) + " is " + sizeToString(f.cols, f.rows) +
                   " but frame 1 is " + sizeToString(first.cols, first.rows));
    checkInput(f.channels() == first.channels(),
               "frame " + std::to_string(k + 1) + " has " + std::to_string(f.channels()) +
                   " channels but frame 1 has " + std::to_string(first.channels()));
  }
  EnhanceResult result;
  const cv::Mat reference = toGreyFloat(first);
  cv::Mat window;
  cv::createHanningWindow(window, reference.size(), CV_32F);
  for (size_t k = 0; k < frames.size(); ++k) {
    progress.checkCancelled();
    double response = 1.0;
    cv::Point2d shift(0, 0);
    // phaseCorrelate(a, b) gives the shift s with b(x) ≈ a(x − s).
    if (k > 0) {
      const cv::Mat grey = toGreyFloat(frames[k]);
      shift = cv::phaseCorrelate(reference, grey, window, &response);
    }
    if (!std::isfinite(shift.x) || !std::isfinite(shift.y) || std::abs(shift.x) > first.cols / 2.0 ||
        std::abs(shift.y) > first.rows / 2.0)
      shift = {0, 0}, response = 0;
    result.shifts.push_back(shift);
    result.responses.push_back(response);
    progress.report(0.3 * (k + 1) / frames.size(), "registering frames");
  }

  const int s = options.scale;
  const cv::Size coarse = first.size(), fine(first.cols * s, first.rows * s);
  std::vector<cv::Mat> observed;
  for (const cv::Mat& f : frames) {
    cv::Mat fl;
    f.convertTo(fl, CV_32F);
    observed.push_back(fl);
  }
  // Shift-and-add: every frame up-sampled and moved back onto frame 1's grid.
  cv::Mat estimate = cv::Mat::zeros(fine, CV_32FC(first.channels()));
  for (size_t k = 0; k < frames.size(); ++k) {
    cv::Mat up;
    cv::resize(observed[k], up, fine, 0, 0, cv::INTER_CUBIC);
    estimate += shifted(up, -result.shifts[k].x * s, -result.shifts[k].y * s);
  }
  estimate /= static_cast<double>(frames.size());
  // Iterative back-projection.
  for (int it = 0; it < options.iterations; ++it) {
    progress.checkCancelled();
    cv::Mat correction = cv::Mat::zeros(fine, estimate.type());
    for (size_t k = 0; k < frames.size(); ++k) {
      cv::Mat error = observed[k] - observe(estimate, result.shifts[k], s, coarse), up;
      cv::resize(error, up, fine, 0, 0, cv::INTER_CUBIC);
      correction += shifted(up, -result.shifts[k].x * s, -result.shifts[k].y * s);
    }
    estimate += correction * (options.step / static_cast<double>(frames.size()));
    progress.report(0.3 + 0.7 * (it + 1) / std::max(1, options.iterations), "back-projection");
  }
  estimate.convertTo(result.image, CV_8U);
  if (options.k1 != 0.0) result.image = undistortRadial(result.image, options.k1);
  return result;
}

cv::Mat undistortRadial(const cv::Mat& image, double k1) {
  checkInput(!image.empty(), "no image to undistort");
  checkInput(std::isfinite(k1) && std::abs(k1) < 1.0, "k1 must lie in (-1, 1)");
  const double cx = (image.cols - 1) / 2.0, cy = (image.rows - 1) / 2.0;
  const double norm = std::hypot(cx, cy);
  cv::Mat mapX(image.size(), CV_32F), mapY(image.size(), CV_32F);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      // Each undistorted pixel samples where the lens put it: x_d = x_u (1 + k1 r_u²).
      const double ux = (x - cx) / norm, uy = (y - cy) / norm;
      const double f = 1.0 + k1 * (ux * ux + uy * uy);
      mapX.at<float>(y, x) = static_cast<float>(cx + ux * f * norm);
      mapY.at<float>(y, x) = static_cast<float>(cy + uy * f * norm);
    }
  }
  cv::Mat out;
  cv::remap(image, out, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

double psnr(const cv::Mat& reference, const cv::Mat& test) {
  checkInput(reference.size() == test.size() && reference.type() == test.type(),
             "PSNR needs two images of the same size and type");
  return cv::PSNR(reference, test);
}

}  // namespace vigil
