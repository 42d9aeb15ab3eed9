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

// The store's database below the roles, for moving rows verbatim (migrate, spool users).
struct StoreAccess {
  static Db& db(IncidentStore& store) { return *store.db_; }
};

// Users (name, role, password hash, counters, cameras) of `from` into `to`: added or updated.
void copyUsers(Db& from, Db& to);

}  // namespace vigil::incidents::detail
