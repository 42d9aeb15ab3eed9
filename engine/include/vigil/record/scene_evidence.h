#pragma once
// The scene around an incident, from the analysed frame itself (not from what an overlay last
// drew): its vanishing points and its colour clusters, as the JSON the incident log stores.

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "vigil/core/progress.h"
#include "vigil/core/vanishing_point.h"
#include "vigil/segment/fuzzy_cmeans.h"

namespace vigil {

// [{"x","y","w","label","vote"}, ...] (w = 0: a direction at infinity).
std::string vanishingPointsJson(const std::vector<VanishingPoint>& vps);
// [{"b","g","r","share"}, ...], largest cluster first.
std::string clustersJson(const segment::FcmResult& clusters);

struct SceneEvidence {
  std::string vpsJson = "[]";
  std::string clustersJson = "[]";
  // Why a part is missing ("vanishing points: ..."), empty when both were found.
  std::string problems;
};

struct SceneEvidenceOptions {
  int clusters = 6;  // the thesis's best count (5-6 on 15 of 18 scenes)
};

// VPs (default detector) and FCM colour clusters of one 8-bit frame. A part that fails is
// left empty with its reason in `problems`; only Cancelled is thrown.
SceneEvidence studyScene(const cv::Mat& frame, const SceneEvidenceOptions& options = {},
                         Progress& progress = Progress::none());

}  // namespace vigil
