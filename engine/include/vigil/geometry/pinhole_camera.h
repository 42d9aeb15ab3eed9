#pragma once
// A pinhole camera with known intrinsics and pose.
//
// Frames used here:
//  - world: any right-handed frame, metres (the simulated station uses X right across the
//    track, Y along the track away from the camera, Z up);
//  - cv: OpenCV's camera frame, x right, y down, z forward (the optical axis);
//  - vigil: Vigil's camera frame for normals and lights, x right, y up, z towards the
//    camera, i.e. vigil = diag(1, -1, -1) · cv.
// Pixels: x = column, y = row, origin at the centre of the top-left pixel.

#include <Eigen/Core>
#include <optional>

namespace vigil {

struct Intrinsics {
  double fx = 1000.0, fy = 1000.0;  // focal lengths, px
  double cx = 639.5, cy = 479.5;    // principal point, px
  int width = 1280, height = 960;   // image size, px

  Eigen::Matrix3d K() const;
  // Principal point at the image centre ((W-1)/2, (H-1)/2) and square pixels.
  static Intrinsics centred(int width, int height, double focal);
};

// Depth cameras (the hw sources and the analysis' registration share these): focal lengths
// within 0.2–20 × the image width, and the principal point inside the image.
bool plausibleDepthFocal(double fx, double fy, int width);
bool principalPointInside(double cx, double cy, int width, int height);
// A depth reading of z metres at pixel (u, v), as a point in the depth camera's Vigil frame.
inline Eigen::Vector3f depthPixelToPoint(int u, int v, float z, float fx, float fy, float cx, float cy) {
  return Eigen::Vector3f((u - cx) * z / fx, -(v - cy) * z / fy, -z);
}

class PinholeCamera {
 public:
  // Identity pose at the world origin with default intrinsics.
  PinholeCamera() = default;
  // cvFromWorld rotates world vectors into the cv frame; centre is the optical centre in
  // world coordinates.
  PinholeCamera(const Intrinsics& intrinsics, const Eigen::Matrix3d& cvFromWorld,
                const Eigen::Vector3d& centre);

  // A camera at eye looking at target, with the image's up as close to worldUp as possible,
  // then turned by rollDeg about its optical axis.
  static PinholeCamera lookAt(const Intrinsics& intrinsics, const Eigen::Vector3d& eye,
                              const Eigen::Vector3d& target, const Eigen::Vector3d& worldUp,
                              double rollDeg = 0.0);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  const Eigen::Matrix3d& cvFromWorld() const { return cvFromWorld_; }
  const Eigen::Vector3d& centre() const { return centre_; }
  int width() const { return intrinsics_.width; }
  int height() const { return intrinsics_.height; }

  // Unit direction (world) of the ray through pixel (x, y).
  Eigen::Vector3d rayDirection(double x, double y) const;
  // Pixel of a world point; empty when the point is not in front of the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& worldPoint) const;
  // Homogeneous image point K·R·d of a world direction: its vanishing point.
  Eigen::Vector3d vanishingPoint(const Eigen::Vector3d& worldDirection) const;

  Eigen::Matrix3d vigilFromWorld() const;
  Eigen::Vector3d toVigilDirection(const Eigen::Vector3d& worldDirection) const;
  Eigen::Vector3d toVigilPoint(const Eigen::Vector3d& worldPoint) const;
  Eigen::Vector3d fromVigilDirection(const Eigen::Vector3d& vigilDirection) const;
  Eigen::Vector3d fromVigilPoint(const Eigen::Vector3d& vigilPoint) const;

 private:
  Intrinsics intrinsics_;
  Eigen::Matrix3d cvFromWorld_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
};

}  // namespace vigil
