#pragma once
// The operator's 3D dock's scene from an analysis (wiring: the points and needles are read off
// the engine's results, the widget only draws them): the analysed region's points, in the
// colour camera's Vigil frame (x right, y up, z towards the viewer, metres), and the
// photometric normals as needles on them.
//   - With depth (the registered readings of RegionAnalysis::depth), each reading on the
//     region is a point: the item as the depth sensor saw it.
//   - Without, the region's pixels on a plane facing the camera at the distance the analysis
//     used (the floor's, the lights' aim or, uncalibrated, the solve's assumed one): the
//     normals' shape is then shown by the needles alone.

#include "analysis/analysis_run.h"
#include "vigil/widgets/depth/cloud_scene.h"

namespace vigil::gui {

enum class AnalysisPointsSource { None, Depth, Plane };

struct AnalysisCloud {
  widgets::CloudScene scene;
  AnalysisPointsSource source = AnalysisPointsSource::None;
  double distanceM = 0;  // the item's distance the points were placed at (plane) or measured (depth)
  int needles = 0;
};

// At most `maxNeedles` needles, on every k-th (k >= 4) of the region's measured (or completed)
// pixels. None for a failed analysis.
AnalysisCloud analysisCloud(const AnalysisResult& result, int maxNeedles = 200);

}  // namespace vigil::gui
