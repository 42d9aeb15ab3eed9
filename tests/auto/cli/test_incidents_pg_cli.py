#!/usr/bin/env python3
"""vigil-cli incidents on PostgreSQL (issue 15), against a real server of this test
(tests/pg/pg_test_server.sh, stopped at the end even when a test fails):

- roles enforced by the server: the workstation's database role inserts and reads, and plain
  psql with its credentials is refused DELETE on incidents and UPDATE on audit; review needs
  the supervisor's database role, whatever the Vigil user;
- incidents migrate SQLite -> PostgreSQL -> SQLite: verified, idempotent, resumed after a
  SIGKILL; incidents verify on a URI;
- an outage: a workstation logs 50 incidents while its server is down (killed once), then
  forwards all of them in order once the server is back; the chain verifies;
- bad input as one line and exit 2: a wrong password, a server that is down, a malformed
  URI, a database of a newer schema, a database that is not Vigil's.
Standard library only."""
import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest

CLI = sys.argv.pop(1)
HERE = os.path.dirname(os.path.abspath(__file__))
SERVER = os.path.join(HERE, "..", "..", "pg", "pg_test_server.sh")
ADMIN_PW = "admin password 1"
SUP_PW = "super password 1"
OP_PW = "operator pass 1"
STATE = {}


def run(*args, password=None, timeout=300, stdin=""):
    env = dict(os.environ)
    env.pop("VIGIL_PASSWORD", None)
    if password is not None:
        env["VIGIL_PASSWORD"] = password
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=timeout, env=env, input=stdin)
    return p.returncode, p.stdout, p.stderr


def uri(db, user="vigiltest", password=None):
    return "postgresql://%s:%s@127.0.0.1:%d/%s" % (user, password or STATE["password"], STATE["port"], db)


def psql(db, sql, user="vigiltest", password=None):
    p = subprocess.run(["psql", "-X", "-q", "-A", "-t", "-v", "ON_ERROR_STOP=1", uri(db, user, password), "-c", sql],
                       capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout.strip(), p.stderr.strip()


def setUpModule():
    STATE["tmp"] = tempfile.mkdtemp(prefix="vigil-pgcli-", dir="/tmp")
    os.chmod(STATE["tmp"], 0o755)
    STATE["dir"] = os.path.join(STATE["tmp"], "server")
    out = subprocess.run(["bash", SERVER, "start", STATE["dir"], str(os.getpid())], capture_output=True, text=True,
                         check=True).stdout
    STATE["port"] = int(out.strip())
    with open(os.path.join(STATE["dir"], "password")) as f:
        STATE["password"] = f.read().strip()


def tearDownModule():
    subprocess.run(["bash", SERVER, "stop", STATE["dir"]], capture_output=True)
    subprocess.run(["rm", "-rf", STATE["tmp"]])


class OnPostgres(unittest.TestCase):
    count = 0

    def new_db(self):
        OnPostgres.count += 1
        name = "cli_%d" % OnPostgres.count
        self.assertEqual(psql("postgres", "CREATE DATABASE " + name)[0], 0)
        return name

    def ok(self, *args, **kw):
        code, out, err = run(*args, **kw)
        self.assertEqual(code, 0, err)
        return out

    def one_line_error(self, *args, **kw):
        code, out, err = run(*args, **kw)
        self.assertEqual(code, 2, (out, err))
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertNotIn(STATE["password"], err)  # never the password
        return err

    def station(self, db):
        """A log with Vigil users root (admin), sup, op, made as the owner."""
        self.ok("incidents", "users", "add", "root", "--role", "admin", "--db", uri(db), stdin=ADMIN_PW + "\n")
        for name, role, pw in (("sup", "supervisor", SUP_PW), ("op", "operator", OP_PW)):
            self.ok("incidents", "users", "add", name, "--role", role, "--db", uri(db), "--user", "root",
                    password=ADMIN_PW, stdin=pw + "\n")

    def test_roles_are_enforced_by_the_server(self):
        db = self.new_db()
        self.station(db)
        self.assertEqual(psql(db, "CREATE ROLE ws1 LOGIN PASSWORD 'ws1 secret' IN ROLE vigil_workstation; "
                                  "CREATE ROLE boss LOGIN PASSWORD 'boss secret' IN ROLE vigil_supervisor")[0], 0)
        ws = uri(db, "ws1", "ws1 secret")
        boss = uri(db, "boss", "boss secret")
        # The workstation logs and reads, and appends notes.
        out = self.ok("incidents", "demo", "--db", ws, "--user", "op", "--count", "3", "--width", "64",
                      "--height", "48", password=OP_PW)
        self.assertEqual(len(out.splitlines()), 3)
        self.ok("incidents", "note", "1", "--text", "seen twice", "--db", ws, "--user", "op", password=OP_PW)
        self.assertIn("3 incident(s)", self.ok("incidents", "list", "--db", ws, "--user", "op", password=OP_PW))
        # A supervisor at the workstation's connection: the server says no.
        err = self.one_line_error("incidents", "review", "1", "--state", "reviewed", "--db", ws, "--user", "sup",
                                  password=SUP_PW)
        self.assertIn("database server refused", err)
        self.ok("incidents", "review", "1", "--state", "reviewed", "--db", boss, "--user", "sup", password=SUP_PW)
        # Plain psql with the workstation's credentials.
        for sql in ("DELETE FROM incidents WHERE id = 2", "UPDATE audit SET detail = 'nothing' WHERE seq = 1",
                    "UPDATE incidents SET verdict = 'x' WHERE id = 2", "DELETE FROM evidence",
                    "UPDATE users SET role = 'admin' WHERE true", "TRUNCATE audit"):
            code, _, err = psql(db, sql, "ws1", "ws1 secret")
            self.assertNotEqual(code, 0, sql)
            self.assertIn("permission denied", err, sql)
        # Not even the supervisor's role may touch the audit trail, nor the owner (trigger).
        code, _, err = psql(db, "UPDATE audit SET detail = 'nothing' WHERE seq = 1", "boss", "boss secret")
        self.assertIn("permission denied", err)
        code, _, err = psql(db, "DELETE FROM audit WHERE seq = 1")
        self.assertIn("append-only", err)
        self.assertEqual(psql(db, "SELECT count(*) FROM incidents")[1], "3")
        out = self.ok("incidents", "verify", uri(db), "--json")
        self.assertTrue(json.loads(out)["ok"])
        self.assertNotIn(STATE["password"], out)

    def test_migrate_both_ways_idempotent_and_resumed_after_a_kill(self):
        tmp = tempfile.TemporaryDirectory()
        src = os.path.join(tmp.name, "log.db")
        self.ok("incidents", "demo", "--db", src, "--count", "60", "--width", "96", "--height", "72")
        db = self.new_db()
        # Killed as soon as the first batch is committed, then resumed.
        p = subprocess.Popen([CLI, "incidents", "migrate", src, uri(db)], stdout=subprocess.PIPE, text=True)
        first = p.stdout.readline()
        p.send_signal(signal.SIGKILL)
        p.wait()
        p.stdout.close()
        self.assertIn("copied", first)
        partial = int(psql(db, "SELECT count(*) FROM incidents")[1])
        self.assertGreater(partial, 0)
        self.assertLess(partial, 60)
        r = json.loads(self.ok("incidents", "migrate", src, uri(db), "--json"))
        self.assertEqual((r["incidents"], r["already_there"] + r["copied"]), (60, 60))
        self.assertGreater(r["already_there"], 0)
        again = json.loads(self.ok("incidents", "migrate", src, uri(db), "--json"))
        self.assertEqual((again["copied"], again["audit_rows_copied"], again["already_there"]), (0, 0, 60))
        self.assertTrue(json.loads(self.ok("incidents", "verify", uri(db), "--json"))["ok"])
        # New incidents on the server continue the ids; back to a file, the same chain.
        self.ok("incidents", "demo", "--db", uri(db), "--count", "1", "--width", "64", "--height", "48")
        back = os.path.join(tmp.name, "back.db")
        r = json.loads(self.ok("incidents", "migrate", uri(db), back, "--json"))
        self.assertEqual(r["incidents"], 61)
        self.assertTrue(json.loads(self.ok("incidents", "verify", back, "--json"))["ok"])
        with sqlite3.connect(back) as b:
            self.assertEqual(b.execute("SELECT max(id) FROM incidents").fetchone()[0], 61)
        # Another log as the target is refused, nothing copied.
        other = os.path.join(tmp.name, "other.db")
        self.ok("incidents", "demo", "--db", other, "--count", "1", "--width", "64", "--height", "48")
        err = self.one_line_error("incidents", "migrate", src, other)
        self.assertIn("another incident log", err)
        tmp.cleanup()

    def test_outage_spools_and_forwards_in_order(self):
        tmp = tempfile.TemporaryDirectory(dir="/tmp")
        os.chmod(tmp.name, 0o755)
        sdir = os.path.join(tmp.name, "server")
        port = int(subprocess.run(["bash", SERVER, "start", sdir, str(os.getpid())], capture_output=True, text=True,
                                  check=True).stdout)
        with open(os.path.join(sdir, "password")) as f:
            pw = f.read().strip()
        log = "postgresql://vigiltest:%s@127.0.0.1:%d/postgres" % (pw, port)
        spool = os.path.join(tmp.name, "spool.db")
        try:
            self.ok("incidents", "users", "add", "root", "--role", "admin", "--db", log, stdin=ADMIN_PW + "\n")
            self.ok("incidents", "users", "add", "op", "--role", "operator", "--db", log, "--user", "root",
                    password=ADMIN_PW, stdin=OP_PW + "\n")
            demo = ["incidents", "demo", "--db", log, "--spool", spool, "--user", "op", "--width", "64", "--height", "48"]
            out = self.ok(*demo, "--count", "1", password=OP_PW)  # online: the spool learns the users
            self.assertIn("committed", out)
            subprocess.run(["bash", SERVER, "crash", sdir], check=True)
            code, out, err = run(*demo, "--count", "30", password=OP_PW)
            self.assertEqual(code, 0, err)
            self.assertIn("offline", err)
            spooled = [json.loads(l)["spooled"] for l in out.splitlines()]
            # Killed while offline, after 20 more.
            env = dict(os.environ, VIGIL_PASSWORD=OP_PW)
            p = subprocess.Popen([CLI, *demo, "--count", "1000"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                 text=True, env=env)
            for _ in range(20):
                spooled.append(json.loads(p.stdout.readline())["spooled"])
            p.kill()
            p.wait()
            p.stdout.close()
            self.assertEqual(len(spooled), 50)
            with sqlite3.connect(spool) as db:
                times = [r[0] for r in db.execute("SELECT time FROM incidents ORDER BY id")]
            self.assertGreaterEqual(len(times), 50)  # the killed run may have committed one unreported
            subprocess.run(["bash", SERVER, "restart", sdir], check=True)
            code, out, err = run(*demo, "--count", "1", password=OP_PW)
            self.assertEqual(code, 0, err)
            lines = [json.loads(l) for l in out.splitlines()]
            forwarded = [l for l in lines if "forwarded" in l]
            self.assertEqual([l["spool_id"] for l in forwarded][:50], spooled)  # in order
            server_ids = [l["forwarded"] for l in forwarded]
            self.assertEqual(server_ids, sorted(server_ids))
            self.assertIn("committed", lines[-1])
            # Original times kept, in order; the audit names the station; the chain verifies.
            rows = subprocess.run(["psql", "-X", "-A", "-t", log, "-c",
                                   "SELECT time FROM incidents WHERE id >= %d ORDER BY id" % server_ids[0]],
                                  capture_output=True, text=True, check=True).stdout.split()
            self.assertEqual(rows[:len(times)], times)
            n = subprocess.run(["psql", "-X", "-A", "-t", log, "-c",
                                "SELECT count(*) FROM audit WHERE convert_from(detail, 'UTF8') LIKE 'forwarded from %'"],
                               capture_output=True, text=True, check=True).stdout.strip()
            self.assertEqual(int(n), len(times))
            self.assertTrue(json.loads(self.ok("incidents", "verify", log, "--json"))["ok"])
            self.assertTrue(json.loads(self.ok("incidents", "verify", spool, "--json"))["ok"])
            with sqlite3.connect(spool) as db:
                self.assertEqual(db.execute("SELECT count(*) FROM incidents").fetchone()[0], 0)
        finally:
            subprocess.run(["bash", SERVER, "stop", sdir], capture_output=True)
            tmp.cleanup()

    def test_bad_input_is_one_line(self):
        db = self.new_db()
        self.station(db)
        err = self.one_line_error("incidents", "list", "--db", uri(db, password="wrong"), "--user", "op",
                                  password=OP_PW)
        self.assertIn("refused the login", err)
        err = self.one_line_error("incidents", "list", "--db", "postgresql://vigiltest@127.0.0.1:1/x", "--user", "op",
                                  password=OP_PW)
        self.assertIn("cannot be reached", err)
        err = self.one_line_error("incidents", "list", "--db", "postgresql://a:b@[::1", "--user", "op", password=OP_PW)
        self.assertIn("not a valid PostgreSQL connection URI", err)
        newer = self.new_db()
        self.station(newer)
        psql(newer, "INSERT INTO schema_version VALUES (99, 'future')")
        err = self.one_line_error("incidents", "list", "--db", uri(newer), "--user", "op", password=OP_PW)
        self.assertIn("newer", err)
        foreign = self.new_db()
        psql(foreign, "CREATE TABLE orders (id integer)")
        err = self.one_line_error("incidents", "list", "--db", uri(foreign), "--user", "op", password=OP_PW)
        self.assertIn("not a Vigil incident log", err)
        self.assertEqual(psql(foreign, "SELECT count(*) FROM pg_tables WHERE schemaname = 'public'")[1], "1")
        err = self.one_line_error("incidents", "export", "1", "--out", "/tmp/x.sqlite", "--db", uri(db),
                                  "--user", "sup", password=SUP_PW)
        self.assertIn("--station-key", err)


if __name__ == "__main__":
    unittest.main(verbosity=2)
