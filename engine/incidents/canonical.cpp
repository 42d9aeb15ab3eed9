#include "canonical.h"

#include <algorithm>
#include <cstdio>

#include "db.h"
#include "vigil/incidents/sha256.h"

namespace vigil::incidents::detail {

const char* const kRecordColumns =
    "id, time, operator, camera, roi_x, roi_y, roi_w, roi_h, verdict, shape, confidence, "
    "distances, reason, notes, tags, review, hold, clusters, vps";
const char* const kAnalysisColumn = "analysis";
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
  for (int c = 0; c < n; ++c) {
    std::string name = sqlite3_column_name(stmt, c);
    std::string value = canonicalValue(stmt, c);
    // An empty analysis is as if the column did not exist (records from before schema 3).
    if (name == kAnalysisColumn && value == "t0:") continue;
    row.emplace_back(std::move(name), std::move(value));
  }
  return row;
}

std::string recordColumns(sqlite3* db, const std::string& schema) {
  sqlite3_stmt* q = nullptr;
  const std::string sql = "SELECT 1 FROM pragma_table_info('incidents', ?) WHERE name = ?";
  bool has = false;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &q, nullptr) == SQLITE_OK) {
    sqlite3_bind_text(q, 1, schema.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(q, 2, kAnalysisColumn, -1, SQLITE_STATIC);
    has = sqlite3_step(q) == SQLITE_ROW;
  }
  sqlite3_finalize(q);
  return std::string(kRecordColumns) + (has ? std::string(", ") + kAnalysisColumn : std::string());
}

std::string rowSha256(sqlite3_stmt* stmt) {
  std::string text;
  for (const auto& [name, value] : canonicalRow(stmt)) text += name + "=" + value + "\n";
  return sha256Hex(text);
}

std::string canonicalValue(const Value& v) {
  switch (v.kind) {
    case Value::Kind::Int:
      return "i" + std::to_string(v.i);
    case Value::Kind::Real: {
      char buffer[40];
      std::snprintf(buffer, sizeof buffer, "r%.17g", v.r);
      return buffer;
    }
    case Value::Kind::Null:
      return "n";
    case Value::Kind::Blob:
      return "b" + std::to_string(v.s.size()) + ":" + v.s;
    case Value::Kind::Text:
      break;
  }
  return "t" + std::to_string(v.s.size()) + ":" + v.s;
}

std::vector<std::pair<std::string, std::string>> canonicalRow(const Row& r) {
  std::vector<std::pair<std::string, std::string>> row;
  for (size_t c = 0; c < r.size(); ++c) {
    std::string value = canonicalValue(r[c]);
    if (r.name(c) == kAnalysisColumn && value == "t0:") continue;
    row.emplace_back(r.name(c), std::move(value));
  }
  return row;
}

std::string rowSha256(const Row& r, bool exceptLast) {
  std::string text;
  const auto row = canonicalRow(r);
  const size_t n = exceptLast && !row.empty() ? row.size() - 1 : row.size();
  for (size_t c = 0; c < n; ++c) text += row[c].first + "=" + row[c].second + "\n";
  return sha256Hex(text);
}

}  // namespace vigil::incidents::detail
