#include "vigil/incidents/incident.h"

#include <opencv2/imgcodecs.hpp>

#include <cstring>

#include "vigil/core/error.h"

namespace vigil::incidents {

const char* toString(Role role) {
  switch (role) {
    case Role::Operator: return "operator";
    case Role::Technician: return "technician";
    case Role::Supervisor: return "supervisor";
    case Role::Admin: return "admin";
  }
  return "operator";
}

const char* toString(ReviewState state) {
  switch (state) {
    case ReviewState::New: return "new";
    case ReviewState::Reviewed: return "reviewed";
    case ReviewState::Escalated: return "escalated";
  }
  return "new";
}

Role roleFromString(const std::string& text) {
  for (Role r : {Role::Operator, Role::Technician, Role::Supervisor, Role::Admin})
    if (text == toString(r)) return r;
  throw InputError("unknown role \"" + text + "\" (known: operator, technician, supervisor, admin)");
}

ReviewState reviewStateFromString(const std::string& text) {
  for (ReviewState s : {ReviewState::New, ReviewState::Reviewed, ReviewState::Escalated})
    if (text == toString(s)) return s;
  throw InputError("unknown review state \"" + text + "\" (known: new, reviewed, escalated)");
}

cv::Mat EvidenceBlob::decode() const {
  const std::vector<uchar> bytes(data.begin(), data.end());
  cv::Mat image = bytes.empty() ? cv::Mat() : cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw InputError("evidence \"" + name + "\" does not decode as " + format);
  if (format == "png-f32") {
    if (image.type() != CV_8UC4) throw InputError("evidence \"" + name + "\" is not a 4-channel png-f32");
    cv::Mat floats(image.rows, image.cols, CV_32F);
    std::memcpy(floats.data, image.data, image.total() * 4);
    return floats;
  }
  return image;
}

}  // namespace vigil::incidents
