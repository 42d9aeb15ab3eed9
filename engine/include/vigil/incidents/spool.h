#pragma once
// A workstation's offline spool (issue 15): when the control room's server cannot be reached,
// the workstation keeps logging into a local SQLite incident log (the same store, its own hash
// chain), and forwards it to the server in order once the server is back (also at the next
// start, after a workstation was killed while offline).
//
// - Offline logins check the users the spool copied from the server at the last online start
//   (refreshSpoolUsers): the same names, roles, password hashes and lock-outs.
// - forwardSpool commits every spooled incident on the server in spool order with its original
//   time, operator, fields and evidence (IncidentStore::forward: chained on the server, with
//   the audit row "forwarded from <station>"), then deletes it from the spool. A forward
//   killed half-way is resumed: an incident already on the server (same origin) is not
//   written twice.

#include <cstdint>
#include <functional>
#include <string>

#include "vigil/incidents/incident_store.h"

namespace vigil::incidents {

// The server's users into the spool (added or updated), so that operators can log in offline.
void refreshSpoolUsers(IncidentStore& server, IncidentStore& spool);

struct ForwardResult {
  std::int64_t forwarded = 0;  // committed on the server by this call
  std::int64_t already = 0;    // found there from an earlier, interrupted forward
  std::int64_t left = 0;       // still in the spool (0 when everything went)
};

// Forwards every incident of `spool` to `server` as `actor` (a user of the server) in order.
// onForwarded(spoolId, serverId) after each commit on the server. Stops at the first error
// (e.g. the server went away again): what was forwarded stays forwarded, the rest stays spooled.
ForwardResult forwardSpool(IncidentStore& spool, IncidentStore& server, const Actor& actor,
                           const std::function<void(std::int64_t, std::int64_t)>& onForwarded = {});

// Spooled incidents not yet forwarded.
std::int64_t spooledCount(IncidentStore& spool);

}  // namespace vigil::incidents
