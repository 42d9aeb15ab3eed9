#pragma once
// Multi-frame enhancement (SPEC.md "Multi-frame enhancement", thesis l.3990-4060): several
// frames of a fixed camera (5–7, taken seconds apart, so the scene and the sensor noise
// differ by sub-pixel shakes of the mount) are registered to the first with sub-pixel
// phase correlation and fused on a finer grid by shift-and-add followed by iterative
// back-projection (Irani & Peleg 1991):
//   X ← X + λ · (1/K) Σ_k U_k (Y_k − D W_k X)
// with W_k the shift of frame k (bicubic), D area averaging down by `scale`, and U = s²·(D W_k)ᵀ
// the model's own adjoint (Landweber's iteration), started from the shift-and-add image.
// Radial lens distortion k1 (r normalised by the half diagonal) is then removed.

#include <opencv2/core.hpp>
#include <vector>

#include "vigil/core/progress.h"

namespace vigil {

struct EnhanceOptions {
  int scale = 2;           // output grid, 2 = 640×480 → 1280×960
  // Back-projection passes. Few on purpose: with sensor noise the iteration converges
  // towards a noise-amplifying solution after a few passes (semi-convergence); 4 gave the
  // best PSNR at noise σ = 2 and 1–2 px shifts (tst_multi_frame.cpp), 12 lost 0.3 dB.
  int iterations = 4;
  double step = 1.0;       // λ
  double k1 = 0.0;         // radial distortion to remove: x_d = x_u (1 + k1 r²); 0 = none
  void check() const;      // throws InputError
};

struct EnhanceResult {
  cv::Mat image;                      // CV_8U, same channels as the input, scale × size
  std::vector<cv::Point2d> shifts;    // of each frame relative to the first, input pixels
  std::vector<double> responses;      // phase-correlation peak of each registration (0..1)
};

// Throws InputError: fewer than 2 or more than 16 frames, frames of different sizes or
// types, images smaller than 16×16, or not 8-bit.
EnhanceResult enhanceFrames(const std::vector<cv::Mat>& frames, const EnhanceOptions& options,
                            Progress& progress = Progress::none());

// Removes radial distortion k1 from an image (same size, bilinear).
cv::Mat undistortRadial(const cv::Mat& image, double k1);

// Peak signal-to-noise ratio (dB) of `test` against `reference` (same size, 8-bit).
double psnr(const cv::Mat& reference, const cv::Mat& test);

}  // namespace vigil
