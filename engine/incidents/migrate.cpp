#include "vigil/incidents/migrate.h"

#include <sys/stat.h>

#include <algorithm>
#include <map>

#include "db.h"
#include "schema.h"
#include "store_internal.h"
#include "vigil/incidents/incident_store.h"

namespace vigil::incidents {

namespace {

using detail::Db;
using detail::Params;
using detail::Row;
using detail::Tx;
using detail::Value;

constexpr int kBatch = 25;  // incidents per transaction (a few MB of evidence)

std::string marks(size_t n) {
  std::string m;
  for (size_t k = 0; k < n; ++k) m += k ? ", ?" : "?";
  return m;
}

std::string columnsOf(const Row& r) {
  std::string c;
  for (size_t k = 0; k < r.size(); ++k) c += (k ? ", " : "") + r.name(k);
  return c;
}

}  // namespace

namespace detail {

void copyUsers(Db& from, Db& to) {
  Tx t(to);
  for (const Row& u : from.all("SELECT name, role, password_hash, failed_attempts, locked, created, cameras FROM users")) {
    Row existing;
    if (to.one("SELECT 1 FROM users WHERE name = ?", {u[0]}, existing))
      to.run("UPDATE users SET role = ?, password_hash = ?, failed_attempts = ?, locked = ?, cameras = ? WHERE name = ?",
             {u[1], u[2], u[3], u[4], u[6], u[0]});
    else
      to.run("INSERT INTO users (" + columnsOf(u) + ") VALUES (" + marks(u.size()) + ")", u.values);
  }
  t.commit();
}

}  // namespace detail

namespace {

// Copies incident `id` (its row and its evidence in their order) into the open transaction.
void copyIncident(Db& from, Db& to, std::int64_t id, bool replace) {
  const std::string record = detail::recordColumns(from) + ", record_sha256";
  Row r;
  if (!from.one("SELECT " + record + " FROM incidents WHERE id = ?", {id}, r)) return;
  if (replace) to.run("DELETE FROM incidents WHERE id = ?", {id});  // its evidence goes with it
  to.run("INSERT INTO incidents (" + columnsOf(r) + ") VALUES (" + marks(r.size()) + ")", r.values);
  int ord = 0;
  from.query(std::string("SELECT incident_id, name, format, width, height, data, sha256 FROM evidence "
                         "WHERE incident_id = ? ORDER BY ") + (from.postgres() ? "ord" : "rowid"),
             {id}, [&](const Row& e) {
               Params p = e.values;
               p[5] = Value::blob(p[5].s);
               if (to.postgres()) p.push_back(ord++);
               to.run(std::string("INSERT INTO evidence (incident_id, name, format, width, height, data, sha256") +
                          (to.postgres() ? ", ord" : "") + ") VALUES (" + marks(p.size()) + ")",
                      p);
             });
}

}  // namespace

MigrateReport migrateLog(const std::string& from, const std::string& to,
                         const std::function<void(std::int64_t, std::int64_t)>& progress) {
  checkInput(!from.empty() && !to.empty(), "incidents migrate needs FROM and TO");
  checkInput(from != to, "FROM and TO are the same log");
  if (!detail::isPostgresUri(from)) {
    struct stat st {};
    if (::stat(from.c_str(), &st) != 0) throw InputError("no such incident database: " + from);
  }
  IncidentStore source(from);
  Db& a = detail::StoreAccess::db(source);
  const VerifyReport before = source.verify();
  if (!before.ok())
    throw SchemaError(source.displayName() + " does not verify (" + before.problems.front() + "); nothing copied");
  IncidentStore target(to);
  Db& b = detail::StoreAccess::db(target);
  // Whole-log reads stream for minutes: no statement bound while copying.
  a.setStatementTimeout(0);
  b.setStatementTimeout(0);

  MigrateReport report;
  report.from = source.displayName();
  report.to = target.displayName();
  // The target is empty or an earlier copy of this source: its audit trail is a prefix.
  std::map<std::int64_t, std::string> sourceAudit;
  a.query("SELECT seq, sha256 FROM audit ORDER BY seq", {}, [&](const Row& r) { sourceAudit[r.integer(0)] = r.text(1); });
  std::int64_t copiedSeq = 0;
  b.query("SELECT seq, sha256 FROM audit ORDER BY seq", {}, [&](const Row& r) {
    const auto s = sourceAudit.find(r.integer(0));
    if (s == sourceAudit.end() || s->second != r.text(1))
      throw SchemaError(target.displayName() + " holds another incident log (audit row " + std::to_string(r.integer(0)) +
                        " differs from " + source.displayName() + "'s); nothing copied");
    copiedSeq = r.integer(0);
  });
  report.auditRows = static_cast<std::int64_t>(sourceAudit.size());
  detail::copyUsers(a, b);
  report.users = a.scalarInt("SELECT count(*) FROM users");

  // Incidents: new ones copied, changed ones replaced, equal ones skipped; batch by batch.
  std::map<std::int64_t, std::string> have;
  b.query("SELECT id, record_sha256 FROM incidents", {}, [&](const Row& r) { have[r.integer(0)] = r.text(1); });
  std::vector<std::pair<std::int64_t, std::string>> wanted;
  a.query("SELECT id, record_sha256 FROM incidents ORDER BY id", {}, [&](const Row& r) { wanted.emplace_back(r.integer(0), r.text(1)); });
  report.incidents = static_cast<std::int64_t>(wanted.size());
  for (size_t k = 0; k < wanted.size();) {
    Tx t(b);
    for (int n = 0; n < kBatch && k < wanted.size(); ++k) {
      const auto& [id, hash] = wanted[k];
      const auto h = have.find(id);
      if (h != have.end() && h->second == hash) {
        ++report.incidentsSkipped;
        continue;
      }
      copyIncident(a, b, id, h != have.end());
      ++(h != have.end() ? report.incidentsUpdated : report.incidentsCopied);
      ++n;
    }
    t.commit();
    if (progress) progress(static_cast<std::int64_t>(k), report.incidents);
  }
  // Incidents the source purged since an earlier partial copy go from the target too.
  {
    std::map<std::int64_t, bool> inSource;
    for (const auto& w : wanted) inSource[w.first] = true;
    Tx t(b);
    for (const auto& [id, hash] : have)
      if (!inSource.count(id)) b.run("DELETE FROM incidents WHERE id = ?", {id});
    t.commit();
  }
  // The audit trail, verbatim, from where the target's stops.
  while (true) {
    const auto rows = a.all("SELECT seq, time, actor, action, incident_id, detail, prev_sha256, sha256 FROM audit "
                            "WHERE seq > ? ORDER BY seq LIMIT 1000",
                            {copiedSeq});
    if (rows.empty()) break;
    Tx t(b);
    for (const Row& r : rows)
      b.run("INSERT INTO audit (" + columnsOf(r) + ") VALUES (" + marks(r.size()) + ")", r.values);
    t.commit();
    report.auditRowsCopied += static_cast<std::int64_t>(rows.size());
    copiedSeq = rows.back().integer(0);
  }
  // Ids are never given twice: the target's counter continues after the source's highest.
  {
    // The source's counter (PostgreSQL: read without drawing from it), its audit and rows.
    const std::int64_t counter = a.postgres() ? a.scalarInt("SELECT CASE WHEN is_called THEN last_value ELSE 0 END "
                                                            "FROM incidents_id_seq")
                                              : a.nextIncidentId() - 1;
    const std::int64_t last = std::max({counter, a.scalarInt("SELECT coalesce(max(incident_id), 0) FROM audit"),
                                        a.scalarInt("SELECT coalesce(max(id), 0) FROM incidents")});
    if (b.postgres()) {
      if (last > 0) b.all("SELECT setval('incidents_id_seq', ?)", {last});
    } else if (last > 0 && b.run("UPDATE sqlite_sequence SET seq = max(seq, ?) WHERE name = 'incidents'", {last}) == 0) {
      b.run("INSERT INTO sqlite_sequence (name, seq) VALUES ('incidents', ?)", {last});
    }
  }
  const VerifyReport after = target.verify();
  if (!after.ok()) throw SchemaError("the copy in " + target.displayName() + " does not verify: " + after.problems.front());
  const std::int64_t count = b.scalarInt("SELECT count(*) FROM incidents");
  if (count != report.incidents || after.auditRows != report.auditRows)
    throw SchemaError("the copy in " + target.displayName() + " holds " + std::to_string(count) + " incidents and " +
                      std::to_string(after.auditRows) + " audit rows, the source " + std::to_string(report.incidents) +
                      " and " + std::to_string(report.auditRows));
  report.auditHead = sourceAudit.empty() ? std::string() : sourceAudit.rbegin()->second;
  return report;
}

}  // namespace vigil::incidents
