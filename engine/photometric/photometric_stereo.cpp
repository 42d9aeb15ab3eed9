#include "vigil/photometric/photometric_stereo.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <sstream>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"
#include "vigil/core/parallel_tasks.h"
#include "vigil/photometric/luminance.h"

namespace vigil {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string describe(const cv::Mat& m) { return sizeToString(m.cols, m.rows); }

}  // namespace

void PhotometricOptions::check() const {
  checkInput(std::isfinite(darkThreshold) && darkThreshold >= 0.0 && darkThreshold < 1.0,
             "dark threshold must lie in [0, 1), got " + num(darkThreshold));
  checkInput(std::isfinite(saturationLevel) && saturationLevel > 0.0 && saturationLevel <= 1.0,
             "saturation level must lie in (0, 1], got " + num(saturationLevel));
  checkInput(saturationLevel > darkThreshold,
             "saturation level " + num(saturationLevel) + " must exceed the dark threshold " +
                 num(darkThreshold));
  checkInput(std::isfinite(minAlbedo) && minAlbedo > 0.0,
             "minimum albedo must be positive, got " + num(minAlbedo));
  checkInput(std::isfinite(maxConditionNumber) && maxConditionNumber > 1.0,
             "maximum condition number must exceed 1, got " + num(maxConditionNumber));
  checkInput(std::isfinite(specularRejection) && specularRejection >= 0.0,
             "specular rejection must be >= 0, got " + num(specularRejection));
  checkInput(std::isfinite(nearDistance) && nearDistance > 0.0,
             "near-light target distance must be positive, got " + num(nearDistance) + " m");
  checkInput(std::isfinite(focalPx), "focal length must be finite");
  checkInput(!principalPoint || (std::isfinite(principalPoint->x) && std::isfinite(principalPoint->y)),
             "principal point must be finite");
  checkInput(std::isfinite(smoothSigma) && smoothSigma >= 0.0 && smoothSigma <= 20.0,
             "smoothing sigma must lie in [0, 20] px, got " + num(smoothSigma));
  checkInput(std::isfinite(smoothRange) && smoothRange > 0.0,
             "smoothing range must be positive, got " + num(smoothRange));
}

void checkSameSize(const std::vector<cv::Mat>& frames, const cv::Mat& ambient) {
  for (size_t k = 0; k < frames.size(); ++k)
    checkInput(!frames[k].empty(), "light " + std::to_string(k + 1) + " image is empty");
  for (size_t k = 1; k < frames.size(); ++k)
    checkInput(frames[k].size() == frames[0].size(),
               "light " + std::to_string(k + 1) + " image is " + describe(frames[k]) +
                   " but light 1 image is " + describe(frames[0]));
  if (!ambient.empty() && !frames.empty())
    checkInput(ambient.size() == frames[0].size(), "ambient image is " + describe(ambient) +
                                                       " but light 1 image is " +
                                                       describe(frames[0]));
}

PhotometricStereo::PhotometricStereo(std::vector<LightSource> lights, PhotometricOptions options)
    : lights_(std::move(lights)), options_(options) {
  options_.check();
  const int n = static_cast<int>(lights_.size());
  checkInput(n >= 2, "photometric stereo needs at least 2 lights, got " + std::to_string(n));
  for (int k = 0; k < n; ++k) {
    const LightSource& l = lights_[k];
    const std::string name = "light " + std::to_string(k + 1);
    checkInput(l.direction.allFinite() && l.direction.norm() > 1e-9,
               name + " has a zero or non-finite direction");
    checkInput(std::isfinite(l.intensity) && l.intensity > 0.0,
               name + " has a non-positive intensity " + num(l.intensity));
    if (l.position) checkInput(l.position->allFinite(), name + " has a non-finite position");
    anyNear_ = anyNear_ || l.isNear();
  }
  if (n == 2) {
    Eigen::Matrix2d s;
    Eigen::Matrix2d unit;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d xz(lights_[k].direction.x(), lights_[k].direction.z());
      checkInput(xz.norm() > 1e-3 * lights_[k].direction.norm(),
                 "light " + std::to_string(k + 1) +
                     " has no component in the x-z plane (two-light stereo uses x and z)");
      unit.row(k) = xz.normalized().transpose();
      // A distant light's direction is normalised; its x–z part is used as it is (plain
      // 2×2 solve), scaled by the intensity.
      s.row(k) = lights_[k].intensity * xz.transpose() / lights_[k].direction.norm();
    }
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(unit);
    const double cond = svd.singularValues()(0) / std::max(svd.singularValues()(1), 1e-300);
    const double angle = std::acos(std::clamp(unit.row(0).dot(unit.row(1)), -1.0, 1.0)) * 180.0 / M_PI;
    checkInput(cond <= options_.maxConditionNumber,
               "lights 1 and 2 are colinear in the x-z plane (" + num(angle) +
                   " degrees apart): they cannot separate N_x from N_z");
    const Eigen::Matrix2d inv = s.inverse();
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) inv2_[i][j] = inv(i, j), s2_[i][j] = s(i, j);
  } else {
    Eigen::MatrixXd unit(n, 3), s(n, 3);
    for (int k = 0; k < n; ++k) {
      unit.row(k) = lights_[k].direction.normalized().transpose();
      s.row(k) = lights_[k].intensity * unit.row(k);
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(unit);
    const double cond = svd.singularValues()(0) / std::max(svd.singularValues()(2), 1e-300);
    checkInput(cond <= options_.maxConditionNumber,
               "the " + std::to_string(n) + " light directions are coplanar or colinear "
               "(condition number " + num(cond) + " > " + num(options_.maxConditionNumber) +
               "): 3D normals need lights out of one plane");
    const Eigen::Matrix3d inv = (s.transpose() * s).inverse();
    pinv_.assign(inv.data(), inv.data() + 9);  // symmetric: storage order irrelevant
  }
}

void PhotometricStereo::checkFrames(const std::vector<cv::Mat>& frames, const cv::Mat& ambient) const {
  checkInput(frames.size() == lights_.size(),
             std::to_string(frames.size()) + " images for " + std::to_string(lights_.size()) +
                 " lights: give one image per light");
  checkSameSize(frames, ambient);
  for (size_t k = 0; k < frames.size(); ++k)
    checkInput(frames[k].type() == CV_32FC1,
               "light " + std::to_string(k + 1) + " frame must be CV_32F luminance");
  checkInput(ambient.empty() || ambient.type() == CV_32FC1, "ambient frame must be CV_32F luminance");
}

NormalMap PhotometricStereo::solveImages(const std::vector<cv::Mat>& images,
                                         const cv::Mat& ambient) const {
  checkInput(!images.empty() && !images[0].empty(), "no images to solve");
  return solveImages(images, ambient, cv::Rect(0, 0, images[0].cols, images[0].rows));
}

NormalMap PhotometricStereo::solveImages(const std::vector<cv::Mat>& images, const cv::Mat& ambient,
                                         const cv::Rect& smoothRegion) const {
  checkInput(images.size() == lights_.size(),
             std::to_string(images.size()) + " images for " + std::to_string(lights_.size()) +
                 " lights: give one image per light");
  checkSameSize(images, ambient);
  // The images are independent: prepared at once (each one's smoothing is too small for
  // OpenCV to split it across threads). The ambient image is the last task.
  std::vector<cv::Mat> frames(images.size());
  cv::Mat amb;
  const int tasks = static_cast<int>(images.size()) + (ambient.empty() ? 0 : 1);
  runTasks(tasks, [&](int k) {
    if (k < static_cast<int>(images.size())) {
      frames[static_cast<size_t>(k)] = prepareImage(images[static_cast<size_t>(k)], smoothRegion);
    } else {
      amb = prepareImage(ambient, smoothRegion);
    }
  });
  return solve(frames, amb);
}

cv::Mat PhotometricStereo::prepareImage(const cv::Mat& image, const cv::Rect& smoothRegion) const {
  cv::Mat f = toLuminance(image, options_.saturationLevel);
  const double sigma = options_.smoothSigma;
  const cv::Rect region = smoothRegion & cv::Rect(0, 0, f.cols, f.rows);
  if (sigma > 0.0 && !region.empty()) {
    // Saturated pixels stay saturated (1.0) after smoothing: smooth, then put them back.
    // The filter reads `radius` pixels around the rectangle, so the smoothed values match
    // the whole-image filter there (to rounding). Those pixels go to it inside a matrix of
    // their own (the rectangle grown by the radius, clipped to the image), not as an ROI's
    // outside: OpenCV 4.6's float bilateral filter sizes its weight table from the value
    // range of the matrix it is given and read past the table (freed memory: valgrind, and
    // features that changed from run to run) where the pixels around an ROI lay outside it.
    const int radius = static_cast<int>(std::ceil(2.0 * sigma));
    const cv::Rect whole(0, 0, f.cols, f.rows);
    const cv::Rect grown =
        cv::Rect(region.x - radius, region.y - radius, region.width + 2 * radius, region.height + 2 * radius) & whole;
    const cv::Mat around = grown == whole ? f : f(grown).clone();
    cv::Mat smooth;
    cv::bilateralFilter(around, smooth, 2 * radius + 1, options_.smoothRange, sigma, cv::BORDER_REPLICATE);
    cv::Mat part = f(region);
    const cv::Mat saturated = part >= static_cast<float>(options_.saturationLevel);
    cv::Mat inner = smooth(region - grown.tl());
    inner.setTo(1.0f, saturated);
    inner.copyTo(part);
  }
  return f;
}

NormalMap PhotometricStereo::solve(const std::vector<cv::Mat>& frames, const cv::Mat& ambient) const {
  NormalMap out;
  solve(frames, ambient, out);
  return out;
}

void PhotometricStereo::solve(const std::vector<cv::Mat>& frames, const cv::Mat& ambient,
                              NormalMap& out) const {
  checkFrames(frames, ambient);
  const cv::Size size = frames[0].size();
  const bool reused = out.nx.size() == size && out.nx.type() == CV_32F && out.nz.size() == size &&
                      out.nz.type() == CV_32F && out.albedo.size() == size &&
                      out.albedo.type() == CV_32F;
  out.nx.create(size, CV_32F);
  out.nz.create(size, CV_32F);
  out.albedo.create(size, CV_32F);
  out.mask.create(size, CV_8U);
  if (full3d()) {
    out.ny.create(size, CV_32F);
  } else {
    out.ny.release();
  }
  out.completed.release();
  if (lights_.size() == 2 && !anyNear_) {
    solveTwoDistant(frames, ambient, out, reused);
    if (options_.completeShadows) completeShadows(frames, ambient, out);
  } else {
    // Two near lights complete their attached shadows inside the general solve.
    if (!full3d() && options_.completeShadows) out.completed = cv::Mat::zeros(size, CV_8U);
    solveGeneral(frames, ambient, out);
  }
}

namespace {

// One row of the two-light solve: a fixed 2×2 inverse, branch-free arithmetic per pixel.
struct TwoLightRow {
  float a00, a01, a10, a11, sat, dark, minAlbedo2;
};

// Pixels [x0, x1) of a row in plain C++ (the ends of a streamed row, and other CPUs).
inline void solveTwoLightPixels(const TwoLightRow& k, int x0, int x1, const float* __restrict p1,
                                const float* __restrict p2, const float* __restrict pa,
                                float* __restrict nx, float* __restrict nz,
                                float* __restrict alb, std::uint8_t* __restrict mask) {
  for (int x = x0; x < x1; ++x) {
    const float r1 = p1[x], r2 = p2[x];
    const float i1 = r1 - pa[x], i2 = r2 - pa[x];
    const float mx = k.a00 * i1 + k.a01 * i2;
    const float mz = k.a10 * i1 + k.a11 * i2;
    const float len2 = mx * mx + mz * mz;
    // Every test as a comparison (NaN compares false, so a NaN input is invalid).
    const bool ok = (r1 < k.sat) & (r2 < k.sat) & (i1 > k.dark) & (i2 > k.dark) & (mz > 0.0f) &
                    (len2 > k.minAlbedo2);
    // Computed unconditionally then selected: no conditional (possibly trapping) arithmetic,
    // so the loop vectorises; the select also keeps a NaN input from leaking through 0 · NaN.
    const float len = std::sqrt(len2 + 1e-30f);
    const float inv = 1.0f / len;
    nx[x] = ok ? mx * inv : 0.0f;
    nz[x] = ok ? mz * inv : 0.0f;
    alb[x] = ok ? len : 0.0f;
  }
  for (int x = x0; x < x1; ++x) mask[x] = alb[x] > 0.0f ? 255 : 0;
}

// A whole frame's outputs (nx, nz, albedo: 12 bytes a pixel, 15 MB at 1280×960) do not stay in
// the caches, and ordinary stores first read every output line from memory: the solve is
// bound by memory traffic, not arithmetic (AVX2 was measured no faster than SSE2). Streaming
// (non-temporal) stores skip that read: 1280×960 in 1.9 ms instead of 4.9 ms in a
// stand-alone test. Small maps (a rectangle's crop) are read again right away from the cache,
// and fresh buffers take a page fault per page anyway, so both keep ordinary stores.
constexpr size_t kStreamBytes = 4u << 20;

void solveTwoLightRow(const TwoLightRow& k, int cols, bool stream, const float* __restrict p1,
                      const float* __restrict p2, const float* __restrict pa,
                      float* __restrict nx, float* __restrict nz, float* __restrict alb,
                      std::uint8_t* __restrict mask) {
#if defined(__SSE2__)
  if (stream) {
    // Outputs share one alignment (same column count, 64-byte aligned buffers): scalar until
    // 16-byte aligned, 4 pixels at a time, scalar tail. The same operations in the same order
    // as the scalar code, so the results are bit-identical.
    int x = 0;
    while (x < cols && (reinterpret_cast<std::uintptr_t>(nx + x) & 15u)) ++x;
    const bool aligned = ((reinterpret_cast<std::uintptr_t>(nz + x) |
                           reinterpret_cast<std::uintptr_t>(alb + x)) & 15u) == 0;
    if (aligned) {
      solveTwoLightPixels(k, 0, x, p1, p2, pa, nx, nz, alb, mask);
      const __m128 a00 = _mm_set1_ps(k.a00), a01 = _mm_set1_ps(k.a01);
      const __m128 a10 = _mm_set1_ps(k.a10), a11 = _mm_set1_ps(k.a11);
      const __m128 sat = _mm_set1_ps(k.sat), dark = _mm_set1_ps(k.dark);
      const __m128 minAlbedo2 = _mm_set1_ps(k.minAlbedo2), zero = _mm_setzero_ps();
      const __m128 eps = _mm_set1_ps(1e-30f), one = _mm_set1_ps(1.0f);
      for (; x + 4 <= cols; x += 4) {
        const __m128 r1 = _mm_loadu_ps(p1 + x), r2 = _mm_loadu_ps(p2 + x), am = _mm_loadu_ps(pa + x);
        const __m128 i1 = _mm_sub_ps(r1, am), i2 = _mm_sub_ps(r2, am);
        const __m128 mx = _mm_add_ps(_mm_mul_ps(a00, i1), _mm_mul_ps(a01, i2));
        const __m128 mz = _mm_add_ps(_mm_mul_ps(a10, i1), _mm_mul_ps(a11, i2));
        const __m128 len2 = _mm_add_ps(_mm_mul_ps(mx, mx), _mm_mul_ps(mz, mz));
        const __m128 lit = _mm_and_ps(_mm_and_ps(_mm_cmplt_ps(r1, sat), _mm_cmplt_ps(r2, sat)),
                                      _mm_and_ps(_mm_cmpgt_ps(i1, dark), _mm_cmpgt_ps(i2, dark)));
        const __m128 ok = _mm_and_ps(lit, _mm_and_ps(_mm_cmpgt_ps(mz, zero), _mm_cmpgt_ps(len2, minAlbedo2)));
        const __m128 len = _mm_sqrt_ps(_mm_add_ps(len2, eps));
        const __m128 inv = _mm_div_ps(one, len);
        _mm_stream_ps(nx + x, _mm_and_ps(ok, _mm_mul_ps(mx, inv)));
        _mm_stream_ps(nz + x, _mm_and_ps(ok, _mm_mul_ps(mz, inv)));
        _mm_stream_ps(alb + x, _mm_and_ps(ok, len));
        const int bits = _mm_movemask_ps(ok);
        for (int j = 0; j < 4; ++j) mask[x + j] = (bits >> j) & 1 ? 255 : 0;
      }
      solveTwoLightPixels(k, x, cols, p1, p2, pa, nx, nz, alb, mask);
      return;
    }
  }
#else
  (void)stream;
#endif
  solveTwoLightPixels(k, 0, cols, p1, p2, pa, nx, nz, alb, mask);
}

// One attached-shadow pixel: lit by the light with scaled x–z direction `on` (value iOn), dark
// under `off`. The plain 2×2 solve with the dark value clamped at zero: the terminator of
// `off` on the lit side when iOff <= 0 (or when the dim value gives no normal facing the
// camera), the plain estimate when the pixel is only dim.
bool completePixel(const double on[2], const double off[2], double iOn, double iOff,
                   double minAlbedo, float& nx, float& nz, float& albedo) {
  const double det = on[0] * off[1] - on[1] * off[0];
  if (!(std::abs(det) > 1e-12)) return false;
  for (double io : {std::max(0.0, iOff), 0.0}) {
    const double mx = (off[1] * iOn - on[1] * io) / det, mz = (on[0] * io - off[0] * iOn) / det;
    const double len = std::hypot(mx, mz);
    if (mz > 0.0 && len > minAlbedo) {
      nx = static_cast<float>(mx / len), nz = static_cast<float>(mz / len);
      albedo = static_cast<float>(len);
      return true;
    }
    if (io == 0.0) break;
  }
  return false;
}

}  // namespace

// The hot path: two distant lights, row by row.
void PhotometricStereo::solveTwoDistant(const std::vector<cv::Mat>& f, const cv::Mat& ambient,
                                        NormalMap& out, bool reused) const {
  const TwoLightRow k{static_cast<float>(inv2_[0][0]), static_cast<float>(inv2_[0][1]),
                      static_cast<float>(inv2_[1][0]), static_cast<float>(inv2_[1][1]),
                      static_cast<float>(options_.saturationLevel),
                      static_cast<float>(options_.darkThreshold),
                      static_cast<float>(options_.minAlbedo * options_.minAlbedo)};
  const int cols = f[0].cols;
  const std::vector<float> zeros(static_cast<size_t>(cols), 0.0f);
  const bool stream = reused && out.nx.total() * 12 > kStreamBytes;
  for (int y = 0; y < f[0].rows; ++y)
    solveTwoLightRow(k, cols, stream, f[0].ptr<float>(y), f[1].ptr<float>(y),
                     ambient.empty() ? zeros.data() : ambient.ptr<float>(y), out.nx.ptr<float>(y),
                     out.nz.ptr<float>(y), out.albedo.ptr<float>(y),
                     out.mask.ptr<std::uint8_t>(y));
#if defined(__SSE2__)
  if (stream) _mm_sfence();  // streamed stores visible before the map is used
#endif
}

// A pixel lit by one light and dark under the other lies in the dark light's attached shadow:
// its normal is at least 90° from that light. The estimate is the plain 2×2 solve with the
// dark light's value clamped at zero: in a true shadow (value ≤ 0) the terminator itself (the
// normal perpendicular to the dark light, on the lit light's side), exact at the shadow's edge
// with an error that grows into the shadow; on a pixel that is only dim (0 < value < dark)
// the plain solve's own estimate, which lies between the terminator and the lit side. (An estimate from the lit light and the neighbours' albedo was
// tried on DiLiGenT and is worse: near the lit light's direction the cosine is flat.)
void PhotometricStereo::completeShadows(const std::vector<cv::Mat>& f, const cv::Mat& ambient,
                                        NormalMap& out) const {
  out.completed = cv::Mat::zeros(out.mask.size(), CV_8U);
  const float sat = static_cast<float>(options_.saturationLevel);
  const float dark = static_cast<float>(options_.darkThreshold);
  for (int y = 0; y < out.mask.rows; ++y) {
    const float* raw[2] = {f[0].ptr<float>(y), f[1].ptr<float>(y)};
    const float* pa = ambient.empty() ? nullptr : ambient.ptr<float>(y);
    const std::uint8_t* m = out.mask.ptr<std::uint8_t>(y);
    std::uint8_t* c = out.completed.ptr<std::uint8_t>(y);
    float* nx = out.nx.ptr<float>(y);
    float* nz = out.nz.ptr<float>(y);
    float* alb = out.albedo.ptr<float>(y);
    for (int x = 0; x < out.mask.cols; ++x) {
      if (m[x]) continue;
      float i[2];
      bool lit[2];
      for (int k = 0; k < 2; ++k) {
        i[k] = raw[k][x] - (pa ? pa[x] : 0.0f);
        lit[k] = raw[k][x] < sat && i[k] > dark;
      }
      if (lit[0] == lit[1]) continue;  // both dark (cast shadow, background) or both lit
      const int on = lit[0] ? 0 : 1, off = 1 - on;
      if (!(raw[off][x] < sat)) continue;
      if (completePixel(s2_[on], s2_[off], i[on], i[off], options_.minAlbedo, nx[x], nz[x], alb[x]))
        c[x] = 255;
    }
  }
}

// Everything else: near lights (directions per pixel) and three or more lights (per-pixel
// subsets of usable lights). Normal equations M m = b accumulated light by light over a row,
// then a closed-form 2×2 or 3×3 solve per pixel; with distant lights, pixels where every light
// is usable take the precomputed inverse.
void PhotometricStereo::solveGeneral(const std::vector<cv::Mat>& f, const cv::Mat& ambient,
                                     NormalMap& out) const {
  const int n = static_cast<int>(lights_.size());
  const bool d3 = n >= 3;
  const int cols = f[0].cols, rows = f[0].rows;
  const double sat = options_.saturationLevel, dark = options_.darkThreshold;
  const double minAlbedo = options_.minAlbedo;
  const double maxCond2 = options_.maxConditionNumber * options_.maxConditionNumber;
  const double focal = options_.focalPx > 0.0 ? options_.focalPx : static_cast<double>(cols);
  const double cx = options_.principalPoint ? options_.principalPoint->x : (cols - 1) / 2.0;
  const double cy = options_.principalPoint ? options_.principalPoint->y : (rows - 1) / 2.0;
  const double dist = options_.nearDistance;
  const int minLights = d3 ? 3 : 2;

  // Per light: the scaled direction s_k = E_k L_k for distant lights (x–z only with 2 lights).
  std::vector<Eigen::Vector3d> sDist(n);
  std::vector<double> nearRef(n, 0.0);  // near: distance from the light to the target centre
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d l = lights_[k].direction.normalized();
    if (!d3) l.y() = 0.0;
    sDist[k] = lights_[k].intensity * l;
    if (lights_[k].position) nearRef[k] = (*lights_[k].position - Eigen::Vector3d(0, 0, -dist)).norm();
  }

  std::vector<double> M(static_cast<size_t>(cols) * 6), b(static_cast<size_t>(cols) * 3),
      m(static_cast<size_t>(cols) * 3);
  std::vector<int> count(static_cast<size_t>(cols));
  std::vector<Eigen::Vector3d> s(static_cast<size_t>(cols));

  auto lightRow = [&](int k, int y) {
    // s[x] for light k on row y.
    if (!lights_[k].position) {
      std::fill(s.begin(), s.end(), sDist[k]);
      return;
    }
    const Eigen::Vector3d& pos = *lights_[k].position;
    const double py = -(y - cy) / focal * dist;
    for (int x = 0; x < cols; ++x) {
      const Eigen::Vector3d p((x - cx) / focal * dist, py, -dist);
      Eigen::Vector3d d = pos - p;
      const double r = d.norm();
      d /= r;
      if (!d3) d.y() = 0.0;
      const double fall = (nearRef[k] / r) * (nearRef[k] / r);
      s[x] = lights_[k].intensity * fall * d;
    }
  };

  std::vector<std::uint8_t> ok(static_cast<size_t>(cols));
  // Two near lights with completion: per pixel of the row, each light's scaled direction, the
  // light that reached it last and whether any light saturated it (completeShadows' rule).
  const bool complete = !d3 && !out.completed.empty();
  std::vector<Eigen::Vector3d> sBoth(complete ? 2 * static_cast<size_t>(cols) : 0);
  std::vector<int> litBy(static_cast<size_t>(cols));
  std::vector<std::uint8_t> saturated(static_cast<size_t>(cols));
  auto solvePixel = [&](int x, double* r) {
    if (count[x] < minLights) return false;
    const double* Mx = &M[6 * x];
    const double* bx = &b[3 * x];
    if (d3) {
      if (!anyNear_ && count[x] == n) {
        for (int i = 0; i < 3; ++i)
          r[i] = pinv_[3 * i] * bx[0] + pinv_[3 * i + 1] * bx[1] + pinv_[3 * i + 2] * bx[2];
        return true;
      }
      // Symmetric 3×3 [A B C; B D E; C E F] by its adjugate.
      const double A = Mx[0], B = Mx[1], C = Mx[2], D = Mx[3], E = Mx[4], F = Mx[5];
      const double c00 = D * F - E * E, c01 = C * E - B * F, c02 = B * E - C * D;
      const double c11 = A * F - C * C, c12 = B * C - A * E, c22 = A * D - B * B;
      const double det = A * c00 + B * c01 + C * c02;
      const double tr = (A + D + F) / 3.0;
      // det / (trace/3)^3 is the eigenvalue product over the cubed mean: small when the
      // usable lights at this pixel are nearly coplanar (ill-conditioned).
      if (!(det > tr * tr * tr / maxCond2)) return false;
      r[0] = (c00 * bx[0] + c01 * bx[1] + c02 * bx[2]) / det;
      r[1] = (c01 * bx[0] + c11 * bx[1] + c12 * bx[2]) / det;
      r[2] = (c02 * bx[0] + c12 * bx[1] + c22 * bx[2]) / det;
      return true;
    }
    const double A = Mx[0], C = Mx[2], F = Mx[5];
    const double det = A * F - C * C;
    const double tr = (A + F) / 2.0;
    if (!(det > tr * tr / maxCond2)) return false;
    r[0] = (F * bx[0] - C * bx[2]) / det;
    r[2] = (A * bx[2] - C * bx[0]) / det;
    return true;
  };

  for (int y = 0; y < rows; ++y) {
    const float* pa = ambient.empty() ? nullptr : ambient.ptr<float>(y);
    for (int pass = 0; pass < (d3 && options_.specularRejection > 0.0 ? 2 : 1); ++pass) {
      std::fill(M.begin(), M.end(), 0.0);
      std::fill(b.begin(), b.end(), 0.0);
      std::fill(count.begin(), count.end(), 0);
      std::fill(saturated.begin(), saturated.end(), 0);
      for (int k = 0; k < n; ++k) {
        lightRow(k, y);
        if (complete) std::copy(s.begin(), s.end(), sBoth.begin() + k * cols);
        const float* pk = f[k].ptr<float>(y);
        for (int x = 0; x < cols; ++x) {
          const double raw = pk[x];
          const double i = raw - (pa ? pa[x] : 0.0f);
          bool use = raw < sat && i > dark;
          if (!(raw < sat)) saturated[x] = 1;
          if (use) litBy[x] = k;
          const Eigen::Vector3d& sk = s[x];
          if (use && pass == 1) {
            const double* mx = &m[3 * x];
            const double pred = sk.x() * mx[0] + sk.y() * mx[1] + sk.z() * mx[2];
            use = i <= pred * (1.0 + options_.specularRejection) + dark;
          }
          if (!use) continue;
          double* Mx = &M[6 * x];
          double* bx = &b[3 * x];
          Mx[0] += sk.x() * sk.x(); Mx[1] += sk.x() * sk.y(); Mx[2] += sk.x() * sk.z();
          Mx[3] += sk.y() * sk.y(); Mx[4] += sk.y() * sk.z(); Mx[5] += sk.z() * sk.z();
          bx[0] += sk.x() * i; bx[1] += sk.y() * i; bx[2] += sk.z() * i;
          ++count[x];
        }
      }
      for (int x = 0; x < cols; ++x) {
        double r[3] = {0.0, 0.0, 0.0};
        const bool solved = solvePixel(x, r);
        // The second (specular) pass keeps the first solve where too few lights remain.
        if (pass == 0 || solved) {
          double* mx = &m[3 * x];
          mx[0] = r[0], mx[1] = r[1], mx[2] = r[2];
          ok[x] = solved;
        }
      }
    }
    float* nx = out.nx.ptr<float>(y);
    float* nz = out.nz.ptr<float>(y);
    float* ny = d3 ? out.ny.ptr<float>(y) : nullptr;
    float* alb = out.albedo.ptr<float>(y);
    std::uint8_t* mask = out.mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < cols; ++x) {
      const double* mx = &m[3 * x];
      const double len = std::sqrt(mx[0] * mx[0] + mx[1] * mx[1] + mx[2] * mx[2]);
      const bool valid = ok[x] && std::isfinite(len) && len > minAlbedo && mx[2] > 0.0;
      const double inv = valid ? 1.0 / len : 0.0;
      nx[x] = valid ? static_cast<float>(mx[0] * inv) : 0.0f;
      nz[x] = valid ? static_cast<float>(mx[2] * inv) : 0.0f;
      if (ny) ny[x] = valid ? static_cast<float>(mx[1] * inv) : 0.0f;
      alb[x] = valid ? static_cast<float>(len) : 0.0f;
      mask[x] = valid ? 255 : 0;
    }
    if (complete) {
      // As completeShadows: one light lit, the other dark and not saturated (completePixel with
      // the near lights' directions at this pixel).
      std::uint8_t* c = out.completed.ptr<std::uint8_t>(y);
      for (int x = 0; x < cols; ++x) {
        if (mask[x] || count[x] != 1 || saturated[x]) continue;
        const int on = litBy[x], off = 1 - on;
        const Eigen::Vector3d& so = sBoth[static_cast<size_t>(on) * cols + x];
        const Eigen::Vector3d& sd = sBoth[static_cast<size_t>(off) * cols + x];
        const double son[2] = {so.x(), so.z()}, soff[2] = {sd.x(), sd.z()};
        const double i = f[on].ptr<float>(y)[x] - (pa ? pa[x] : 0.0f);
        const double iOff = f[off].ptr<float>(y)[x] - (pa ? pa[x] : 0.0f);
        if (completePixel(son, soff, i, iOff, minAlbedo, nx[x], nz[x], alb[x])) c[x] = 255;
      }
    }
  }
}

}  // namespace vigil
