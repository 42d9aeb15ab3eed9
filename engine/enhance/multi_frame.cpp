#include "vigil/enhance/multi_frame.h"

#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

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

// One axis of frame k's observation model as a short filter: the high-resolution image
// moved by `fineShift` pixels with OpenCV's bicubic kernel (a = −0.75), then averaged over
// `scale` pixels: coarse(c) = Σ_j taps[j] · fine(clamp(scale·c + origin + j)). The shift is
// one fraction for the whole frame, so the warp and the area average fold into s + 3 taps
// per axis, applied as contiguous multiply-adds the compiler vectorises (a general warp
// and resize per pass cost about twenty times more; bench_enhance.cpp).
struct AxisModel {
  std::vector<float> taps;
  int origin = 0, scale = 1, coarse = 0, fine = 0;
  int lo = 0, hi = 0;  // the fine positions the taps reach, border pixels repeated outside
  int n() const { return int(taps.size()); }
  int clamped(int q) const { return std::clamp(q, 0, fine - 1); }
};

AxisModel axisModel(double fineShift, int scale, int coarse, int fine) {
  // moved(u) = fine(u − t); u − t = (u − ⌊t⌋ − 1) + α with α = 1 − (t − ⌊t⌋).
  const double floorT = std::floor(fineShift);
  const double a = 1.0 - (fineShift - floorT);
  const double A = -0.75;
  double cubic[4];
  cubic[0] = ((A * (a + 1) - 5 * A) * (a + 1) + 8 * A) * (a + 1) - 4 * A;
  cubic[1] = ((A + 2) * a - (A + 3)) * a * a + 1;
  cubic[2] = ((A + 2) * (1 - a) - (A + 3)) * (1 - a) * (1 - a) + 1;
  cubic[3] = 1.0 - cubic[0] - cubic[1] - cubic[2];
  AxisModel m;
  m.origin = -int(floorT) - 2;  // the first cubic sample is base − 1
  m.scale = scale, m.coarse = coarse, m.fine = fine;
  m.taps.assign(scale + 3, 0.0f);
  for (int j = 0; j < scale; ++j)
    for (int c = 0; c < 4; ++c) m.taps[j + c] += float(cubic[c] / scale);
  m.lo = std::min(0, m.origin);
  m.hi = std::max(fine - 1, scale * (coarse - 1) + m.origin + m.n() - 1);
  return m;
}

// Row buffers of one pass along x (ch interleaved channels).
struct RowScratch {
  std::vector<float> padded, full;
};

// coarse row = the x model applied to one fine row.
void observeRow(const float* __restrict in, const AxisModel& m, int ch, RowScratch& s, float* __restrict out) {
  const int span = m.hi - m.lo + 1, L = (m.scale * (m.coarse - 1) + 1) * ch;
  s.padded.resize(size_t(span) * ch);
  s.full.resize(size_t(L));
  float* __restrict pad = s.padded.data();
  // The row itself in the middle, its border pixels repeated outside.
  std::copy(in, in + m.fine * ch, pad + (0 - m.lo) * ch);
  for (int q = m.lo; q < 0; ++q) std::copy(in, in + ch, pad + (q - m.lo) * ch);
  for (int q = m.fine; q <= m.hi; ++q) std::copy(in + (m.fine - 1) * ch, in + m.fine * ch, pad + (q - m.lo) * ch);
  float* __restrict full = s.full.data();
  const float* src = pad + (m.origin - m.lo) * ch;
  const float t0 = m.taps[0];
  for (int k = 0; k < L; ++k) full[k] = t0 * src[k];
  for (int j = 1; j < m.n(); ++j) {
    const float t = m.taps[j];
    const float* sj = src + j * ch;
    for (int k = 0; k < L; ++k) full[k] += t * sj[k];
  }
  for (int x = 0; x < m.coarse; ++x)
    for (int c = 0; c < ch; ++c) out[x * ch + c] = full[m.scale * x * ch + c];
}

// fine row += the adjoint of observeRow() applied to one coarse row.
void adjointRow(const float* __restrict in, const AxisModel& m, int ch, RowScratch& s, float* __restrict out) {
  const int span = m.hi - m.lo + 1, L = (m.scale * (m.coarse - 1) + 1) * ch;
  s.padded.assign(size_t(span) * ch, 0.0f);
  s.full.assign(size_t(L), 0.0f);
  float* __restrict up = s.full.data();
  for (int x = 0; x < m.coarse; ++x)
    for (int c = 0; c < ch; ++c) up[m.scale * x * ch + c] = in[x * ch + c];
  float* __restrict pad = s.padded.data();
  float* dst = pad + (m.origin - m.lo) * ch;
  for (int j = 0; j < m.n(); ++j) {
    const float t = m.taps[j];
    float* dj = dst + j * ch;
    for (int k = 0; k < L; ++k) dj[k] += t * up[k];
  }
  const float* mid = pad + (0 - m.lo) * ch;
  for (int i = 0; i < m.fine * ch; ++i) out[i] += mid[i];
  for (int q = m.lo; q < 0; ++q)
    for (int c = 0; c < ch; ++c) out[c] += pad[(q - m.lo) * ch + c];
  for (int q = m.fine; q <= m.hi; ++q)
    for (int c = 0; c < ch; ++c) out[(m.fine - 1) * ch + c] += pad[(q - m.lo) * ch + c];
}

// coarse = D W_k fine (fine and coarse CV_32FC(ch)); rows: scratch of coarse rows × fine
// columns.
void observe(const cv::Mat& fine, const AxisModel& mx, const AxisModel& my, cv::Mat& rows, RowScratch& scratch,
             cv::Mat& coarse) {
  const int ch = fine.channels(), fineRow = fine.cols * ch;
  for (int y = 0; y < coarse.rows; ++y) {
    float* __restrict out = rows.ptr<float>(y);
    const int first = my.scale * y + my.origin;
    const float* src = fine.ptr<float>(my.clamped(first));
    const float t0 = my.taps[0];
    for (int i = 0; i < fineRow; ++i) out[i] = t0 * src[i];
    for (int j = 1; j < my.n(); ++j) {
      const float* __restrict r = fine.ptr<float>(my.clamped(first + j));
      const float t = my.taps[j];
      for (int i = 0; i < fineRow; ++i) out[i] += t * r[i];
    }
    observeRow(out, mx, ch, scratch, coarse.ptr<float>(y));
  }
}

// fine += gain · (D W_k)ᵀ coarse: the exact adjoint of observe().
void addAdjoint(const cv::Mat& coarse, const AxisModel& mx, const AxisModel& my, float gain, cv::Mat& rows,
                RowScratch& scratch, cv::Mat& fine) {
  const int ch = fine.channels(), fineRow = fine.cols * ch;
  std::vector<float> scaled(size_t(coarse.cols) * ch);
  for (int y = 0; y < coarse.rows; ++y) {
    const float* in = coarse.ptr<float>(y);
    for (size_t i = 0; i < scaled.size(); ++i) scaled[i] = gain * in[i];
    float* __restrict row = rows.ptr<float>(y);
    std::fill(row, row + fineRow, 0.0f);
    adjointRow(scaled.data(), mx, ch, scratch, row);
    const int first = my.scale * y + my.origin;
    for (int j = 0; j < my.n(); ++j) {
      float* __restrict r = fine.ptr<float>(my.clamped(first + j));
      const float t = my.taps[j];
      for (int i = 0; i < fineRow; ++i) r[i] += t * row[i];
    }
  }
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
  const int K = int(frames.size()), ch = first.channels();
  const cv::Size coarse = first.size(), fine(first.cols * s, first.rows * s);
  std::vector<cv::Mat> observed(K);
  std::vector<AxisModel> mx(K), my(K);
  for (int k = 0; k < K; ++k) {
    frames[k].convertTo(observed[k], CV_32F);
    mx[k] = axisModel(result.shifts[k].x * s, s, coarse.width, fine.width);
    my[k] = axisModel(result.shifts[k].y * s, s, coarse.height, fine.height);
  }
  cv::Mat rows(coarse.height, fine.width, CV_32FC(ch)), residual(coarse, CV_32FC(ch));
  RowScratch scratch;
  // Shift-and-add: every frame put back on the fine grid by the adjoint of its model and
  // normalised by the weight each fine pixel received.
  // The weights are separable per frame: the adjoint of a row of ones along each axis.
  cv::Mat estimate = cv::Mat::zeros(fine, CV_32FC(ch)), weight = cv::Mat::zeros(fine, CV_32F);
  for (int k = 0; k < K; ++k) {
    addAdjoint(observed[k], mx[k], my[k], 1.0f, rows, scratch, estimate);
    std::vector<float> onesX(coarse.width, 1.0f), onesY(coarse.height, 1.0f);
    std::vector<float> wx(fine.width, 0.0f), wy(fine.height, 0.0f);
    adjointRow(onesX.data(), mx[k], 1, scratch, wx.data());
    adjointRow(onesY.data(), my[k], 1, scratch, wy.data());
    for (int y = 0; y < fine.height; ++y) {
      float* w = weight.ptr<float>(y);
      for (int x = 0; x < fine.width; ++x) w[x] += wy[y] * wx[x];
    }
  }
  cv::max(weight, 1e-6, weight);
  for (int y = 0; y < fine.height; ++y) {
    float* e = estimate.ptr<float>(y);
    const float* w = weight.ptr<float>(y);
    for (int x = 0; x < fine.width; ++x)
      for (int c = 0; c < ch; ++c) e[x * ch + c] /= w[x];
  }
  // Iterative back-projection (Landweber on the observation model): the residual of every
  // frame back through the model's adjoint, scaled by s² so that a pure area average is
  // undone in one step at λ = 1.
  const float gain = float(options.step * s * s / K);
  cv::Mat correction(fine, CV_32FC(ch));
  for (int it = 0; it < options.iterations; ++it) {
    progress.checkCancelled();
    correction.setTo(0);
    for (int k = 0; k < K; ++k) {
      observe(estimate, mx[k], my[k], rows, scratch, residual);
      cv::subtract(observed[k], residual, residual);
      addAdjoint(residual, mx[k], my[k], gain, rows, scratch, correction);
    }
    estimate += correction;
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
