#pragma once
// The floor as a calibrated camera sees it (commissioning's Calibration tab, the ruler):
// from the focal length, principal point, rotation (cv_from_world, world z up) and the
// camera's height above the floor, an image point becomes a floor point in metres, two
// floor points a distance, and a floor point with a point straight above it a height. The
// world frame: the camera centre at (0, 0, height), the floor z = 0. Pixel (i, j) is the
// centre of the pixel, as the VPs and the calibration use it.
//
// Also the technician's acceptance of VPs: a calibration only from VPs whose directions can
// be orthogonal for a plausible lens, refused with the reason otherwise.

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "vigil/calib/vp_calibration.h"
#include "vigil/core/vanishing_point.h"

namespace vigil {

// What a lens can plausibly be (horizontal field of view) and how far from a right angle the
// VPs' directions may be.
struct VpAcceptance {
  double minFovDeg = 15.0;
  double maxFovDeg = 130.0;
  double maxOrthogonalityErrorDeg = 3.0;
};

struct AcceptedCalibration {
  VpCalibration calibration;
  StationPose pose;                  // cv_from_world with world z up
  double orthogonalityErrorDeg = 0;  // of the VPs used, at the calibrated focal length
  double fovDeg = 0;                 // horizontal field of view it gives
};

// Calibration from the two or three VPs the technician accepted (finite, of orthogonal scene
// directions). Throws InputError naming the problem: too few or too many VPs, a VP at
// infinity, directions that are not orthogonal enough — for two VPs, no focal length of a
// plausible lens makes them orthogonal (the message says by how many degrees they miss at
// best); for three, they disagree by more than the limit.
AcceptedCalibration calibrateAcceptedVps(const std::vector<VanishingPoint>& vps, int width, int height,
                                         const VpAcceptance& limits = {});

class FloorModel {
 public:
  // Throws InputError for a focal length or height that is not positive and finite, or a
  // rotation that is not one.
  FloorModel(double focalPx, double cx, double cy, const Eigen::Matrix3d& cvFromWorld, double heightM);

  double height() const { return height_; }
  // The unit viewing ray of pixel (x, y) in the world frame.
  Eigen::Vector3d ray(double x, double y) const;
  // The floor point (world metres, z = 0) seen at pixel (x, y). Throws InputError when the
  // pixel looks at or above the horizon.
  Eigen::Vector3d floorPoint(double x, double y) const;
  // Metres between the floor points seen at pixels a and b.
  double floorDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  struct Height {
    double metres = 0;             // of the point above the foot
    Eigen::Vector3d foot;          // floor point, world metres
    Eigen::Vector2d topPixel;      // the clicked top moved onto the foot's vertical
  };
  // The height of the point seen at `top` that stands straight above the floor point seen
  // at `foot`: the point of the foot's vertical nearest to top's viewing ray. Throws
  // InputError when the foot sees no floor, the top's ray runs along the vertical, or the
  // top is below the floor.
  Height heightAbove(const Eigen::Vector2d& foot, const Eigen::Vector2d& top) const;

  // The pixel where world point `p` is seen; empty when it is behind the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p) const;

 private:
  double focal_, cx_, cy_, height_;
  Eigen::Matrix3d cvFromWorld_;
  Eigen::Vector3d centre_;
};

// The camera height that makes the floor distance between pixels a and b equal `lengthM`
// (a known length on the floor: a platform tile, a taped metre). Throws InputError for a
// length that is not positive, a pixel that sees no floor, or two pixels at one floor point.
double heightFromFloorLength(double focalPx, double cx, double cy, const Eigen::Matrix3d& cvFromWorld,
                             const Eigen::Vector2d& a, const Eigen::Vector2d& b, double lengthM);

// Where the horizon (the vanishing line of the floor, `upCv` its normal in OpenCV's camera
// frame) crosses the image [0, width − 1] × [0, height − 1]: its two ends, or empty when it
// runs outside the picture.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> horizonInImage(double focalPx, double cx, double cy,
                                                                          const Eigen::Vector3d& upCv, int width,
                                                                          int height);

// How the camera looks at the floor, in degrees: the optical axis below the horizontal
// (positive looking down) and the roll of the image about it (positive: the horizon falls to
// the right).
struct CameraAngles {
  double tiltDownDeg = 0;
  double rollDeg = 0;
};
CameraAngles cameraAngles(const Eigen::Matrix3d& cvFromWorld);

}  // namespace vigil
