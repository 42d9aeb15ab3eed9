#pragma once
// Depth cameras beside the colour cameras (FrameSource): frames of 16-bit millimetres (0 = no
// reading) with the depth camera's intrinsics and its pose relative to the colour camera it
// is registered to, or (PCD/PLY playback) a cloud of 3D points. Two sources: the simulated
// station's Kinect-class camera and a folder of depth PNGs / PCD / PLY files played back at
// a frame rate. No real sensor driver yet (OpenNI2 cannot be tested honestly without a
// device).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vigil/hw/frame_source.h"
#include "vigil/hw/sim/kinect_model.h"

namespace vigil::hw {

class SimStation;

struct DepthIntrinsicsPx {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  int width = 0, height = 0;
};

// Throws InputError when the intrinsics are missing or absurd for an image of their size:
// focal lengths outside [0.2, 20] × the width, a principal point outside the image.
void checkDepthIntrinsics(const DepthIntrinsicsPx& k, const std::string& who);

struct DepthFrame {
  cv::Mat depthMm;                       // CV_16UC1, 0 = no reading; empty for a cloud
  std::vector<Eigen::Vector3f> cloud;    // PCD/PLY playback: points, Vigil frame of the depth camera
  DepthIntrinsicsPx intrinsics;          // of depthMm (unset for a cloud)
  // Vigil frames (x right, y up, z towards the viewer): p_colour = colourFromDepth · p_depth.
  Eigen::Isometry3d colourFromDepth = Eigen::Isometry3d::Identity();
  Clock::time_point exposure;
  std::uint64_t sequence = 0;

  // The valid readings back-projected into the depth camera's Vigil frame (a point at depth
  // D has z = -D), or the cloud. Pixel order, row by row, zeros skipped.
  std::vector<Eigen::Vector3f> points() const;
  // Every pixel back-projected (NaN where no reading), row by row: the organised cloud.
  std::vector<Eigen::Vector3f> organisedPoints() const;
  int validCount() const;
};

// Checks what a source delivers: the depth image 16-bit single-channel of the intrinsics'
// size, sane intrinsics, at least one valid point. Throws InputError naming the source.
void checkDepthFrame(const DepthFrame& frame, const std::string& who);

class DepthSource {
 public:
  virtual ~DepthSource() = default;
  virtual std::string name() const = 0;
  virtual double nominalFps() const = 0;
  // The next frame, waiting at most `timeout`; empty on time-out. Throws DeviceUnplugged when
  // the sensor went away, DeviceError when the source ended or failed, InputError for a
  // frame that is not depth (wrong size or type, no valid point).
  virtual std::optional<DepthFrame> grab(std::chrono::milliseconds timeout) = 0;
};

// What a station configuration says about a camera's depth sensor.
struct DepthSourceSpec {
  // "sim" (the simulated station's depth camera, on `station`) or "folder" (playback).
  std::string kind;
  std::string path;  // folder: the folder of .png (16-bit mm), .pcd, .ply files, name order
  double fps = 15.0;
  bool loop = false;
  // Folder of PNGs: the depth camera's intrinsics (required).
  std::optional<DepthIntrinsicsPx> intrinsics;
  // The depth camera's pose in the colour camera's Vigil frame. Unset: the simulated
  // camera's own baseline (model.baseline), identity for a folder.
  std::optional<Eigen::Isometry3d> colourFromDepth;
  std::shared_ptr<SimStation> station;  // kind "sim"
  sim::KinectModel model;               // kind "sim"
};

// Throws InputError naming the bad key (unknown kind, no folder, fps outside (0, 120],
// missing or absurd intrinsics, a sim source without its station).
std::unique_ptr<DepthSource> openDepthSource(const DepthSourceSpec& spec);

}  // namespace vigil::hw
