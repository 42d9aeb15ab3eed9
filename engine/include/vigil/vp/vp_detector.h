#pragma once
// Vanishing-point detection on one image (SPEC.md "Vanishing points").
//
// Two methods:
//  - Station: the thesis's method (§4-1): Canny → standard Hough → 50 strongest lines →
//    clusters by angle (horizontal / vertical / tracks) → flag-and-vote line merging →
//    pairwise intersections voted by the product of the line votes → intersection merging →
//    the best VP of each cluster. With `adaptive` (the default) the Canny thresholds follow
//    the image's gradient statistics and the Hough threshold its size, so dark indoor scenes
//    still give lines; `adaptive = false` is the thesis as written (fixed 50/200 and 100).
//  - Manhattan (default): LSD segments (joined where they continue each other, then re-fitted
//    to the edge at full resolution with sub-pixel accuracy, segment_refine.h), then a
//    sequential consensus on the Gaussian sphere:
//    hypotheses from pairs of long segments, scored by the length-weighted segments that
//    point at them, refined by weighted least squares on the sphere, inliers removed, until
//    no hypothesis has enough support (an unknown number of VPs). The zenith is found
//    among the near-vertical VPs; the horizontal VPs are then re-estimated on one horizon
//    orthogonal to the zenith (an "Atlanta world"), with the focal length given
//    (`focal`) or estimated jointly (started from the zenith/VP pair that puts the most
//    support on its horizon); when the focal length is known, orthogonality to the
//    tracks/zenith pair decides which horizontal VP is `horizontal` and which `other`.
//
// Empty, constant, tiny or line-free images give an empty result (no VPs, no lines), never
// an error: "no structure found" is a valid answer. Colour or grey, 8 or 16 bit are
// accepted. Coordinates: pixels of the input image, x = column, y = row (down), origin at
// the centre of the top-left pixel. No NaN or huge number leaves: a VP further than
// `kMaxFiniteDiagonals` image diagonals from the centre is returned at infinity (w = 0).

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vigil/core/vanishing_point.h"

namespace vigil {

enum class VpMethod { Station, StationThesis, Manhattan };

// "station", "station-thesis", "manhattan". Throws InputError on an unknown name.
VpMethod vpMethodFromString(const std::string& name);
const char* toString(VpMethod method);

// A VP further than this many image diagonals from the image centre is kept at infinity.
constexpr double kMaxFiniteDiagonals = 1000.0;

struct VpOptions {
  VpMethod method = VpMethod::Manhattan;
  std::optional<double> focal;  // px; principal point at the image centre
};

// A supporting line: a segment (manhattan) or the visible chord of a Hough line (station),
// and the index into VpResult::vps of the VP it is assigned to (-1: none).
struct VpLine {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  int vp = -1;
};

// The detector's own horizon: a·x + b·y + c = 0 in pixels, (a, b) a unit vector with b ≥ 0.
enum class HorizonSource {
  Zenith,  // the image of the plane orthogonal to the zenith, with the focal length used
  Vps,     // through the two best non-vertical VPs
  OneVp,   // through the best non-vertical VP, orthogonal to the vertical VP's direction
};
const char* toString(HorizonSource source);  // "zenith", "vps", "one-vp"

struct VpHorizon {
  Eigen::Vector3d line = Eigen::Vector3d(0, 1, 0);
  HorizonSource source = HorizonSource::Vps;
};

struct VpResult {
  int width = 0, height = 0;
  VpMethod method = VpMethod::Manhattan;
  // Best first: the scene's structure (the zenith and the VPs on its horizon; every VP when
  // no zenith is found) before the other VPs, each group by decreasing vote (the summed
  // length in px of the lines assigned to it). `support[i]` counts vps[i]'s lines.
  std::vector<VanishingPoint> vps;
  std::vector<int> support;
  std::vector<VpLine> lines;
  std::optional<double> focal;      // manhattan: the focal length used or estimated (px)
  std::optional<VpHorizon> horizon;  // none when no non-vertical VP and no zenith is found
};

// Throws InputError on a focal length that is not positive and finite.
VpResult detectVanishingPoints(const cv::Mat& image, const VpOptions& options = {});

// Reads an image file for VP detection (any depth, colour or grey, unchanged). Throws
// InputError for a missing, unreadable or undecodable file.
cv::Mat readVpImage(const std::string& path);

// The individual methods, on an 8-bit grey image (no checks beyond empty/tiny).
VpResult detectStation(const cv::Mat& grey, bool adaptive);
VpResult detectManhattan(const cv::Mat& grey, std::optional<double> focal);

// A homogeneous point as a VanishingPoint of an image: finite within kMaxFiniteDiagonals
// diagonals of the image centre, else a direction at infinity. Non-finite h gives nullopt.
std::optional<VanishingPoint> imageVp(const Eigen::Vector3d& h, int width, int height,
                                      VpLabel label, double vote);

}  // namespace vigil
