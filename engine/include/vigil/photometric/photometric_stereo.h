#pragma once
// Photometric stereo (SPEC "Two-light photometric stereo"; thesis ch. 6; Woodham 1979).
//
// Per pixel, with I_k the frame under light k minus the ambient frame (lights off):
//   I_k = ρ E_k (L_k · N).
// Two lights (in the x–z plane): the 2×2 system [L_1x L_1z; L_2x L_2z] m = (I_1/E_1, I_2/E_2)
// gives m = ρ (N_x, N_z); N = m/|m|, ρ = |m|. Three or more lights: least squares for
// m = ρ N in 3D, using, per pixel, only the lights that are neither shadowed (dark) nor
// saturated there (at least three of them). The inverse (pseudo-inverse) of the light matrix
// is computed once per light set; the per-pixel loops are plain arithmetic on rows.
//
// Near lights (LightSource::position set): the direction and the inverse-square fall-off are
// evaluated per pixel on the plane z = -distance (the calibrated target distance) seen
// through a pinhole of the given focal length centred in the image.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vigil/core/light.h"
#include "vigil/photometric/normal_map.h"

namespace vigil {

struct PhotometricOptions {
  // A light is "dark" at a pixel (shadow, or grazing) when its ambient-subtracted value is
  // below this (fraction of full scale).
  double darkThreshold = 0.02;
  // A raw frame value at or above this (fraction of full scale) is saturated.
  double saturationLevel = 0.98;
  // Smallest |m| (albedo × intensity) accepted as a surface.
  double minAlbedo = 1e-3;
  // Largest condition number of the light matrix (whole set, and per pixel for the subsets of
  // three or more lights). Above it the set is rejected / the pixel is masked.
  double maxConditionNumber = 50.0;
  // Three or more lights: after a first solve, drop at each pixel the lights brighter than the
  // Lambertian prediction by more than this fraction (specular highlights) and solve again,
  // if at least three lights remain. 0 disables it.
  double specularRejection = 0.0;
  // Two lights (distant or near): complete attached-shadow pixels (one light lit, the other
  // dark, none saturated) by the plain 2×2 solve with the dark light's value clamped at zero:
  // in a true shadow the dark light's terminator normal on the lit light's side (a bound,
  // exact at the shadow's edge), on a pixel only dim the plain estimate. They are flagged in
  // NormalMap::completed, never in mask. Off for the bare solver; on in policy(), which every
  // command and the workstation use.
  bool completeShadows = false;
  // solveImages only: edge-preserving (bilateral) smoothing of every frame before the solve,
  // against sensor noise on dark surfaces: spatial standard deviation in pixels (0 = none) and
  // the intensity difference (fraction of full scale) beyond which neighbours stop mixing, so
  // an item's outline and its shadow's edge stay sharp.
  // Measured on the simulated station (σ = 2 grey levels, dark umbrella canopies): mean error
  // on the canopy 4.8° → 1.1°, on the board's shapes 0.8° → 0.2-0.4°.
  double smoothSigma = 1.5;
  double smoothRange = 0.04;
  // Near lights: distance of the target plane (m) and the focal length (pixels) of the
  // camera; focal <= 0 means "the image width".
  double nearDistance = 2.0;
  double focalPx = 0.0;
  // Near lights: the principal point (pixels) in the frames given; empty = their centre.
  // A caller that solves a crop passes the full image's principal point minus the crop's
  // origin, which lies outside the crop (negative even) when the crop is off-centre.
  std::optional<cv::Point2d> principalPoint;

  // Throws InputError naming the offending value.
  void check() const;

  // The one solve policy of vigil-cli (normals, classify, ps-eval, classify-eval) and the
  // workstation: these defaults with attached-shadow completion on. A rounded or faceted
  // item's flanks lie in one light's attached shadow once the lights stand 45° or more from
  // the view axis; dropping them reads its curvature as flatness.
  static PhotometricOptions policy() {
    PhotometricOptions o;
    o.completeShadows = true;
    return o;
  }
};

class PhotometricStereo {
 public:
  // Precomputes the inverse light matrix. Throws InputError on fewer than two lights, zero or
  // non-finite directions, non-positive intensities, or lights that are colinear (two lights:
  // in the x–z plane) / coplanar (three or more), or on invalid options.
  explicit PhotometricStereo(std::vector<LightSource> lights, PhotometricOptions options = {});

  const std::vector<LightSource>& lights() const { return lights_; }
  const PhotometricOptions& options() const { return options_; }
  bool full3d() const { return lights_.size() >= 3; }

  // The solve on prepared CV_32F luminance frames in full-scale units (toLuminance), one per
  // light, and an optional ambient frame of the same size (empty: no ambient). Throws
  // InputError on a wrong count, empty frames, different sizes or another type.
  NormalMap solve(const std::vector<cv::Mat>& frames, const cv::Mat& ambient = cv::Mat()) const;
  // The same into `out`, reusing its buffers when they have the right size and type (a live
  // stream solves every frame: fresh 20 MB per frame cost more in page faults than the solve).
  void solve(const std::vector<cv::Mat>& frames, const cv::Mat& ambient, NormalMap& out) const;

  // The same from camera or file images (8/16-bit, grey or colour): converted by toLuminance.
  NormalMap solveImages(const std::vector<cv::Mat>& images,
                        const cv::Mat& ambient = cv::Mat()) const;
  // The same with the edge-preserving smoothing applied only inside smoothRegion (clipped to
  // the images; the filter still reads the real pixels around it, so the normals there equal
  // those of the whole-image call to float rounding, 1e-5): a caller that measures only a rectangle but wants context
  // around it pays the smoothing for the rectangle alone.
  NormalMap solveImages(const std::vector<cv::Mat>& images, const cv::Mat& ambient,
                        const cv::Rect& smoothRegion) const;
  // One image as solveImages prepares it: its luminance (toLuminance), smoothed inside
  // smoothRegion. For a caller that prepares its frames alongside other work and then calls
  // solve(); the images of one set are independent, and solveImages prepares them in parallel.
  cv::Mat prepareImage(const cv::Mat& image, const cv::Rect& smoothRegion) const;

 private:
  void checkFrames(const std::vector<cv::Mat>& frames, const cv::Mat& ambient) const;
  // reused: out's buffers were there already (a live stream's), which is when streaming stores
  // pay off; into fresh pages they were measured twice as slow.
  void solveTwoDistant(const std::vector<cv::Mat>& f, const cv::Mat& ambient, NormalMap& out,
                       bool reused) const;
  void completeShadows(const std::vector<cv::Mat>& f, const cv::Mat& ambient, NormalMap& out) const;
  void solveGeneral(const std::vector<cv::Mat>& f, const cv::Mat& ambient, NormalMap& out) const;

  std::vector<LightSource> lights_;
  PhotometricOptions options_;
  bool anyNear_ = false;
  // Two distant lights: the inverse of the 2×2 matrix with rows E_k (L_kx, L_kz).
  double inv2_[2][2] = {{0, 0}, {0, 0}};
  double s2_[2][2] = {{0, 0}, {0, 0}};  // the 2×2 matrix itself
  // Three or more distant lights: the pseudo-inverse (3 × K) of the scaled light matrix.
  std::vector<double> pinv_;
};

// "light 2 image is 640×480 but light 1 image is 1280×960" style checks of a set of frames
// (names used in messages: "light k image", "ambient image"). Throws InputError.
void checkSameSize(const std::vector<cv::Mat>& frames, const cv::Mat& ambient);

}  // namespace vigil
