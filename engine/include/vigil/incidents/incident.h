#pragma once
// One incident of the log (SPEC "Incident log"): who, when, which camera, the ROI, the
// evidence images, the verdict and the review state. JSON fields are kept as text so the
// engine's public API does not depend on a JSON library.

#include <opencv2/core.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vigil::incidents {

enum class Role { Operator, Technician, Supervisor, Admin };
enum class ReviewState { New, Reviewed, Escalated };

const char* toString(Role role);
const char* toString(ReviewState state);
// Throw InputError naming the known values.
Role roleFromString(const std::string& text);
ReviewState reviewStateFromString(const std::string& text);

// An evidence image to store, always lossless. Frames and masks (8/16-bit): PNG (format
// "png"). Single-channel float maps (normals, albedo): format "png-f32", the float32 bits in
// little-endian order as the four channels of an 8-bit PNG (pixel bytes b0 b1 b2 b3 stored
// as OpenCV's B, G, R, A, i.e. PNG's R = b2, G = b1, B = b0, A = b3). Other float images:
// uncompressed float32 TIFF ("tiff").
struct EvidenceImage {
  std::string name;  // "ambient", "light1", "light2", "nx", "nz", "albedo", "mask", ...
  cv::Mat image;
};

// What the caller supplies for a new incident; id, time and operator come from the store.
struct NewIncident {
  std::string camera;
  cv::Rect roi;
  std::vector<EvidenceImage> images;
  std::string verdict = "uncertain";  // knife | umbrella | uncertain (or any analysis label)
  std::string shape;                  // half-cylinder | prism | cuboid | ""
  double confidence = 0.0;            // [0, 1]
  std::string distancesJson = "{}";   // {"half-cylinder": d, ...}
  std::string reason;
  std::string notes;
  std::string tags;                   // comma-separated
  std::string clustersJson = "[]";
  std::string vpsJson = "[]";
  // The engine's account of the analysis (JSON object, see vigil/classify/analysis_record.h),
  // in English and with its reason code and numbers, so a reader can word it in their language.
  std::string analysisJson;
};

// A stored evidence blob: its encoded bytes and the SHA-256 stored beside them.
struct EvidenceBlob {
  std::string name;
  std::string format;  // "png", "png-f32" or "tiff"
  int width = 0, height = 0;
  std::string data;    // encoded bytes
  std::string sha256;
  cv::Mat decode() const;  // throws InputError when the bytes do not decode
};

// A stored incident as listed (no blobs).
struct IncidentSummary {
  std::int64_t id = 0;
  std::string time;  // UTC, ISO 8601 "2026-12-13T10:42:22.123Z"
  std::string operatorName;
  std::string camera;
  std::string verdict;
  double confidence = 0.0;
  ReviewState review = ReviewState::New;
  bool hold = false;
};

// A stored incident in full.
struct Incident {
  IncidentSummary summary;
  cv::Rect roi;
  std::string shape, distancesJson, reason, notes, tags, clustersJson, vpsJson;
  std::string analysisJson;  // "" for incidents recorded before schema 3
  std::string recordSha256;
  std::vector<EvidenceBlob> evidence;  // without data unless asked for
};

// The column a list is ordered by (ties: newest first, then highest id).
enum class SortKey { Time, Id, Operator, Camera, Verdict, Confidence, Review, Hold };

struct IncidentFilter {
  std::optional<std::string> since;   // ISO 8601 UTC, inclusive ("2026-12-01" or full)
  std::optional<std::string> until;   // exclusive
  std::optional<std::string> camera;
  std::optional<std::string> verdict;
  std::optional<ReviewState> review;
  std::optional<std::string> tag;     // one tag of the comma-separated list
  int limit = -1;                     // -1: every match
  int offset = 0;
  SortKey sortBy = SortKey::Time;
  bool ascending = false;             // default: newest (largest) first
};

struct IncidentPage {
  std::int64_t total = 0;  // matches without limit/offset
  std::vector<IncidentSummary> incidents;  // in the filter's order (default newest first)
};

struct AuditRow {
  std::int64_t seq = 0;
  std::string time, actor, action;
  std::optional<std::int64_t> incidentId;
  std::string detail;
  std::string prevSha256, sha256;
};

struct UserInfo {
  std::string name;
  Role role = Role::Operator;
  bool locked = false;
  int failedAttempts = 0;
  std::string cameras;  // comma-separated cameras the user may see; empty = all
};

}  // namespace vigil::incidents
