#include "canonical.h"

#include <cstdio>

#include "vigil/incidents/sha256.h"

namespace vigil::incidents::detail {

const char* const kRecordColumns =
    "id, time, operator, camera, roi_x, roi_y, roi_w, roi_h, verdict, shape, confidence, "
    "distances, reason, notes, tags, review, hold, clusters, vps";
const char* const kAuditColumns = "seq, time, actor, action, incident_id, detail, prev_sha256";

std::string canonicalValue(sqlite3_stmt* stmt, int column) {
  switch (sqlite3_column_type(stmt, column)) {
    case SQLITE_INTEGER:
      return "i" + std::to_string(sqlite3_column_int64(stmt, column));
    case SQLITE_FLOAT: {
      char buffer[40];
      std::snprintf(buffer, sizeof buffer, "r%.17g", sqlite3_column_double(stmt, column));
      return buffer;
    }
    case SQLITE_NULL:
      return "n";
    case SQLITE_BLOB: {
      const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt, column));
      const int n = sqlite3_column_bytes(stmt, column);
      return "b" + std::to_string(n) + ":" + std::string(p ? p : "", static_cast<size_t>(n));
    }
    default: {
      const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt, column));
      const int n = sqlite3_column_bytes(stmt, column);
      return "t" + std::to_string(n) + ":" + std::string(p ? p : "", static_cast<size_t>(n));
    }
  }
}

std::vector<std::pair<std::string, std::string>> canonicalRow(sqlite3_stmt* stmt) {
  std::vector<std::pair<std::string, std::string>> row;
  const int n = sqlite3_column_count(stmt);
  for (int c = 0; c < n; ++c) row.emplace_back(sqlite3_column_name(stmt, c), canonicalValue(stmt, c));
  return row;
}

std::string rowSha256(sqlite3_stmt* stmt) {
  std::string text;
  for (const auto& [name, value] : canonicalRow(stmt)) text += name + "=" + value + "\n";
  return sha256Hex(text);
}

}  // namespace vigil::incidents::detail
