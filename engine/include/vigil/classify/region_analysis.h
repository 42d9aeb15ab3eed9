#pragma once
// The one analysis of an operator's rectangle (SPEC operating scenario, steps 4-6): one
// photometric solve of the rectangle with context around it, the item inside it, the shape
// templates, the knife / umbrella / uncertain verdict and, with a tree, the object class and
// its functionality. Every caller (the workstation's analysis and live maps, the demo
// incidents, `vigil-cli classify` and `classify-eval`) goes through analyseRegion, so the
// normals an operator sees are the ones the verdict used.

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "vigil/classify/item_depth.h"
#include "vigil/classify/object_classifier.h"
#include "vigil/classify/verdict.h"
#include "vigil/core/light.h"
#include "vigil/core/progress.h"
#include "vigil/photometric/normal_map.h"
#include "vigil/photometric/photometric_stereo.h"
#include "vigil/shape/item_region.h"
#include "vigil/shape/shape_fit.h"

namespace vigil {

// One capture sequence: a frame under each light and the ambient frame (all lights off, may
// be empty), 8/16-bit, grey or colour, all of one size; the lights in the same order.
struct LightCapture {
  std::vector<cv::Mat> lit;
  cv::Mat ambient;
  std::vector<LightSource> lights;
};

// Where the light geometry at the item (its distance, the camera's focal length) came from;
// the verdict says it.
enum class GeometrySource {
  Given,         // the caller gave it (files with their lights, evaluations)
  Floor,         // calibrated camera; the floor under the holder's feet gave the distance
  LightsAim,     // calibrated camera; the lights' aim distance set at commissioning
  Depth,         // a depth camera measured it
  Uncalibrated,  // no calibration: distant lights assumed
};
// "given", "floor", "lights-aim", "depth", "uncalibrated".
const char* toString(GeometrySource source);
// Throws InputError for an unknown name.
GeometrySource geometrySourceFromString(const std::string& name);

struct RegionAnalysisOptions {
  // The solve: thresholds, smoothing, shadow completion and, for near lights, the whole
  // frame's pinhole (focal length, principal point; empty = the frame's centre) and the
  // item's distance. analyseRegion keeps that geometry for the patch it solves.
  PhotometricOptions photometric;
  VerdictOptions verdict;
  // The tree for the object class (not owned; null: no object class).
  const ObjectClassifier* classifier = nullptr;
  // Size of one pixel at the item's distance in metres (distance / focal) when the camera is
  // calibrated, 0 when not (the tree then predicts without the size).
  double metresPerPixel = 0.0;
  // False: the normals only, no item, fit or verdict (live maps at the camera's rate).
  bool decide = true;
  // Where photometric's geometry came from (kept with the result, said with the verdict).
  GeometrySource geometry = GeometrySource::Given;
  // A depth camera's frame of the same moment (not owned; null: none). With a calibrated
  // camera (photometric.focalPx > 0, geometry not Uncalibrated) it gives the item's distance:
  // the median depth on the region solves the normals; when the median on the item found
  // there differs by more than 5 %, the region is solved again at the item's. The item's size
  // in metres (metresPerPixel) then follows from it and geometry becomes Depth. A frame that
  // cannot be used (wrong type or size, absurd intrinsics, no valid reading on the region)
  // is set aside with its reason (RegionAnalysis::depth) and the analysis goes on with the
  // geometry above.
  const DepthImage* depth = nullptr;
  // The camera has a depth sensor but the caller has no frame from it (NoFrame: unplugged,
  // stopped): said with the verdict, the analysis goes on without depth.
  DepthFallback depthMissing = DepthFallback::None;
  std::string depthMissingDetail;  // English
};

// What the depth did for an analysis.
struct DepthUse {
  bool used = false;
  // The item's distance (m): the normals were solved at it, or at the region's median within
  // 5 % of it.
  double distanceM = 0.0;
  int readings = 0;        // registered readings the median was taken over
  bool overItem = false;   // the item's readings (else the region's)
  DepthFallback fallback = DepthFallback::None;  // why not used (None: used or no sensor)
  std::string problem;                           // English, with fallback
  // The readings registered to the colour camera over the patch: CV_32F metres along its
  // axis, 0 where none (empty without depth): the 3D view's points.
  cv::Mat registered;
};

struct RegionAnalysis {
  cv::Rect region;    // the operator's rectangle, image pixels
  cv::Rect patch;     // what was solved: the rectangle with context, image pixels
  NormalMap normals;  // over patch; smoothed inside the rectangle
  ItemRegion item;    // patch coordinates
  ShapeFit fit;
  Verdict verdict;                         // item, fit and verdict unset without `decide`
  // With a classifier, when the item was measured (not for too few valid pixels or no
  // template near it: the tree's features are the fit's).
  std::optional<ObjectPrediction> object;
  double metresPerPixel = 0.0;             // as given, or from the depth
  GeometrySource geometry = GeometrySource::Given;  // as given, or Depth
  DepthUse depth;

  // The normals inside the rectangle (a deep copy, region-sized): what the operator sees.
  NormalMap regionNormals() const;
  // The rectangle in patch coordinates.
  cv::Rect regionInPatch() const { return region - patch.tl(); }
};

// Throws InputError when the capture is empty or inconsistent (sizes, light count), when
// region is not inside the frames or smaller than 8×8, or on the solver's bad inputs; Cancelled
// when progress is cancelled between stages.
RegionAnalysis analyseRegion(const LightCapture& capture, const cv::Rect& region,
                             const RegionAnalysisOptions& options = {},
                             Progress& progress = Progress::none());

// The rectangle an operator draws around an item's box: a fifth of its size as margin on every
// side (the 10-25 % the item finder is built for, at least 2 px), clipped to the frame.
cv::Rect operatorRectangle(const cv::Rect& item, const cv::Size& frame);

}  // namespace vigil
