#pragma once
// Knife / umbrella / uncertain from the normals inside an operator's rectangle (SPEC "Shape
// recognition and the verdict"). A knife blade is flat (cuboid), a folded umbrella rounded
// (half-cylinder). Two horizontal lights only observe curvature along x, so an item whose axis
// lies near the light baseline is "uncertain", never a guess.

#include <map>
#include <string>
#include <vector>

#include "vigil/photometric/photometric_stereo.h"
#include "vigil/shape/shape_fit.h"

namespace vigil {

struct VerdictOptions {
  // Two lights: an axis more than this many degrees from the vertical is "uncertain".
  double maxAxisFromVerticalDeg = 60.0;
  // Fewer valid pixels than this share of the item: "uncertain".
  double minValidFraction = 0.3;
  // A best template distance d above this means no template fits: "uncertain".
  double maxBestDistance = 0.25;
  // Below this confidence the verdict is "uncertain".
  double minConfidence = 0.2;
};

// What decided the verdict, so that an application can word `reason` in the operator's
// language from the verdict's own numbers.
enum class VerdictReason {
  TooFewValid,     // fit.coveredFraction() below the minimum: cast shadow, saturation, darkness
  AlongBaseline,   // item axis near the light baseline (item.axisAngleDeg): not observable
  NoTemplateFits,  // best distance above the limit
  Faceted,         // the prism fits best: neither blade nor canopy
  TooClose,        // the templates are too close to tell (confidence below the minimum)
  FlatOnlyTilted,  // flat only with the templates turned by fit.tiltDeg: no blade verdict
  Decided          // knife (cuboid) or umbrella (half-cylinder)
};

struct Verdict {
  ShapeKind shape = ShapeKind::Cuboid;
  std::string verdict = "uncertain";  // knife, umbrella, uncertain
  double confidence = 0.0;            // [0, 1]
  std::map<std::string, double> distances;  // template name → thesis d
  double validFraction = 0.0;         // of the item's pixels
  std::string reason;
  VerdictReason reasonCode = VerdictReason::TooFewValid;
  ItemRegion item;
  ShapeFit fit;
  // classifyRoi: the analysed patch (the rectangle with context, image coordinates) and its
  // normals; item.mask and item.roi are in this patch's coordinates.
  cv::Rect patch;
  NormalMap normals;
};

// The verdict from a fitted shape (pure decision rules).
Verdict decide(const ItemRegion& item, const ShapeFit& fit, const VerdictOptions& options = {});

// The whole chain on one rectangle: crop the frames around roi (with context for the item
// search), photometric stereo on the crop, item search, templates, verdict. images: one per
// light, 8/16-bit, grey or colour; ambient optional. Throws InputError when roi is not inside
// the images or smaller than 8×8 (and on the solver's bad inputs).
Verdict classifyRoi(const PhotometricStereo& solver, const std::vector<cv::Mat>& images,
                    const cv::Mat& ambient, const cv::Rect& roi,
                    const VerdictOptions& options = {});

}  // namespace vigil
