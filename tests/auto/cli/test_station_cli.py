#!/usr/bin/env python3
"""vigil-cli station check and the zones file a camera names (issue 14): a named file that
is missing, not a zones file, or drawn for another picture shape is a problem naming the
camera and the file (exit 1), resolved against the station file's folder; a good one, or
none named, is not. Standard library only."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

CLI = sys.argv.pop(1) if len(sys.argv) > 1 else "vigil-cli"


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def write_zones(path, size):
    w, h = size
    with open(path, "w") as f:
        json.dump({"format": "vigil-zones", "version": 1, "camera": "simulated station", "image_size": [w, h],
                   "zones": [{"name": "edge", "kind": "polygon", "polygon": [[0, 0], [w, 0], [0, h]]}]}, f)


class StationCheck(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.station = os.path.join(self.tmp.name, "station.json")
        rc, out, err = run("station", "init", "--sim", "--cameras", "2", "--uncalibrated", "--out", self.station)
        self.assertEqual(rc, 0, err)
        with open(self.station) as f:
            self.doc = json.load(f)

    def tearDown(self):
        self.tmp.cleanup()

    def name_zones(self, camera, zones_file):
        self.doc["cameras"][camera]["zones_file"] = zones_file
        with open(self.station, "w") as f:
            json.dump(self.doc, f)

    def check(self):
        rc, out, err = run("station", "check", self.station, "--json")
        self.assertEqual(err, "")
        return rc, json.loads(out)

    def test_no_zones_file_named_is_no_problem(self):
        rc, out = self.check()
        self.assertEqual(rc, 0, out)
        self.assertEqual([c["zones_file"] for c in out["cameras"]], [None, None])

    def test_a_good_named_file_relative_to_the_station_folder(self):
        os.mkdir(os.path.join(self.tmp.name, "zones"))
        write_zones(os.path.join(self.tmp.name, "zones", "p2.json"), (320, 240))  # 4:3, scaled to 640x480
        self.name_zones(1, "zones/p2.json")
        rc, out = self.check()
        self.assertEqual(rc, 0, out)
        self.assertEqual(out["cameras"][1]["zones_file"], os.path.join(self.tmp.name, "zones", "p2.json"))
        rc, text, err = run("station", "check", self.station)
        self.assertEqual(rc, 0, err)
        self.assertIn("zones " + os.path.join(self.tmp.name, "zones", "p2.json"), text)

    def test_a_missing_named_file_is_a_problem_of_its_camera(self):
        self.name_zones(1, "zones/p2.json")
        rc, out = self.check()
        self.assertEqual(rc, 1)
        self.assertEqual(out["cameras"][0]["problems"], [])
        [problem] = out["cameras"][1]["problems"]
        self.assertIn('camera "%s"' % self.doc["cameras"][1]["name"], problem)
        self.assertIn('"zones/p2.json" does not exist', problem)
        self.assertEqual(out["problems"], [problem])
        rc, text, err = run("station", "check", self.station)
        self.assertEqual(rc, 1)
        self.assertIn("problem: " + problem, text)

    def test_a_file_that_is_not_a_zones_file_or_of_another_shape(self):
        bad = os.path.join(self.tmp.name, "bad.json")
        with open(bad, "w") as f:
            f.write('{"format": "vigil-zones", "version": 1, "zones": [')
        self.name_zones(0, bad)  # absolute
        rc, out = self.check()
        self.assertEqual(rc, 1)
        self.assertIn("is not a valid zones file", out["cameras"][0]["problems"][0])
        with open(bad) as f:
            self.assertTrue(f.read().endswith("["), "the file is only read")
        write_zones(bad, (320, 180))
        rc, out = self.check()
        self.assertEqual(rc, 1)
        self.assertIn("another shape", out["cameras"][0]["problems"][0])


if __name__ == "__main__":
    unittest.main()
