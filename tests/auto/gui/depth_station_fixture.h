#pragma once
// A simulated station camera with a recorded depth sensor, for the GUI tests of depth for the
// operator (the analysis, the 3D dock and its screenshot).
#include "vigil/hw/sim/kinect_model.h"
#include "vigil/hw/sim/sim_station.h"
#include "vigil/hw/station/simulated_station.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QString>

#include <opencv2/imgcodecs.hpp>

namespace vigil::test {

// A recorded depth sensor beside the simulated station's camera: `frames` 16-bit PNGs of the
// scene as a Kinect-class sensor 2.5 cm to the left of the camera reads it, its range
// stretched to 25 m (the station camera looks far down the platform), in `folder`; the
// camera's depth entry plays them back.
inline void recordDepth(hw::CameraConfig& camera, const QString& folder, int frames) {
  hw::SimStationOptions o;
  o.scene.seed = camera.source.sim.seed;
  o.scene.width = camera.source.sim.width;
  o.scene.height = camera.source.sim.height;
  const hw::SimStation station(o);
  sim::KinectModel model;
  model.rangeStart = 20.0;
  model.rangeEnd = 25.0;
  const PinholeCamera depthCamera = sim::depthCameraOf(station.world().camera, model);
  const cv::Mat z = sim::trueDepth(station.world().scene, &station.world().walkers, depthCamera);
  ASSERT_TRUE(QDir().mkpath(folder));
  for (int k = 0; k < frames; ++k)
    ASSERT_TRUE(cv::imwrite(QDir(folder).filePath(QStringLiteral("d%1.png").arg(k, 3, 10, QLatin1Char('0'))).toStdString(),
                            sim::kinectReading(z, model, 100 + k)));
  const Intrinsics k = model.intrinsics();
  hw::DepthConfig d;
  d.kind = "folder";
  d.path = folder.toStdString();
  d.fps = 30;
  d.intrinsics = std::array<double, 6>{k.fx, k.fy, k.cx, k.cy, double(k.width), double(k.height)};
  d.translation = model.baseline;
  camera.depth = d;
}

inline hw::StationConfig commissionedStation() {
  hw::SimulatedStationRequest r;
  r.cameras = 1;
  r.seed = 2;
  r.width = 1280;  // the held item 11 m away is large enough to analyse
  r.height = 960;
  return hw::simulatedStation(r);
}

}  // namespace vigil::test
