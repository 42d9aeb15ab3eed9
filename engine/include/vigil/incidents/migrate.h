#pragma once
// Copying a whole incident log between backends (issue 15): SQLite file <-> PostgreSQL, or
// file to file, server to server. The copy keeps every id, time, record, blob and audit row
// byte for byte (their hashes stay valid), so the target verifies as the source did.
//
// - The source must verify first (every record, blob and the audit chain); a source with a
//   problem is refused, nothing is copied.
// - Idempotent and resumable: the target is either empty or an earlier, partial copy of this
//   source (its audit trail a prefix of the source's); incidents already there with the same
//   record hash are skipped, changed ones (a note or review since) are brought up to date,
//   the audit trail continues where it stopped. Each batch is one transaction, so a copy
//   killed at any point loses nothing and the next run finishes it.
// - Any other target (another log, other users' history) is refused (SchemaError).
// - At the end the target is verified and must hold the same incidents and the same audit
//   head as the source.

#include <cstdint>
#include <functional>
#include <string>

namespace vigil::incidents {

struct MigrateReport {
  std::string from, to;                // as displayed (a URI without its password)
  std::int64_t incidents = 0;          // in the source
  std::int64_t incidentsCopied = 0;    // new in the target
  std::int64_t incidentsUpdated = 0;   // changed since an earlier partial copy
  std::int64_t incidentsSkipped = 0;   // already there, unchanged
  std::int64_t auditRows = 0, auditRowsCopied = 0;
  std::int64_t users = 0;
  std::string auditHead;  // sha256 of the last audit row, the same in both
};

// Throws SchemaError (not a Vigil log, another log in the target, the source or the copy
// does not verify), InputError for a missing source file, and the stores' own errors.
// progress (optional) is called after every committed batch with the incidents done so far.
MigrateReport migrateLog(const std::string& from, const std::string& to,
                         const std::function<void(std::int64_t done, std::int64_t total)>& progress = {});

}  // namespace vigil::incidents
