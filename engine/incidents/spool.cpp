#include "vigil/incidents/spool.h"

#include "db.h"
#include "store_internal.h"

namespace vigil::incidents {

using detail::Row;

void refreshSpoolUsers(IncidentStore& server, IncidentStore& spool) {
  checkInput(!spool.isPostgres(), "the spool is a local SQLite file, not " + spool.displayName());
  detail::copyUsers(detail::StoreAccess::db(server), detail::StoreAccess::db(spool));
}

std::int64_t spooledCount(IncidentStore& spool) {
  return detail::StoreAccess::db(spool).scalarInt("SELECT count(*) FROM incidents");
}

ForwardResult forwardSpool(IncidentStore& spool, IncidentStore& server, const Actor& actor,
                           const std::function<void(std::int64_t, std::int64_t)>& onForwarded) {
  detail::Db& local = detail::StoreAccess::db(spool);
  ForwardResult result;
  std::vector<std::int64_t> ids;
  local.query("SELECT id FROM incidents ORDER BY id", {}, [&ids](const Row& r) { ids.push_back(r.integer(0)); });
  const std::string station = spool.workstationName();
  for (const std::int64_t id : ids) {
    // Read below the roles: the spool's incidents are this workstation's own.
    Row r;
    if (!local.one("SELECT id, time, operator, camera, verdict, confidence, review, hold, roi_x, roi_y, roi_w, roi_h, "
                   "shape, distances, reason, notes, tags, clusters, vps, record_sha256, analysis FROM incidents "
                   "WHERE id = ?",
                   {id}, r))
      continue;
    Incident inc;
    inc.summary.id = id;
    inc.summary.time = r.text(1);
    inc.summary.operatorName = r.text(2);
    inc.summary.camera = r.text(3);
    inc.summary.verdict = r.text(4);
    inc.summary.confidence = r.real(5);
    detail::readIncidentRecord(r, inc);
    local.query("SELECT name, format, width, height, sha256, data FROM evidence WHERE incident_id = ? ORDER BY rowid",
                {id}, [&inc](const Row& e) { inc.evidence.push_back(detail::readEvidenceRow(e, true)); });
    // The spool's incident, named by its id and record hash: unique, and the same on a retry.
    const std::string origin = "spool incident " + std::to_string(id) + " recorded " + inc.summary.time + " by " +
                               inc.summary.operatorName + ", spool record " + inc.recordSha256;
    const std::int64_t before = detail::StoreAccess::db(server).scalarInt(
        "SELECT count(*) FROM audit WHERE action = ? AND detail = ?", {"forwarded", "forwarded from " + station + ": " + origin});
    const std::int64_t serverId = server.forward(actor, inc, station, origin);
    ++(before ? result.already : result.forwarded);
    // Gone from the spool once the server holds it (its audit rows stay in the spool's chain).
    detail::Tx t(local);
    local.run("DELETE FROM incidents WHERE id = ?", {id});
    t.commit();
    if (onForwarded) onForwarded(id, serverId);
  }
  result.left = spooledCount(spool);
  return result;
}

}  // namespace vigil::incidents
