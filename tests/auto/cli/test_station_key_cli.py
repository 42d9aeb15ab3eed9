#!/usr/bin/env python3
"""vigil-cli incidents key rotate|show and verify's signer (issue 19): rotating the station
key is a supervisor's action, audited; an export signed before the rotation still verifies
and is named as signed by a retired key of this station, a new one by the current key; a
non-supervisor is refused with exit 2 and the key unchanged; a key that is not the
station's, or a retired key used after its retirement, fails verify (exit 3). Standard
library only."""
import json
import os
import sqlite3
import stat
import subprocess
import sys
import tempfile
import unittest

CLI = sys.argv.pop(1)
ADMIN_PW = "admin password 1"
SUP_PW = "super password 1"
OP_PW = "operator pass 1"


def run(*args, password=None, stdin=""):
    env = dict(os.environ)
    env.pop("VIGIL_PASSWORD", None)
    if password is not None:
        env["VIGIL_PASSWORD"] = password
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=300, env=env, input=stdin)
    return p.returncode, p.stdout, p.stderr


class StationKey(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.db = self.path("log.db")
        self.key = self.db + ".station-key"
        self.ok("incidents", "users", "add", "root", "--role", "admin", "--db", self.db, stdin=ADMIN_PW + "\n")
        self.ok("incidents", "users", "add", "sup", "--role", "supervisor", "--db", self.db, "--user", "root",
                stdin=ADMIN_PW + "\n" + SUP_PW + "\n")
        self.ok("incidents", "users", "add", "op", "--role", "operator", "--db", self.db, "--user", "root",
                password=ADMIN_PW, stdin=OP_PW + "\n")
        self.ok("incidents", "demo", "--count", "2", "--width", "64", "--height", "48", "--db", self.db,
                "--user", "op", password=OP_PW)

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def ok(self, *args, **kw):
        code, out, err = run(*args, **kw)
        self.assertEqual(code, 0, err)
        return out

    def export(self, incident, name):
        out = self.path(name)
        return out, json.loads(self.ok("incidents", "export", str(incident), "--db", self.db, "--out", out, "--json",
                                       "--user", "sup", password=SUP_PW))

    def verify(self, file, *extra):
        code, out, err = run("incidents", "verify", file, "--json", *extra)
        self.assertIn(code, (0, 3), err)
        return code, json.loads(out)

    def rotate(self, user="sup", password=SUP_PW):
        return run("incidents", "key", "rotate", "--db", self.db, "--json", "--user", user, password=password)

    def test_an_old_export_verifies_after_rotation_named_as_signed_by_the_retired_key(self):
        old_file, old = self.export(1, "before.sqlite")
        code, out, err = self.rotate()
        self.assertEqual(code, 0, err)
        rotation = json.loads(out)
        self.assertEqual(rotation["retired"], old["station_key"])
        self.assertNotEqual(rotation["station_key"], old["station_key"])
        self.assertEqual(stat.S_IMODE(os.stat(self.key).st_mode), 0o600)
        self.assertEqual(stat.S_IMODE(os.stat(self.key + ".retired").st_mode), 0o600)
        new_file, new = self.export(2, "after.sqlite")
        self.assertEqual(new["station_key"], rotation["station_key"])

        code, report = self.verify(old_file, "--db", self.db)
        self.assertEqual(code, 0, report["problems"])
        self.assertEqual((report["station_key"], report["station_key_standing"]), (old["station_key"], "retired"))
        self.assertEqual(report["station_key_retired_utc"], rotation["retired_utc"])
        code, report = self.verify(new_file, "--station-key", self.key)
        self.assertEqual(code, 0, report["problems"])
        self.assertEqual((report["station_key"], report["station_key_standing"]), (new["station_key"], "current"))
        # Without a station to compare with, the signature still holds; the signer is named only.
        code, report = self.verify(old_file)
        self.assertEqual((code, report["station_key_standing"]), (0, "unchecked"))
        # The text says it too.
        text = self.ok("incidents", "verify", old_file, "--db", self.db)
        self.assertIn("signed by station key " + old["station_key"] + " (a retired key of this station, retired ", text)
        self.assertIn("(this station's current key)", self.ok("incidents", "verify", new_file, "--db", self.db))

        # Rotated twice: both old keys are listed, oldest first.
        self.assertEqual(self.rotate()[0], 0)
        shown = json.loads(self.ok("incidents", "key", "show", "--db", self.db, "--json"))
        self.assertEqual([k["fingerprint"] for k in shown["retired"]], [old["station_key"], new["station_key"]])
        self.assertEqual([k["retired_by"] for k in shown["retired"]], ["sup", "sup"])
        code, report = self.verify(new_file, "--db", self.db)
        self.assertEqual((code, report["station_key_standing"]), (0, "retired"))

        trail = self._rotations()
        self.assertEqual(len(trail), 2)
        self.assertEqual(trail[0]["actor"], "sup")
        self.assertIn("retired " + old["station_key"] + "; new " + new["station_key"], trail[0]["detail"])
        code, _, err = run("incidents", "verify", self.db)
        self.assertEqual(code, 0, err)  # the audit chain holds with the rotation rows

    def _rotations(self):
        con = sqlite3.connect(self.db)
        rows = con.execute("SELECT actor, action, detail FROM audit WHERE action = 'station key rotated' "
                           "ORDER BY seq").fetchall()
        con.close()
        return [{"actor": a, "action": b, "detail": c} for a, b, c in rows]

    def test_a_non_supervisor_is_refused_and_the_key_stays(self):
        _, first = self.export(1, "evidence.sqlite")
        with open(self.key, "rb") as f:
            before = f.read()
        code, out, err = self.rotate("op", OP_PW)
        self.assertEqual(code, 2, (out, err))
        self.assertEqual(out, "")
        lines = [l for l in err.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, lines)
        self.assertIn("rotate the station key", lines[0])
        with open(self.key, "rb") as f:
            self.assertEqual(f.read(), before)
        self.assertFalse(os.path.exists(self.key + ".retired"))
        self.assertEqual(self._rotations(), [])
        # A wrong password is refused the same way.
        self.assertEqual(self.rotate("sup", "not the password")[0], 2)
        shown = json.loads(self.ok("incidents", "key", "show", "--db", self.db, "--json"))
        self.assertEqual((shown["station_key"], shown["retired"]), (first["station_key"], []))

    def test_nothing_to_rotate_before_the_first_key(self):
        code, out, err = self.rotate()
        self.assertEqual(code, 2, (out, err))
        self.assertIn("no station key", err)

    def test_a_file_signed_by_another_station_fails_verify(self):
        foreign = self.path("foreign.sqlite")
        other_key = self.path("other.station-key")
        self.ok("incidents", "export", "1", "--db", self.db, "--out", foreign, "--station-key", other_key,
                "--user", "sup", password=SUP_PW)
        self.export(2, "ours.sqlite")  # this station's own key
        code, report = self.verify(foreign, "--db", self.db)
        self.assertEqual((code, report["station_key_standing"]), (3, "unknown"))
        self.assertTrue(any("not this station's" in p for p in report["problems"]), report["problems"])
        code, report = self.verify(foreign, "--station-key", other_key)
        self.assertEqual((code, report["station_key_standing"]), (0, "current"))

    def test_a_retired_key_signing_after_its_retirement_fails_verify(self):
        # The old key's secret, kept by whoever stole it before the rotation.
        self.export(1, "first.sqlite")
        stolen = self.path("stolen.key")
        with open(self.key, "rb") as f, open(stolen, "wb") as g:
            g.write(f.read())
        os.chmod(stolen, 0o600)
        self.assertEqual(self.rotate()[0], 0)
        late = self.path("late.sqlite")
        self.ok("incidents", "export", "2", "--db", self.db, "--out", late, "--station-key", stolen,
                "--user", "sup", password=SUP_PW)
        code, report = self.verify(late, "--db", self.db)
        self.assertEqual((code, report["station_key_standing"]), (3, "retired"))
        self.assertTrue(any("a retired key signs nothing new" in p for p in report["problems"]), report["problems"])


if __name__ == "__main__":
    unittest.main()
