#include "vigil/classify/verdict.h"

#include <algorithm>
#include <cmath>

#include "vigil/core/error.h"
#include "vigil/core/number_text.h"

namespace vigil {

const char* toString(VerdictLabel label) {
  switch (label) {
    case VerdictLabel::Knife: return "knife";
    case VerdictLabel::Umbrella: return "umbrella";
    case VerdictLabel::Uncertain: return "uncertain";
  }
  return "uncertain";
}

VerdictLabel verdictLabelFromString(const std::string& text) {
  for (VerdictLabel l : {VerdictLabel::Knife, VerdictLabel::Umbrella, VerdictLabel::Uncertain})
    if (text == toString(l)) return l;
  throw InputError("unknown verdict \"" + text + "\" (knife, umbrella or uncertain)");
}

namespace {
constexpr VerdictReason kReasons[] = {VerdictReason::TooFewValid, VerdictReason::AlongBaseline,
                                      VerdictReason::NoTemplateFits, VerdictReason::Faceted,
                                      VerdictReason::FlatOnlyTilted, VerdictReason::TooClose,
                                      VerdictReason::Decided};
}  // namespace

const char* toString(VerdictReason reason) {
  switch (reason) {
    case VerdictReason::TooFewValid: return "too-few-valid";
    case VerdictReason::AlongBaseline: return "along-baseline";
    case VerdictReason::NoTemplateFits: return "no-template-fits";
    case VerdictReason::Faceted: return "faceted";
    case VerdictReason::FlatOnlyTilted: return "flat-only-tilted";
    case VerdictReason::TooClose: return "too-close";
    case VerdictReason::Decided: return "decided";
  }
  return "too-few-valid";
}

VerdictReason verdictReasonFromString(const std::string& text) {
  for (VerdictReason r : kReasons)
    if (text == toString(r)) return r;
  throw InputError("unknown verdict reason \"" + text +
                   "\" (too-few-valid, along-baseline, no-template-fits, faceted, flat-only-tilted, too-close, decided)");
}

Verdict decide(const ItemRegion& item, const ShapeFit& fit, const VerdictOptions& options) {
  Verdict v;
  const double fromVertical = std::abs(item.axisAngleDeg);
  const double obsLimit = std::cos(options.maxAxisFromVerticalDeg * M_PI / 180.0);
  // Pixels one light leaves in attached shadow are evidence (bounds on the normal), so they
  // count with the measured ones; only cast shadows, saturation and darkness are missing.
  const double covered = fit.coveredFraction();
  if (covered < options.minValidFraction || fit.samples < 20) {
    v.reasonCode = VerdictReason::TooFewValid;
    v.reason = "only " + fixedText(100.0 * covered, 0) +
               " % of the item's pixels are valid: item in shadow, saturated or too dark";
    v.confidence = 0.0;
    return v;
  }
  if (fit.observability < obsLimit) {
    v.reasonCode = VerdictReason::AlongBaseline;
    v.reason = "item axis lies along the light baseline (" + fixedText(fromVertical, 0) +
               " degrees from vertical): curvature not observable with these two lights";
    v.confidence = 0.0;
    return v;
  }
  // Confidence: the template margin, scaled down by weak observability and missing pixels.
  const double obs = std::clamp((fit.observability - obsLimit) / (0.9 - obsLimit), 0.0, 1.0);
  const double valid = std::clamp(covered / 0.7, 0.0, 1.0);
  v.confidence = std::clamp(fit.margin * 2.0, 0.0, 1.0) * (0.5 + 0.5 * obs) * (0.5 + 0.5 * valid);
  const std::string shapeText = std::string(toString(fit.best)) + " fits best (d " +
                                fixedText(fit.distances.at(fit.best), 3) + ", curvature " +
                                fixedText(fit.curvature, 2) + ")";
  if (fit.distances.at(fit.best) > options.maxBestDistance) {
    v.reasonCode = VerdictReason::NoTemplateFits;
    v.reason = "no template fits the item (nearest: " + std::string(toString(fit.best)) + ", d " +
               fixedText(fit.distances.at(fit.best), 3) + ", curvature " + fixedText(fit.curvature, 2) +
               "): the item was not found inside the rectangle, or it is another shape";
    v.confidence = 0.0;
    return v;
  }
  // A tilt can make a profile flat (an item found at the wrong angle, curvature across the
  // baseline) but never curved: a blade must look flat without it.
  if (fit.best == ShapeKind::Cuboid && fit.tiltDeg != 0.0 &&
      fit.untiltedDistances.count(ShapeKind::Cuboid) &&
      fit.untiltedDistances.at(ShapeKind::Cuboid) > options.maxBestDistance) {
    v.reasonCode = VerdictReason::FlatOnlyTilted;
    v.reason = "the item looks flat only once tilted by " + fixedText(fit.tiltDeg, 0) +
               " degrees (cuboid d " + fixedText(fit.distances.at(fit.best), 3) + ", facing the camera " +
               fixedText(fit.untiltedDistances.at(ShapeKind::Cuboid), 3) +
               "): a tilted blade cannot be told from a curve the lights do not see";
    v.confidence = 0.0;
    return v;
  }
  if (fit.best == ShapeKind::Prism) {
    v.reasonCode = VerdictReason::Faceted;
    v.reason = shapeText + ": faceted, neither a flat blade nor a rounded canopy";
    v.confidence = 0.0;
    return v;
  }
  if (v.confidence < options.minConfidence) {
    v.reasonCode = VerdictReason::TooClose;
    v.reason = shapeText + ", but the templates are too close to tell (confidence " +
               fixedText(v.confidence, 2) + ")";
    return v;
  }
  v.label = fit.best == ShapeKind::Cuboid ? VerdictLabel::Knife : VerdictLabel::Umbrella;
  v.reasonCode = VerdictReason::Decided;
  v.reason = shapeText + (fit.best == ShapeKind::Cuboid ? ": flat like a blade" : ": rounded like a folded umbrella");
  return v;
}

}  // namespace vigil
