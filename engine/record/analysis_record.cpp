#include "vigil/record/analysis_record.h"

#include <nlohmann/json.hpp>

#include "vigil/core/error.h"

namespace vigil {

namespace {

nlohmann::json distancesObject(const ShapeFit& fit) {
  nlohmann::json d = nlohmann::json::object();
  for (const auto& [kind, distance] : fit.distances) d[toString(kind)] = distance;
  return d;
}

}  // namespace

std::string distancesJson(const ShapeFit& fit) { return distancesObject(fit).dump(); }

VerdictAccount verdictAccountOf(const RegionAnalysis& a) {
  VerdictAccount v;
  v.label = a.verdict.label;
  v.confidence = a.verdict.confidence;
  v.reasonCode = a.verdict.reasonCode;
  v.reason = a.verdict.reason;
  v.shape = a.fit.best;
  v.validFraction = a.fit.validFraction;
  v.axisDeg = a.item.axisAngleDeg;
  const auto best = a.fit.distances.find(a.fit.best);
  v.bestDistance = best == a.fit.distances.end() ? 0.0 : best->second;
  v.curvature = a.fit.curvature;
  v.coveredFraction = a.fit.coveredFraction();
  v.tiltDeg = a.fit.tiltDeg;
  const auto untilted = a.fit.untiltedDistances.find(ShapeKind::Cuboid);
  v.untiltedCuboidDistance = untilted == a.fit.untiltedDistances.end() ? 0.0 : untilted->second;
  if (a.object) {
    v.objectClass = a.object->objectClass;
    v.objectConfidence = a.object->confidence;
  }
  v.geometry = a.geometry;
  if (a.depth.used) v.depthDistanceM = a.depth.distanceM;
  v.depthFallback = a.depth.fallback;
  return v;
}

namespace {

ShapeKind shapeFromString(const std::string& text) {
  for (ShapeKind k : {ShapeKind::HalfCylinder, ShapeKind::Prism, ShapeKind::Cuboid})
    if (text == toString(k)) return k;
  throw InputError("unknown shape \"" + text + "\" (half-cylinder, prism or cuboid)");
}

}  // namespace

VerdictAccount parseAnalysisJson(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("the analysis is not JSON: ") + e.what());
  }
  checkInput(j.is_object(), "the analysis is not a JSON object");
  try {
    VerdictAccount v;
    v.label = verdictLabelFromString(j.at("label").get<std::string>());
    v.confidence = j.at("confidence").get<double>();
    v.reasonCode = verdictReasonFromString(j.at("reason_code").get<std::string>());
    v.reason = j.value("reason", std::string());
    v.shape = shapeFromString(j.at("shape").get<std::string>());
    const nlohmann::json& n = j.at("numbers");
    v.validFraction = n.at("valid_fraction").get<double>();
    v.axisDeg = n.at("axis_deg").get<double>();
    v.bestDistance = n.at("best_distance").get<double>();
    v.curvature = n.at("curvature").get<double>();
    v.coveredFraction = n.value("covered_fraction", v.validFraction);
    v.tiltDeg = n.value("tilt_deg", 0.0);
    v.untiltedCuboidDistance = n.value("untilted_cuboid_distance", 0.0);
    if (j.contains("object")) {
      v.objectClass = objectClassFromString(j["object"].at("class").get<std::string>());
      v.objectConfidence = j["object"].at("confidence").get<double>();
    }
    if (j.contains("geometry")) v.geometry = geometrySourceFromString(j.at("geometry").get<std::string>());
    if (j.contains("depth")) v.depthDistanceM = j["depth"].at("distance_m").get<double>();
    if (j.contains("depth_fallback"))
      v.depthFallback = depthFallbackFromString(j["depth_fallback"].at("code").get<std::string>());
    return v;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("the analysis lacks a field or has one of the wrong type: ") + e.what());
  } catch (const InputError& e) {
    throw InputError(std::string("the analysis names ") + e.what());
  }
}

std::string analysisJson(const RegionAnalysis& a) {
  const ShapeFit& fit = a.fit;
  const VerdictAccount account = verdictAccountOf(a);
  nlohmann::json out = {
      {"label", toString(a.verdict.label)},
      {"confidence", a.verdict.confidence},
      {"reason_code", toString(a.verdict.reasonCode)},
      {"reason", a.verdict.reason},
      {"shape", toString(fit.best)},
      {"numbers",
       {{"valid_fraction", fit.validFraction},
        {"covered_fraction", account.coveredFraction},
        {"axis_deg", a.item.axisAngleDeg},
        {"best_distance", account.bestDistance},
        {"curvature", fit.curvature},
        {"margin", fit.margin},
        {"samples", fit.samples},
        {"tilt_deg", account.tiltDeg},
        {"untilted_cuboid_distance", account.untiltedCuboidDistance}}},
      {"distances", distancesObject(fit)},
      {"metres_per_pixel", a.metresPerPixel},
      {"geometry", toString(a.geometry)}};
  if (a.object) {
    const Functionality& f = *a.object->functionality;
    out["object"] = {{"class", toString(a.object->objectClass)},
                     {"confidence", a.object->confidence},
                     {"function", f.function},
                     {"normal_behaviour", f.normal},
                     {"abnormal_behaviour", f.abnormal},
                     {"functionality_source", f.source}};
  }
  if (a.depth.used)
    out["depth"] = {{"distance_m", a.depth.distanceM},
                    {"readings", a.depth.readings},
                    {"over", a.depth.overItem ? "item" : "region"}};
  if (a.depth.fallback != DepthFallback::None)
    out["depth_fallback"] = {{"code", toString(a.depth.fallback)}, {"detail", a.depth.problem}};
  return out.dump();
}

incidents::NewIncident incidentFromAnalysis(const RegionAnalysis& a, const LightCapture& capture,
                                            const IncidentContext& context) {
  incidents::NewIncident n;
  n.camera = context.camera;
  n.roi = a.region;
  if (!capture.ambient.empty()) n.images.push_back({"ambient", capture.ambient});
  for (std::size_t k = 0; k < capture.lit.size(); ++k)
    n.images.push_back({"light" + std::to_string(k + 1), capture.lit[k]});
  const NormalMap map = a.regionNormals();
  if (!map.nx.empty()) n.images.push_back({"nx", map.nx});
  if (!map.ny.empty()) n.images.push_back({"ny", map.ny});
  if (!map.nz.empty()) n.images.push_back({"nz", map.nz});
  if (!map.albedo.empty()) n.images.push_back({"albedo", map.albedo});
  if (!map.mask.empty()) n.images.push_back({"mask", map.mask});
  n.verdict = toString(a.verdict.label);
  n.shape = toString(a.fit.best);
  n.confidence = a.verdict.confidence;
  n.distancesJson = distancesJson(a.fit);
  n.reason = a.verdict.reason;
  n.notes = context.notes;
  n.tags = context.tags;
  n.vpsJson = context.scene.vpsJson;
  n.clustersJson = context.scene.clustersJson;
  n.analysisJson = analysisJson(a);
  return n;
}

}  // namespace vigil
