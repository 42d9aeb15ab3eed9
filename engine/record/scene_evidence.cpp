#include "vigil/record/scene_evidence.h"

#include <nlohmann/json.hpp>

#include <exception>

#include "vigil/vp/vp_detector.h"

namespace vigil {

std::string vanishingPointsJson(const std::vector<VanishingPoint>& vps) {
  nlohmann::json out = nlohmann::json::array();
  for (const VanishingPoint& vp : vps)
    out.push_back({{"x", vp.x}, {"y", vp.y}, {"w", vp.w}, {"label", toString(vp.label)}, {"vote", vp.vote}});
  return out.dump();
}

std::string clustersJson(const segment::FcmResult& clusters) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < clusters.centres.size(); ++i) {
    const cv::Vec3d& c = clusters.centres[i];
    out.push_back({{"b", c[0]}, {"g", c[1]}, {"r", c[2]},
                   {"share", i < clusters.share.size() ? clusters.share[i] : 0.0}});
  }
  return out.dump();
}

SceneEvidence studyScene(const cv::Mat& frame, const SceneEvidenceOptions& options, Progress& progress) {
  SceneEvidence e;
  auto note = [&e](const std::string& what) { e.problems += (e.problems.empty() ? "" : "; ") + what; };
  progress.checkCancelled();
  progress.report(0.0, "vanishing points");
  try {
    e.vpsJson = vanishingPointsJson(detectVanishingPoints(frame).vps);
  } catch (const std::exception& ex) {
    note(std::string("vanishing points: ") + ex.what());
  }
  progress.checkCancelled();
  progress.report(0.5, "colour clusters");
  try {
    segment::FcmOptions fcm;
    fcm.clusters = options.clusters;
    e.clustersJson = clustersJson(segment::fuzzyCMeans(frame, fcm, progress));
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& ex) {
    note(std::string("colour clusters: ") + ex.what());
  }
  progress.report(1.0, "scene studied");
  return e;
}

}  // namespace vigil
