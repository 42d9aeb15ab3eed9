#pragma once
// Private: small pieces the store's files share.

#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "db.h"
#include "vigil/incidents/incident_store.h"

namespace vigil::incidents::detail {

inline std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

inline Row makeRow(std::vector<std::string> names, std::vector<Value> values) {
  Row r;
  r.names = std::make_shared<const std::vector<std::string>>(std::move(names));
  r.values = std::move(values);
  return r;
}

// An audit row's hashed columns (kAuditColumns) with their types.
inline Row auditRow(std::int64_t seq, const std::string& time, const std::string& actor, const std::string& action,
                    std::optional<std::int64_t> incidentId, const std::string& detail, const std::string& prev) {
  return makeRow({"seq", "time", "actor", "action", "incident_id", "detail", "prev_sha256"},
                 {Value(seq), Value(time), Value(actor), Value(action), Value::optionalInt(incidentId), Value(detail),
                  Value(prev)});
}

// The audit chain's last row (seq, sha256): read under the chain's lock.
inline constexpr const char* kAuditHead = "SELECT seq, sha256 FROM audit ORDER BY seq DESC LIMIT 1";
// The INSERT of the audit row that follows `head` (a row of kAuditHead; null: the chain is
// empty), its hash covering exactly what a later "SELECT <audit columns> FROM audit" returns.
Batched auditAppend(const Row* head, const std::string& time, const std::string& actor, const std::string& action,
                      std::optional<std::int64_t> incidentId, const std::string& detail);

// PostgreSQL: the same row appended by the server itself, in one statement that reads the
// chain's head and hashes the row there (sha256() over the same canonical text), for a batch
// after the chain's lock: the lock is then held for no round trip to the workstation.
Batched auditAppendInServer(const std::string& time, const std::string& actor, const std::string& action,
                            std::optional<std::int64_t> incidentId, const std::string& detail);

// An incident's record past its summary, from a row of "SELECT <summary's 8 columns>, roi_x,
// roi_y, roi_w, roi_h, shape, distances, reason, notes, tags, clusters, vps, record_sha256,
// analysis" (the store's view and the spool's forward read the same columns).
inline void readIncidentRecord(const Row& r, Incident& inc) {
  inc.roi = cv::Rect(static_cast<int>(r.integer(8)), static_cast<int>(r.integer(9)), static_cast<int>(r.integer(10)),
                     static_cast<int>(r.integer(11)));
  inc.shape = r.text(12);
  inc.distancesJson = r.text(13);
  inc.reason = r.text(14);
  inc.notes = r.text(15);
  inc.tags = r.text(16);
  inc.clustersJson = r.text(17);
  inc.vpsJson = r.text(18);
  inc.recordSha256 = r.text(19);
  inc.analysisJson = r.text(20);
}

// One row of "SELECT name, format, width, height, sha256[, data] FROM evidence".
inline EvidenceBlob readEvidenceRow(const Row& e, bool withData) {
  EvidenceBlob b;
  b.name = e.text(0);
  b.format = e.text(1);
  b.width = static_cast<int>(e.integer(2));
  b.height = static_cast<int>(e.integer(3));
  b.sha256 = e.text(4);
  if (withData) b.data = e.text(5);
  return b;
}

// The store's database below the roles, for moving rows verbatim (migrate, spool users).
struct StoreAccess {
  static Db& db(IncidentStore& store) { return *store.db_; }
};

// Users (name, role, password hash, counters, cameras) of `from` into `to`: added or updated.
void copyUsers(Db& from, Db& to);

}  // namespace vigil::incidents::detail
