#pragma once
// The station configuration (issue 14): one JSON file per station, written at
// commissioning, read by the workstation. For each camera: where its frames come from, its
// lights and where they hang, its timing, its calibration and its zones file.
//
// Loading is strict: a file that is not JSON, comes from a newer Vigil, has a key this
// version does not know or a value of the wrong type is refused with an InputError naming
// the file and the key ("station.json: cameras[1].lights.relays[0]: ..."). What only
// makes one camera unusable (a relay given to two lights, a light with no position) is not
// a load error: problems() names it, and the workstation runs the other cameras.
// Saving is all-or-nothing (a temporary file, flushed, then renamed over the old one).
//
// Frames: light positions and aims are in Vigil's camera frame (x right, y up, z towards
// the camera; metres), as LightSource. The rotation is OpenCV's cv_from_world (column k:
// world axis k in the cv camera frame), world z up.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vigil/core/vanishing_point.h"

namespace vigil::hw {

enum class SourceKind { Sim, Usb, Url, VideoFile, Folder };
// "sim", "usb", "url", "file", "folder".
const char* toString(SourceKind kind);

struct SimSourceConfig {
  std::string scene = "station";
  std::uint32_t seed = 1;
  int width = 640, height = 480;
  // Frames the simulated camera delivers late (0: at once), and how many undelivered frames
  // it queues (0: none, the newest wins), as real cameras and streams do.
  int deliveryDelayFrames = 0;
  int streamBufferFrames = 0;
  // The station camera hangs where a Kinect-class depth sensor beside it sees the platform
  // (sim::mountForDepth): for a camera with a simulated depth sensor.
  bool depthMount = false;
};

// A camera's depth sensor (issue 16): the simulated station's Kinect-class camera, or a
// folder played back (16-bit PNGs in millimetres with their intrinsics, or PCD/PLY clouds).
struct DepthConfig {
  std::string kind = "sim";  // "sim" or "folder"
  std::string path;          // folder
  double fps = 15.0;
  bool loop = false;
  // Folder of PNGs: the depth camera's intrinsics (fx, fy, cx, cy, width, height).
  std::optional<std::array<double, 6>> intrinsics;
  // The depth camera's pose in the colour camera's Vigil frame (m); unset: the simulated
  // camera's own baseline, identity for a folder.
  std::optional<Eigen::Matrix3d> rotation;
  std::optional<Eigen::Vector3d> translation;
};

struct CameraSourceConfig {
  SourceKind kind = SourceKind::Sim;
  SimSourceConfig sim;           // kind Sim
  int usbIndex = 0;              // kind Usb
  std::string location;          // kind Url (rtsp://, http(s)://), VideoFile, Folder
  double fps = 15.0;             // Sim and Folder: the frame rate; others: nominal
  // "sim station seed 1", "usb 0", the URL or path.
  std::string describe() const;
};

enum class LightsKind { Sim, Dcttech, None };
// "sim", "dcttech", "none".
const char* toString(LightsKind kind);

struct LightsConfig {
  LightsKind kind = LightsKind::Sim;
  std::string serial;         // Dcttech: the board's serial (empty: the only board)
  std::vector<int> relays;    // Dcttech: relay (1-based) of light 1, 2, ...
};

struct LightPlacement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, camera frame
  Eigen::Vector3d aim = Eigen::Vector3d(0, 0, -3);     // the point it is aimed at
  double intensity = 0.75;  // at the aim point, full scale for albedo 1
  // A light far enough away to be distant (a lab rig): only its direction, position − aim,
  // counts.
  bool distant = false;
};

struct CameraCalibration {
  std::vector<VanishingPoint> acceptedVps;  // as the technician accepted them
  double focalPx = 0;
  double cx = 0, cy = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // cv_from_world
  int width = 0, height = 0;                // the image size the calibration is for
  std::optional<double> heightM;            // camera above the floor; unset: no metric scale
  std::string acceptedBy, acceptedAt;       // who accepted it, when (UTC)
  // The floor's normal (up) in OpenCV's camera frame: the rotation's third column.
  Eigen::Vector3d upCv() const { return rotation.col(2); }
  // The same calibration for pictures of another size with the same aspect ratio (a
  // camera's sub-stream): focal length and principal point scaled. Throws InputError when
  // the aspect ratios differ by more than 1 %.
  CameraCalibration scaledTo(int width, int height) const;
};

struct CameraConfig {
  std::string name;
  CameraSourceConfig source;
  LightsConfig lights;
  std::vector<LightPlacement> placements;  // one per light
  int settleMs = 100;                       // after a switch, before a usable frame
  int watchdogMs = 3000;                    // longest a light may stay on
  // The capture sequence's check: each light frame must be this much brighter than ambient
  // in the operator's rectangle (grey levels; the test sequence suggests it). 0: unchecked.
  double minRise = 3.0;
  // The lights' aim distance set at commissioning (m along the optical axis); 0: unknown.
  double aimDistanceM = 0;
  std::optional<CameraCalibration> calibration;
  std::string zonesFile;  // relative paths: to the station file's folder
  std::optional<DepthConfig> depth;
  // The number of lights (sim and relay boards), 0 for none.
  int lightCount() const;
};

struct StationConfig {
  static constexpr int kVersion = 1;
  std::string name;
  std::vector<CameraConfig> cameras;
  // Where it was loaded from (not stored): relative zones files are resolved against it.
  std::string path;

  // What makes single cameras unusable, one line each naming the camera: a relay given to
  // two lights, a light without its placement, a calibration for another image size...
  std::vector<std::string> problems() const;
  // The problems of camera `index` only.
  std::vector<std::string> cameraProblems(std::size_t index) const;
  // Camera `name`, or null.
  const CameraConfig* camera(const std::string& name) const;
};

// Throws InputError naming `origin` and the key (syntax, version, unknown key, type,
// range); a file with no camera or two cameras of one name is refused too.
StationConfig parseStationConfig(const std::string& json, const std::string& origin);
StationConfig loadStationConfig(const std::string& path);
// Pretty JSON with a trailing newline; parseStationConfig gives the same configuration.
std::string stationConfigJson(const StationConfig& config);
// All-or-nothing (temporary file in the same folder, fsync, rename; mode 600). Throws
// OutputError naming the file; the old file is untouched then.
void saveStationConfig(const StationConfig& config, const std::string& path);

}  // namespace vigil::hw
