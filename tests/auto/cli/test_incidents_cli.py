#!/usr/bin/env python3
"""vigil-cli incidents: the demo/list contract, users and roles from the command line,
export and verify (tampering named, exit 3), bad input as one line with exit 2, and a
crash test: SIGKILL `incidents demo --count 400` at random moments, then integrity_check ok
and every incident reported committed present and verified. Standard library only.
VIGIL_CRASH_KILLS sets the number of kills (default 5)."""
import json
import os
import random
import signal
import sqlite3
import stat
import subprocess
import sys
import tempfile
import time
import unittest

CLI = sys.argv.pop(1)
ADMIN_PW = "admin password 1"
SUP_PW = "super password 1"
OP_PW = "operator pass 1"


def run(*args, password=None, stdin=None, timeout=300):
    env = dict(os.environ)
    env.pop("VIGIL_PASSWORD", None)
    if password is not None:
        env["VIGIL_PASSWORD"] = password
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=timeout, env=env,
                       input=stdin if stdin is not None else "")
    return p.returncode, p.stdout, p.stderr


def committed_ids(text):
    ids = []
    for line in text.splitlines():
        try:
            ids.append(json.loads(line)["committed"])
        except (ValueError, KeyError, TypeError):
            pass  # a line cut by the kill
    return ids


class Incidents(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.db = self.path("log.db")

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def ok(self, *args, **kw):
        code, out, err = run(*args, **kw)
        self.assertEqual(code, 0, err)
        return out

    def one_line_exit_2(self, *args, mentions=None, **kw):
        code, out, err = run(*args, **kw)
        self.assertEqual(code, 2, (out, err))
        self.assertEqual(out, "")
        lines = [l for l in err.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, lines)
        if mentions:
            self.assertIn(mentions, lines[0])
        return lines[0]

    def station(self, count=3):
        """A database with admin root, supervisor sup, operator op and `count` demo incidents."""
        self.ok("incidents", "users", "add", "root", "--role", "admin", "--db", self.db, stdin=ADMIN_PW + "\n")
        self.ok("incidents", "users", "add", "sup", "--role", "supervisor", "--db", self.db, "--user", "root",
                stdin=ADMIN_PW + "\n" + SUP_PW + "\n")
        self.ok("incidents", "users", "add", "op", "--role", "operator", "--db", self.db, "--user", "root",
                password=ADMIN_PW, stdin=OP_PW + "\n")
        out = self.ok("incidents", "demo", "--count", str(count), "--db", self.db, "--user", "op", password=OP_PW)
        self.assertEqual(committed_ids(out), list(range(1, count + 1)))

    def test_demo_and_list_contract(self):
        code, out, err = run("incidents", "demo", "--count", "3", "--db", self.db, "--seed", "5")
        self.assertEqual(code, 0, err)
        self.assertEqual(committed_ids(out), [1, 2, 3])
        self.assertEqual(stat.S_IMODE(os.stat(self.db).st_mode), 0o600)
        listing = json.loads(self.ok("incidents", "list", "--db", self.db, "--json"))
        self.assertEqual(listing["total"], 3)
        keys = {"id", "time", "operator", "camera", "verdict", "confidence", "review", "hold"}
        for item in listing["incidents"]:
            self.assertEqual(set(item), keys)
            self.assertIn(item["verdict"], ("knife", "umbrella", "uncertain"))
            self.assertEqual(item["review"], "new")
            self.assertTrue(item["time"].endswith("Z"))
        self.assertEqual([i["id"] for i in listing["incidents"]], [3, 2, 1])  # newest first
        page = json.loads(self.ok("incidents", "list", "--db", self.db, "--limit", "1", "--json"))
        self.assertEqual((page["total"], len(page["incidents"])), (3, 1))
        knives = sum(i["verdict"] == "knife" for i in listing["incidents"])
        f = json.loads(self.ok("incidents", "list", "--db", self.db, "--verdict", "knife", "--json"))
        self.assertEqual(f["total"], knives)
        self.assertEqual(json.loads(self.ok("incidents", "list", "--db", self.db, "--camera", "nope", "--json"))["total"], 0)
        self.assertEqual(json.loads(self.ok("incidents", "list", "--db", self.db, "--reviewed", "--json"))["total"], 0)
        shown = json.loads(self.ok("incidents", "show", "2", "--db", self.db, "--json"))
        self.assertEqual(shown["id"], 2)
        # Incident 2 is the umbrella close-up: the verdict comes from the classifier, and
        # the notes keep the scene's ground-truth label for the supervisor.
        self.assertIn("ground-truth label is umbrella", shown["notes"])
        self.assertIn(shown["verdict"], ("umbrella", "uncertain"))
        self.assertNotEqual(shown["reason"], "")
        names = [e["name"] for e in shown["evidence"]]
        for n in ("ambient", "light1", "light2", "nx", "nz", "mask"):
            self.assertIn(n, names)
        for e in shown["evidence"]:
            self.assertEqual(len(e["sha256"]), 64)
        # Appending to the same database continues the ids.
        self.assertEqual(committed_ids(self.ok("incidents", "demo", "--count", "1", "--db", self.db)), [4])
        self.assertEqual(self.ok("incidents", "verify", self.db).splitlines()[0].endswith("ok"), True)

    def test_roles_users_and_passwords(self):
        self.station(2)
        self.one_line_exit_2("incidents", "export", "1", "--db", self.db, "--out", self.path("x.sqlite"),
                             "--user", "op", password=OP_PW, mentions="may not export")
        self.assertFalse(os.path.exists(self.path("x.sqlite")))
        self.one_line_exit_2("incidents", "purge", "--older-than", "0", "--db", self.db, "--user", "op",
                             password=OP_PW, mentions="may not purge")
        self.one_line_exit_2("incidents", "users", "role", "op", "--role", "admin", "--db", self.db,
                             "--user", "op", password=OP_PW, mentions="may not change roles")
        self.one_line_exit_2("incidents", "list", "--db", self.db, "--user", "op", password="wrong password",
                             mentions="wrong password")
        self.one_line_exit_2("incidents", "list", "--db", self.db, "--user", "nobody", password=OP_PW,
                             mentions="unknown user")
        # The password on stdin works as well as in the environment.
        self.ok("incidents", "list", "--db", self.db, "--user", "op", stdin=OP_PW + "\n")
        self.ok("incidents", "review", "1", "--state", "reviewed", "--db", self.db, "--user", "sup", password=SUP_PW)
        self.ok("incidents", "hold", "2", "--db", self.db, "--user", "sup", password=SUP_PW)
        reviewed = json.loads(self.ok("incidents", "list", "--db", self.db, "--reviewed", "--json", "--user", "op",
                                      password=OP_PW))
        self.assertEqual([i["id"] for i in reviewed["incidents"]], [1])
        # Lock-out after 5 failures; an admin's new password unlocks.
        for _ in range(5):
            run("incidents", "list", "--db", self.db, "--user", "op", password="bad bad bad")
        self.one_line_exit_2("incidents", "list", "--db", self.db, "--user", "op", password=OP_PW, mentions="locked")
        self.ok("incidents", "users", "passwd", "op", "--db", self.db, "--user", "root", password=ADMIN_PW,
                stdin="another password\n")
        self.ok("incidents", "list", "--db", self.db, "--user", "op", password="another password")
        # Purge as supervisor: the held incident stays.
        purge = json.loads(self.ok("incidents", "purge", "--older-than", "0", "--db", self.db, "--user", "sup",
                                   "--json", password=SUP_PW))
        self.assertEqual((purge["purged"], purge["kept_on_hold"]), (1, 1))
        left = json.loads(self.ok("incidents", "list", "--db", self.db, "--json", "--user", "sup", password=SUP_PW))
        self.assertEqual([(i["id"], i["hold"]) for i in left["incidents"]], [(2, True)])
        self.assertEqual(run("incidents", "verify", self.db)[0], 0)

    def test_hostile_note_is_shown_verbatim(self):
        self.station(1)
        note = "'); DROP TABLE incidents; -- \u202eevil\u202c \u05e9\u05dc\u05d5\u05dd \x1b[31m" + "x" * 10240
        self.ok("incidents", "note", "1", "--text", note, "--db", self.db, "--user", "op", password=OP_PW)
        shown = json.loads(self.ok("incidents", "show", "1", "--db", self.db, "--json", "--user", "op", password=OP_PW))
        self.assertTrue(shown["notes"].endswith("] " + note))
        self.assertEqual(run("incidents", "verify", self.db)[0], 0)

    def test_export_and_verify_name_what_changed(self):
        self.station(2)
        out = self.path("evidence.sqlite")
        res = json.loads(self.ok("incidents", "export", "2", "--db", self.db, "--out", out, "--json",
                                 "--user", "sup", password=SUP_PW))
        self.assertEqual(stat.S_IMODE(os.stat(out).st_mode), 0o600)
        self.assertEqual(stat.S_IMODE(os.stat(self.db + ".station-key").st_mode), 0o600)
        report = json.loads(self.ok("incidents", "verify", out, "--json"))
        self.assertTrue(report["ok"])
        self.assertEqual((report["kind"], report["incidents"]), ("evidence file", 1))
        self.assertEqual(report["station_key"], res["station_key"])
        self.one_line_exit_2("incidents", "export", "2", "--db", self.db, "--out", out, "--user", "sup",
                             password=SUP_PW, mentions="already exists")
        con = sqlite3.connect(out)
        con.execute("UPDATE incidents SET notes = notes || ' (edited)'")
        con.execute("UPDATE evidence SET data = zeroblob(10) WHERE name = 'light1'")
        con.commit()
        con.close()
        code, stdout, err = run("incidents", "verify", out, "--json")
        self.assertEqual(code, 3, err)
        problems = json.loads(stdout)["problems"]
        self.assertTrue(any("incident 2: field notes" in p for p in problems), problems)
        self.assertTrue(any("incident 2: evidence light1: field data" in p for p in problems), problems)

    def test_export_with_pdf_report(self):
        self.station(2)
        out, pdf = self.path("evidence.sqlite"), self.path("report.pdf")
        # A PDF in a folder that does not exist, or the same file as --out: exit 2, nothing left.
        for bad in (self.path("no/such/folder/r.pdf"), out):
            self.one_line_exit_2("incidents", "export", "1", "--db", self.db, "--out", out, "--pdf", bad,
                                 "--user", "sup", password=SUP_PW)
            self.assertFalse(os.path.exists(out))
            self.assertFalse([n for n in os.listdir(self.tmp.name) if n.endswith(".pdf") or "evidence" in n])
        # Operators never export.
        self.one_line_exit_2("incidents", "export", "1", "--db", self.db, "--out", out, "--pdf", pdf,
                             "--user", "op", password=OP_PW, mentions="may not export")
        self.assertFalse(os.path.exists(out) or os.path.exists(pdf))
        res = json.loads(self.ok("incidents", "export", "1", "--db", self.db, "--out", out, "--pdf", pdf,
                                 "--json", "--user", "sup", password=SUP_PW))
        with open(pdf, "rb") as f:
            data = f.read()
        self.assertTrue(data.startswith(b"%PDF"), data[:16])
        self.assertGreater(len(data), 20000)  # frames and maps are drawn, not only text
        self.assertEqual(stat.S_IMODE(os.stat(pdf).st_mode), 0o600)  # like the evidence file
        self.assertGreaterEqual(res["pdf_pages"], 1)
        import hashlib
        self.assertEqual(res["pdf_sha256"], hashlib.sha256(data).hexdigest())
        self.assertTrue(json.loads(self.ok("incidents", "verify", out, "--json"))["ok"])
        # The report is audited with its hash; the log still verifies.
        con = sqlite3.connect(self.db)
        details = [r[0] for r in con.execute("SELECT detail FROM audit WHERE action = 'report'")]
        con.close()
        self.assertTrue(any(res["pdf_sha256"] in d for d in details), details)
        self.assertEqual(run("incidents", "verify", self.db)[0], 0)
        # An existing PDF is never overwritten, and the new evidence file is not kept.
        out2 = self.path("evidence2.sqlite")
        self.one_line_exit_2("incidents", "export", "1", "--db", self.db, "--out", out2, "--pdf", pdf,
                             "--user", "sup", password=SUP_PW, mentions="already exists")
        self.assertFalse(os.path.exists(out2))

    def test_bad_input(self):
        bad = self.path("bad.pcd")
        with open(bad, "w") as f:
            f.write("VERSION .7\nFIELDS x y z\n")
        self.one_line_exit_2("incidents", "verify", bad, mentions="not an SQLite database")
        self.one_line_exit_2("incidents", "verify", self.path("missing.db"), mentions="no such file")
        open(self.path("empty.db"), "w").close()
        self.one_line_exit_2("incidents", "verify", self.path("empty.db"))
        self.one_line_exit_2("incidents", "list", "--db", bad, mentions="not an SQLite database")
        with open(bad) as f:
            self.assertEqual(f.read(), "VERSION .7\nFIELDS x y z\n")  # left alone
        self.ok("incidents", "demo", "--count", "2", "--db", self.db)
        with open(self.db, "rb") as f:
            data = f.read()
        cut = self.path("cut.db")
        with open(cut, "wb") as f:
            f.write(data[: len(data) // 2])
        self.one_line_exit_2("incidents", "verify", cut)
        self.one_line_exit_2("incidents", "demo", "--count", "0", "--db", self.db, mentions="--count")
        self.one_line_exit_2("incidents", "list", "--db", self.db, "--since", "last tuesday", mentions="UTC")
        self.one_line_exit_2("incidents", "show", "99", "--db", self.db, mentions="no incident 99")
        self.one_line_exit_2("incidents", "show", "--db", self.db)  # no id
        self.one_line_exit_2("incidents", "list")  # no --db
        self.one_line_exit_2("incidents", "review", "1", "--state", "approved", "--db", self.db)
        # A database from a newer Vigil is refused and not changed.
        con = sqlite3.connect(self.db)
        con.execute("INSERT INTO schema_version VALUES (99, 'future')")
        con.commit()
        con.execute("PRAGMA wal_checkpoint(TRUNCATE)")
        con.close()
        with open(self.db, "rb") as f:
            before = f.read()
        self.one_line_exit_2("incidents", "list", "--db", self.db, mentions="newer")
        with open(self.db, "rb") as f:
            self.assertEqual(f.read(), before)

    def test_sigkill_during_demo_loses_nothing_committed(self):
        kills = int(os.environ.get("VIGIL_CRASH_KILLS", "5"))
        rng = random.Random(20261213)
        env = dict(os.environ)
        env.pop("VIGIL_PASSWORD", None)
        reported = []
        for k in range(kills):
            out_path = self.path("demo%d.out" % k)
            with open(out_path, "w") as out:
                p = subprocess.Popen([CLI, "incidents", "demo", "--count", "400", "--db", self.db,
                                      "--seed", str(1 + 1000 * k)], stdout=out, stderr=subprocess.DEVNULL,
                                     stdin=subprocess.DEVNULL, env=env)
                time.sleep(rng.uniform(0.8, 3.0))
                p.send_signal(signal.SIGKILL)
                p.wait()
            with open(out_path) as f:
                ids = committed_ids(f.read())
            reported += ids
            con = sqlite3.connect(self.db)
            self.assertEqual(con.execute("PRAGMA integrity_check").fetchone()[0], "ok", "after kill %d" % k)
            created = con.execute("SELECT count(*) FROM sqlite_master WHERE name = 'incidents'").fetchone()[0]
            present = {r[0] for r in con.execute("SELECT id FROM incidents")} if created else set()
            con.close()
            if not created:
                # Killed before the schema's first transaction committed (a loaded machine).
                self.assertEqual(reported, [], "after kill %d: commits reported, no schema" % k)
                continue
            missing = [i for i in reported if i not in present]
            self.assertEqual(missing, [], "after kill %d: committed incidents lost" % k)
            code, stdout, err = run("incidents", "verify", self.db, "--json")
            self.assertEqual(code, 0, (stdout, err))
        self.assertGreater(len(reported), 0, "no incident committed before the kills")
        print("crash test: %d kills, %d reported commits, all present and verified" % (kills, len(reported)),
              file=sys.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
