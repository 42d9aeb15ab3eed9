#include "pg_schema.h"

#include "db.h"
#include "vigil/incidents/incident_store.h"

namespace vigil::incidents::detail {

namespace {

struct Migration {
  int version;
  const char* sql;
};

// The same versions as on SQLite. Strings Vigil did not make itself (names, cameras, notes,
// details...) are bytea: any byte is kept verbatim and compared and sorted bytewise, as
// SQLite does. Never edit a released migration: add a new one.
const Migration kMigrations[] = {
    {1, R"SQL(
CREATE TABLE users (
  id bigserial PRIMARY KEY,
  name bytea NOT NULL UNIQUE,
  role text NOT NULL CHECK (role IN ('operator', 'technician', 'supervisor', 'admin')),
  password_hash text NOT NULL,
  failed_attempts integer NOT NULL DEFAULT 0,
  locked integer NOT NULL DEFAULT 0,
  created text NOT NULL);
CREATE TABLE incidents (
  id bigserial PRIMARY KEY,
  time text COLLATE "C" NOT NULL,
  operator bytea NOT NULL,
  camera bytea NOT NULL,
  roi_x integer NOT NULL, roi_y integer NOT NULL, roi_w integer NOT NULL, roi_h integer NOT NULL,
  verdict bytea NOT NULL,
  shape bytea NOT NULL,
  confidence double precision NOT NULL,
  distances bytea NOT NULL,
  reason bytea NOT NULL,
  notes bytea NOT NULL,
  tags bytea NOT NULL,
  review text NOT NULL DEFAULT 'new' CHECK (review IN ('new', 'reviewed', 'escalated')),
  hold integer NOT NULL DEFAULT 0,
  clusters bytea NOT NULL,
  vps bytea NOT NULL,
  record_sha256 text NOT NULL);
CREATE INDEX incidents_time ON incidents (time);
CREATE TABLE evidence (
  incident_id bigint NOT NULL REFERENCES incidents (id) ON DELETE CASCADE,
  name text NOT NULL,
  format text NOT NULL,
  width integer NOT NULL,
  height integer NOT NULL,
  data bytea NOT NULL,
  sha256 text NOT NULL,
  ord integer NOT NULL DEFAULT 0,
  PRIMARY KEY (incident_id, name));
ALTER TABLE evidence ALTER COLUMN data SET STORAGE EXTERNAL;
CREATE TABLE audit (
  seq bigint PRIMARY KEY,
  time text COLLATE "C" NOT NULL,
  actor bytea NOT NULL,
  action bytea NOT NULL,
  incident_id bigint,
  detail bytea NOT NULL,
  prev_sha256 text NOT NULL,
  sha256 text NOT NULL);
CREATE FUNCTION vigil_audit_append_only() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  RAISE EXCEPTION 'the audit trail is append-only: % is forbidden', TG_OP;
END $$;
CREATE TRIGGER audit_no_update BEFORE UPDATE OR DELETE ON audit
  FOR EACH ROW EXECUTE FUNCTION vigil_audit_append_only();
CREATE TRIGGER audit_no_truncate BEFORE TRUNCATE ON audit
  FOR EACH STATEMENT EXECUTE FUNCTION vigil_audit_append_only();
)SQL"},
    {2, R"SQL(
ALTER TABLE users ADD COLUMN cameras bytea NOT NULL DEFAULT ''::bytea;
CREATE INDEX incidents_camera_time ON incidents (camera, time);
CREATE INDEX incidents_verdict_time ON incidents (verdict, time);
CREATE INDEX incidents_review_time ON incidents (review, time);
CREATE INDEX audit_incident ON audit (incident_id);
)SQL"},
    // The analysis column; the database roles the server enforces; live review (NOTIFY).
    {3, R"SQL(
ALTER TABLE incidents ADD COLUMN analysis bytea NOT NULL DEFAULT ''::bytea;
DO $$ BEGIN
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'vigil_workstation') THEN
    CREATE ROLE vigil_workstation NOLOGIN; END IF;
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'vigil_supervisor') THEN
    CREATE ROLE vigil_supervisor NOLOGIN; END IF;
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'vigil_admin') THEN
    CREATE ROLE vigil_admin NOLOGIN; END IF;
END $$;
GRANT vigil_workstation TO vigil_supervisor;
GRANT vigil_supervisor TO vigil_admin;
REVOKE ALL ON users, incidents, evidence, audit, schema_version FROM PUBLIC;
-- Workstations: insert and read; never update or delete incidents, evidence or audit rows.
GRANT SELECT, INSERT ON incidents, evidence, audit TO vigil_workstation;
GRANT SELECT ON users, schema_version TO vigil_workstation;
GRANT USAGE ON SEQUENCE incidents_id_seq TO vigil_workstation;
-- Supervisors: review, hold and purge.
GRANT UPDATE (review, hold, record_sha256) ON incidents TO vigil_supervisor;
GRANT DELETE ON incidents, evidence TO vigil_supervisor;
-- Admins: users.
GRANT INSERT, UPDATE ON users TO vigil_admin;
GRANT USAGE ON SEQUENCE users_id_seq TO vigil_admin;
-- What a workstation may change, only through these: the failed-login count (a correct
-- login never unlocks a locked account) and appending a note.
CREATE FUNCTION vigil_login_result(p_name bytea, p_ok boolean, p_max integer)
  RETURNS TABLE (failed integer, locked integer)
  LANGUAGE sql SECURITY DEFINER SET search_path = public, pg_temp AS $$
  UPDATE users SET
    failed_attempts = CASE WHEN p_ok THEN 0 ELSE users.failed_attempts + 1 END,
    locked = CASE WHEN p_ok THEN users.locked WHEN users.failed_attempts + 1 >= p_max THEN 1 ELSE users.locked END
  WHERE name = p_name AND (NOT p_ok OR users.locked = 0)
  RETURNING users.failed_attempts, users.locked
$$;
CREATE FUNCTION vigil_append_note(p_id bigint, p_line bytea, p_record_sha256 text) RETURNS bigint
  LANGUAGE sql SECURITY DEFINER SET search_path = public, pg_temp AS $$
  WITH changed AS (
    UPDATE incidents SET
      notes = CASE WHEN notes = ''::bytea THEN p_line ELSE notes || '\x0a'::bytea || p_line END,
      record_sha256 = p_record_sha256
    WHERE id = p_id RETURNING 1)
  SELECT count(*) FROM changed
$$;
REVOKE ALL ON FUNCTION vigil_login_result(bytea, boolean, integer), vigil_append_note(bigint, bytea, text) FROM PUBLIC;
GRANT EXECUTE ON FUNCTION vigil_login_result(bytea, boolean, integer), vigil_append_note(bigint, bytea, text)
  TO vigil_workstation;
-- Live review: every committed new incident is announced.
CREATE FUNCTION vigil_notify_incident() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  PERFORM pg_notify('vigil_incidents', NEW.id::text);
  RETURN NULL;
END $$;
CREATE TRIGGER incidents_notify AFTER INSERT ON incidents
  FOR EACH ROW EXECUTE FUNCTION vigil_notify_incident();
)SQL"},
};

bool hasTable(Db& db, const char* name) {
  return db.scalarInt("SELECT count(*) FROM pg_catalog.pg_tables WHERE schemaname = current_schema() AND tablename = ?",
                      {name}) > 0;
}

}  // namespace

int pgSchemaVersion(Db& db) {
  if (!hasTable(db, "schema_version")) return 0;
  return static_cast<int>(db.scalarInt("SELECT coalesce(max(version), 0) FROM schema_version"));
}

void openPgSchema(Db& db, int targetVersion, const std::string& now) {
  const std::string where = db.where();
  const std::int64_t tables =
      db.scalarInt("SELECT count(*) FROM pg_catalog.pg_tables WHERE schemaname = current_schema()");
  if (tables > 0 && !hasTable(db, "schema_version"))
    throw SchemaError(where + " is a PostgreSQL database but not a Vigil incident log (no schema_version table)");
  const int current = pgSchemaVersion(db);
  if (current > IncidentStore::kSchemaVersion)
    throw SchemaError(where + " has schema version " + std::to_string(current) + ", newer than this Vigil understands (" +
                      std::to_string(IncidentStore::kSchemaVersion) + "); use a newer Vigil");
  if (current >= targetVersion) return;
  try {
    Tx t(db);
    // Two workstations starting at once: one migrates, the other waits and finds it done.
    db.run("SELECT pg_advisory_xact_lock(?)", {kMigrationLockKey});
    db.exec("CREATE TABLE IF NOT EXISTS schema_version (version integer PRIMARY KEY, applied text NOT NULL)");
    const int locked = pgSchemaVersion(db);
    for (const Migration& m : kMigrations) {
      if (m.version <= locked || m.version > targetVersion) continue;
      db.exec(m.sql);
      db.run("INSERT INTO schema_version (version, applied) VALUES (?, ?)", {m.version, now});
    }
    t.commit();
  } catch (const PermissionError& e) {
    throw SchemaError(where + " has schema version " + std::to_string(current) + " and needs " +
                      std::to_string(targetVersion) + ": open it once as the database's owner to migrate (" +
                      e.what() + ")");
  }
}

}  // namespace vigil::incidents::detail
