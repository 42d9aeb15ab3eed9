#pragma once
// Camera calibration from vanishing points of orthogonal scene directions (the thesis's
// future work, SPEC.md "Camera calibration from VPs").
//
// With square pixels and zero skew, the VPs v_i, v_j of two orthogonal directions satisfy
//   (v_i − c) · (v_j − c) + f² = 0
// for the principal point c and the focal length f (pixels). Two finite VPs give f with c at
// the image centre; three finite VPs of mutually orthogonal directions give c as the
// orthocentre of their triangle, then f. The rotation's columns are the unit directions
// K⁻¹ v_i, made orthonormal.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "vigil/core/vanishing_point.h"

namespace vigil {

struct VpCalibration {
  double focal = 0.0;                      // px
  double cx = 0.0, cy = 0.0;               // principal point, px
  // cv_from_world: column k is world axis k in OpenCV's camera frame (x right, y down,
  // z forward). World axes: the directions of the first, second and (given or cross
  // product) third VP.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  int vpsUsed = 0;
  // For three VPs: the largest disagreement |f_ij − f| between the three pairs (px).
  double focalSpread = 0.0;
};

// Throws InputError naming the problem: fewer than two VPs, a VP at infinity, VPs whose
// directions cannot be orthogonal for any focal length (near-parallel or same side), an
// image size that is not positive, a principal point outside the image.
VpCalibration calibrateFromVps(const std::vector<VanishingPoint>& vps, int width, int height);

// Calibration from a detector's labelled VPs (tracks, horizontal, vertical; `other` is
// never used): the first pair of finite VPs among (tracks, vertical), (horizontal,
// vertical), (tracks, horizontal) that can be orthogonal, principal point at the image
// centre. Why two and not three: a station camera's horizontal VP lies far outside the
// image, and the orthocentre of a triangle with one far corner moves by tens of pixels for
// a tenth of a degree, while the zenith and the tracks VP are the best-supported VPs of the
// view (poles, walls, rails). `used` receives the two VPs. Throws InputError when no pair
// qualifies.
VpCalibration calibrateFromDetectedVps(const std::vector<VanishingPoint>& detected, int width,
                                       int height, std::vector<VanishingPoint>* used = nullptr);

// Distance (m) from the camera centre to the floor point seen at pixel (x, y), for a camera
// `height` metres above the floor. `up` is the floor's normal in OpenCV's camera frame
// (pointing up). Throws InputError when the pixel looks at or above the horizon.
double floorDistance(const VpCalibration& calibration, const Eigen::Vector3d& up, double height,
                     double x, double y);

}  // namespace vigil

namespace vigil {

// A calibration turned into the station's world frame: z up (against the image's down), y
// along the ground direction of the first non-vertical VP used (pointing away from the
// camera), x = y × z. Columns of `cvFromWorld`: the world axes in OpenCV's camera frame.
struct StationPose {
  Eigen::Matrix3d cvFromWorld = Eigen::Matrix3d::Identity();
  Eigen::Vector3d upCv() const { return cvFromWorld.col(2); }
  // Degrees by which the two VPs used miss being orthogonal for the calibrated focal
  // length (0 for two VPs: the focal length is chosen to make them so; the third VP of
  // three shows the disagreement).
  double orthogonalityErrorDeg = 0;
};

// `used` are the VPs the calibration came from (as calibrateFromDetectedVps gives them).
// The vertical one, if any, gives up; otherwise up is the normal of the two ground
// directions. Throws InputError when fewer than two are finite.
StationPose stationPose(const VpCalibration& calibration, const std::vector<VanishingPoint>& used);

}  // namespace vigil
