// The station key's rotation: a supervisor's action, audited in the same transaction.
#include "db.h"
#include "store_internal.h"
#include "vigil/incidents/incident_store.h"
#include "vigil/incidents/station_key.h"

namespace vigil::incidents {

KeyRotation IncidentStore::rotateStationKey(const Actor& actor, const std::string& keyPath) {
  requireRole(actor, Role::Supervisor, "rotate the station key");
  KeyRotation result;
  result.retiredUtc = now();
  // The audit row first, committed only once the new key is in place: a rotation that fails
  // leaves no trace, and one that succeeds always has its row.
  detail::Tx t(*db_);
  RetiredStationKey retired;
  const StationKey fresh = StationKey::rotate(keyPath, actor.name(), result.retiredUtc, &retired);
  result.retiredFingerprint = retired.fingerprint;
  result.newFingerprint = fresh.fingerprint();
  appendAudit(actor.name(), "station key rotated", std::nullopt,
              "retired " + result.retiredFingerprint + "; new " + result.newFingerprint + " (" + keyPath + ")");
  t.commit();
  return result;
}

}  // namespace vigil::incidents
