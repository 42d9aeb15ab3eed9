#!/usr/bin/env python3
"""vigil-cli lights and capture: no board is not an error for `list`, is bad input for
`on`; capture from the simulated station writes its frames and a timed log; sources that
do not exist are bad input with one line. Standard library only."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

CLI = sys.argv.pop(1)


def run(*args, timeout=120):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


class Hardware(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def one_line_exit_2(self, *args, mentions=None):
        code, out, err = run(*args)
        self.assertEqual(code, 2, err)
        self.assertEqual(out, "")
        lines = [l for l in err.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, lines)
        if mentions:
            self.assertIn(mentions, lines[0])

    def test_lights_without_a_board(self):
        code, out, _ = run("lights", "list")
        self.assertEqual(code, 0)
        if "no relay board found" not in out:
            self.skipTest("a relay board is attached to this machine")
        code, out, _ = run("lights", "list", "--json")
        self.assertEqual(code, 0)
        self.assertEqual(json.loads(out)["boards"], [])
        self.one_line_exit_2("lights", "on", "1", mentions="no relay board found")
        self.one_line_exit_2("lights", "all-off", mentions="no relay board found")
        self.one_line_exit_2("lights", "on")  # missing N
        self.one_line_exit_2("lights", "blink", "1")

    def test_capture_from_the_simulated_station(self):
        out = os.path.join(self.tmp.name, "cap")
        code, stdout, err = run("capture", "--source", "sim", "--scene", "knife", "--settle", "50",
                                "--out", out, "--json")
        self.assertEqual(code, 0, err)
        log = json.loads(stdout)
        names = [s["step"] for s in log["steps"]]
        self.assertEqual(names, ["all off", "grab ambient", "light 1 on", "grab light 1", "light 1 off",
                                 "light 2 on", "grab light 2", "light 2 off"])
        for f in ("ambient.png", "light1.png", "light2.png", "capture.json"):
            self.assertTrue(os.path.getsize(os.path.join(out, f)) > 0, f)
        self.assertEqual(json.load(open(os.path.join(out, "capture.json")))["steps"][0]["step"], "all off")

    def test_capture_sources_that_do_not_exist(self):
        out = os.path.join(self.tmp.name, "none")
        self.one_line_exit_2("capture", "--source", "57", "--out", out, mentions="camera 57")
        self.one_line_exit_2("capture", "--source", os.path.join(self.tmp.name, "no.mp4"), "--out", out)
        self.one_line_exit_2("capture", "--source", "sim", "--lights", "9", "--out", out)
        self.one_line_exit_2("capture", "--source", "sim", "--scene", "moon", "--out", out)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main(verbosity=2)
