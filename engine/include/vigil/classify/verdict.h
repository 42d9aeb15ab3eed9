#pragma once
// Knife / umbrella / uncertain from the normals inside an operator's rectangle (SPEC "Shape
// recognition and the verdict"). A knife blade is flat (cuboid), a folded umbrella rounded
// (half-cylinder). Two horizontal lights only observe curvature along x, so an item whose axis
// lies near the light baseline is "uncertain", never a guess.

#include <string>

#include "vigil/shape/item_region.h"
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

enum class VerdictLabel { Knife, Umbrella, Uncertain };
const char* toString(VerdictLabel label);  // "knife", "umbrella", "uncertain"
// Throws InputError naming the known labels.
VerdictLabel verdictLabelFromString(const std::string& text);
const char* toString(VerdictReason reason);  // "too-few-valid", "along-baseline", ...
// Throws InputError naming the known reasons.
VerdictReason verdictReasonFromString(const std::string& text);

// The decision alone: the shape, distances and valid share it rests on are the fit's
// (RegionAnalysis::fit), never copied here.
struct Verdict {
  VerdictLabel label = VerdictLabel::Uncertain;
  double confidence = 0.0;  // [0, 1]
  VerdictReason reasonCode = VerdictReason::TooFewValid;
  std::string reason;       // English, from reasonCode and the fit's numbers
};

// The verdict from a fitted shape (pure decision rules).
Verdict decide(const ItemRegion& item, const ShapeFit& fit, const VerdictOptions& options = {});

}  // namespace vigil
