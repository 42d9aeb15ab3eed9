#pragma once
// The simulated station's held items with the light geometry taken four ways (geometry-eval
// side by side, classify-eval --bench station one at a time):
//   truth         the simulator's camera (focal length, centre) and the item's true distance;
//   commissioned  the camera's commissioning only: the calibration from its detected and
//                 accepted VPs and the lights' aim distance;
//   floor         the same calibration, the distance from the calibrated floor under the
//                 holder's feet (the true foot point stands in for the zone watch's);
//   depth         the same calibration, the distance from a depth sensor beside the camera
//                 (engine classify/item_depth.h), the floor when the depth is refused.
// The depth sensor has the Kinect's noise (σ(z) = 1.5 mm · z², disparity steps, no reading at
// depth edges) and its 2.5 cm baseline, but reads to 20 m: the station's held items stand
// 9–13 m from its camera, beyond a Kinect's 4 m. The truth is read only to score and for the
// truth column.
#include <optional>
#include <string>

#include "vigil/classify/region_analysis.h"
#include "vigil/hw/sim/kinect_model.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/hw/station/station_config.h"

namespace vigil::cli {

struct StationBenchCase {
  sim::RenderedSet set;
  hw::CameraConfig camera;  // commissioned from its own picture
  cv::Rect roi;             // the operator's rectangle around the held item
  std::string label;        // knife, umbrella
  double trueDistance = 0;  // m
  bool observable = false;  // within 45° of the vertical
  DepthImage depth;         // the depth sensor's frame
};

// The depth sensor of the bench (see the file comment).
sim::KinectModel stationDepthModel();

// Station camera `seed` rendered at width × height and commissioned; empty when its held item
// shows fewer than 4 × 8 pixels.
std::optional<StationBenchCase> stationBenchCase(std::uint32_t seed, int width, int height);

// "truth", "commissioned", "floor", "depth".
bool isStationGeometry(const std::string& name);

// The capture and options of `geometry` for a case; false when it does not apply (floor and
// depth need a calibration; floor a camera height and a foot below the horizon). An
// uncalibrated camera's commissioned geometry is distant lights, as in the workstation.
bool stationGeometry(const StationBenchCase& c, const std::string& geometry, LightCapture* capture,
                     RegionAnalysisOptions* options);

}  // namespace vigil::cli
