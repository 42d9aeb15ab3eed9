#pragma once
// An analysis as the incident log records it (SPEC "Incident log"). The verdict is stored as
// the engine made it: its label, the English reason, the reason code and the numbers behind
// it, the fitted shape and, with a tree, the object class and its functionality; a reader
// words the reason in their own language from the code and the numbers (analysisJson's
// "reason_code" and "numbers"), never from a translated text.

#include <optional>
#include <string>

#include "vigil/classify/region_analysis.h"
#include "vigil/incidents/incident.h"
#include "vigil/record/scene_evidence.h"

namespace vigil {

// The verdict as a reader needs it to word it: label, reason code and the numbers the reason
// quotes, the fitted shape, the object class. From an analysis, or read back from the log.
struct VerdictAccount {
  VerdictLabel label = VerdictLabel::Uncertain;
  double confidence = 0.0;
  VerdictReason reasonCode = VerdictReason::TooFewValid;
  std::string reason;  // English
  ShapeKind shape = ShapeKind::Cuboid;
  double validFraction = 0.0, axisDeg = 0.0, bestDistance = 0.0, curvature = 0.0;
  double coveredFraction = 0.0;  // measured or completed (attached shadow) share of the item
  double tiltDeg = 0.0;          // the templates' tilt about the item's axis
  double untiltedCuboidDistance = 0.0;
  std::optional<ObjectClass> objectClass;
  double objectConfidence = 0.0;
  // Where the light geometry at the item came from; Given for records written before it was
  // kept.
  GeometrySource geometry = GeometrySource::Given;
  // The item's distance from depth (m, 0: not from depth), and why a depth sensor's frame
  // was not used (None: used, or no sensor).
  double depthDistanceM = 0.0;
  DepthFallback depthFallback = DepthFallback::None;
};

VerdictAccount verdictAccountOf(const RegionAnalysis& analysis);
// The account in an incident's analysisJson. Throws InputError on text that is not such a
// JSON object (a missing optional part is simply absent).
VerdictAccount parseAnalysisJson(const std::string& json);

// {"label","confidence","reason_code","reason","shape","numbers":{"valid_fraction",
// "covered_fraction","axis_deg","best_distance","curvature","margin","samples","tilt_deg",
// "untilted_cuboid_distance"},"distances":{template: d},
// "object":{"class","confidence","function","normal_behaviour","abnormal_behaviour",
// "functionality_source"} (only with a tree),"metres_per_pixel","geometry",
// "depth":{"distance_m","readings","over":"item"|"region"} (only when used),
// "depth_fallback":{"code","detail"} (only when a depth frame was set aside or missing)}.
std::string analysisJson(const RegionAnalysis& analysis);

// {"half-cylinder": d, "prism": d, "cuboid": d}.
std::string distancesJson(const ShapeFit& fit);

// What an incident records beside the analysis.
struct IncidentContext {
  std::string camera;
  SceneEvidence scene;  // VPs and clusters of the analysed frame (studyScene)
  std::string notes, tags;
};

// The store's NewIncident for an analysis of `capture`: evidence ambient, light1..N (whole
// frames) and nx, ny (3+ lights), nz, albedo, mask (the rectangle's, as the operator saw
// them), the verdict, the fitted shape, the distances and analysisJson.
incidents::NewIncident incidentFromAnalysis(const RegionAnalysis& analysis, const LightCapture& capture,
                                            const IncidentContext& context);

}  // namespace vigil
