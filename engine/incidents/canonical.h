#pragma once
// Private: the canonical content that the incident record and audit hashes cover. Each
// value is written with its SQLite type and length ("t5:hello", "i42", "r0.5", "n"), fields
// in a fixed order, so no two different rows share a canonical form.

#include <sqlite3.h>

#include <string>
#include <utility>
#include <vector>

namespace vigil::incidents::detail {

struct Value;
struct Row;

// Columns of the incidents table covered by the record hash, in order.
extern const char* const kRecordColumns;  // "id, time, operator, ..."
// A column added after the first release (schema 3): hashed after the others, and only when
// it holds something, so that records and evidence files written before it keep their hashes.
extern const char* const kAnalysisColumn;  // "analysis"

// kRecordColumns, plus kAnalysisColumn when table `schema.incidents` has it (evidence files
// exported before schema 3 do not).
std::string recordColumns(sqlite3* db, const std::string& schema = "main");
// Columns of the audit table covered by the row hash (everything but sha256), in order.
extern const char* const kAuditColumns;

// One value as canonical text (type, length, bytes).
std::string canonicalValue(sqlite3_stmt* stmt, int column);

// Name and canonical value of every column of the current row.
std::vector<std::pair<std::string, std::string>> canonicalRow(sqlite3_stmt* stmt);

// SHA-256 hex over "name=value\n" for every column of the current row.
std::string rowSha256(sqlite3_stmt* stmt);

// The same over the backend-neutral rows (db.h): identical text for identical values.
std::string canonicalValue(const Value& value);
std::vector<std::pair<std::string, std::string>> canonicalRow(const Row& row);
// SHA-256 over "name=value\n" of every column (but the last one, e.g. the stored hash).
std::string rowSha256(const Row& row, bool exceptLast = false);

}  // namespace vigil::incidents::detail
