#pragma once
// Private: the incident database's schema, its versioned migrations and its verification.

#include <sqlite3.h>

#include <string>

#include "vigil/incidents/incident_store.h"

namespace vigil::incidents::detail {

// Tables shared by the incident database and evidence files (incidents, evidence, audit and
// the audit triggers), at the current schema version.
extern const char* const kEvidenceTablesSql;

// Sets the pragmas (WAL, synchronous=FULL, foreign keys, secure delete) and migrates up to
// targetVersion. Throws SchemaError for a file that is not a Vigil database or from a newer
// schema.
void openSchema(sqlite3* db, const std::string& path, bool created, int targetVersion,
                const std::string& now);
int schemaVersion(sqlite3* db);

// First line of PRAGMA integrity_check ("ok" when sound).
std::string integrityCheck(sqlite3* db);

class Db;
// kRecordColumns, plus the analysis column when the incidents table has it.
std::string recordColumns(Db& db);

// Record hashes, blob hashes, the audit chain and the hashes the audit rows recorded.
VerifyReport verifyDatabase(Db& db);

}  // namespace vigil::incidents::detail
