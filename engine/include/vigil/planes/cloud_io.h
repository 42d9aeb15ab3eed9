#pragma once
// Point clouds in and out for the plane extraction: PCD and PLY files (read by PCL), or a
// 16-bit depth PNG (millimetres, 0 = no reading, as Kinect-class sensors give) with the
// camera's intrinsics, back-projected into Vigil's camera frame (x right, y up, z towards
// the camera: a point at depth D has z = -D). Out: an ASCII PLY with each point coloured by
// its plane.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace vigil::planes {

struct DepthIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
};

// By extension (.pcd, .ply, .png; any case). Throws InputError naming the file and the
// problem: missing, unreadable, not a cloud, no points, a PNG that is not 16-bit or given
// without intrinsics. Points that are not finite are dropped.
std::vector<Eigen::Vector3f> loadCloud(const std::string& path,
                                       const std::optional<DepthIntrinsics>& intrinsics = std::nullopt);

// The cloud with one colour per plane (grey: no plane), all-or-nothing (a temporary file
// renamed into place). `labels` as PlaneResult::labels. Throws OutputError.
void writeLabelledPly(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<int>& labels);

}  // namespace vigil::planes
