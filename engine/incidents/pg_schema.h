#pragma once
// Private: the incident database's schema on PostgreSQL, its versioned migrations (the same
// versions as SQLite's), the database roles and the functions the roles use.

#include <cstdint>
#include <string>

namespace vigil::incidents::detail {

class Db;

// pg_advisory_xact_lock keys: appends to the audit chain, and migrations.
constexpr std::int64_t kAuditLockKey = 0x5649474C0001;
constexpr std::int64_t kMigrationLockKey = 0x5649474C0002;

void openPgSchema(Db& db, int targetVersion, const std::string& now);
int pgSchemaVersion(Db& db);

}  // namespace vigil::incidents::detail
