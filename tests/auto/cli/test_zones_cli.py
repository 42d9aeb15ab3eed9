#!/usr/bin/env python3
"""vigil-cli zones (engine/zones) from outside: init writes a valid zones file for the
simulated station; check prints one JSON line per alarm event (an entry of walker 1 at
about t = 20.6 s, see hw/sim), or one summary with --json; bad zones files and sources exit
2 with one line on stderr and write nothing. Standard library only."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

CLI = sys.argv.pop(1) if len(sys.argv) > 1 else "vigil-cli"


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def zones_file(path, polygon, size=(320, 240)):
    with open(path, "w") as f:
        json.dump({"format": "vigil-zones", "version": 1, "camera": "simulated station",
                   "image_size": list(size), "zones": [{"name": "band", "kind": "polygon", "polygon": polygon}]}, f)


class ZonesCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.zones = os.path.join(cls.tmp.name, "zones.json")
        rc, out, err = run("zones", "init", "--source", "sim", "--out", cls.zones, "--json")
        assert rc == 0, err
        cls.init = json.loads(out)

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def assertBadInput(self, *args):
        rc, out, err = run(*args)
        self.assertEqual(rc, 2, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertEqual(out, "")
        return err

    def test_init_writes_a_polygon_and_a_colour_cluster(self):
        self.assertEqual(self.init["zones"], 2)
        with open(self.zones) as f:
            d = json.load(f)
        self.assertEqual(d["format"], "vigil-zones")
        self.assertEqual(d["image_size"], [320, 240])
        kinds = [z["kind"] for z in d["zones"]]
        self.assertEqual(kinds, ["polygon", "colour_cluster"])
        self.assertGreaterEqual(len(d["zones"][0]["polygon"]), 3)
        band = d["zones"][1]["centres"][d["zones"][1]["cluster"]]
        self.assertGreater(band[2], 2 * band[0], "the band's cluster is yellow (R well above B)")

    def test_check_prints_one_entry_per_zone_as_json_lines(self):
        snaps = self.path("snaps")
        rc, out, err = run("zones", "check", "--zones", self.zones, "--source", "sim", "--seconds", "26",
                           "--snapshots", snaps)
        self.assertEqual(rc, 0, err)
        events = [json.loads(line) for line in out.splitlines()]
        enters = [e for e in events if e["event"] == "enter"]
        self.assertEqual(sorted(e["zone"] for e in enters), ["band colour", "yellow band"])
        for e in enters:
            self.assertGreaterEqual(e["time"], 20.6)
            self.assertLess(e["time"], 21.6)
            self.assertEqual(e["camera"], "simulated station")
            self.assertTrue(os.path.isfile(os.path.join(snaps, e["snapshot"])))
        self.assertEqual(len([e for e in events if e["event"] == "leave"]), 2)

    def test_json_summary(self):
        rc, out, err = run("zones", "check", "--zones", self.zones, "--source", "sim", "--seconds", "4", "--json")
        self.assertEqual(rc, 0, err)
        d = json.loads(out)
        for k in ("camera", "frames", "fps", "zones", "enters", "events", "ms"):
            self.assertIn(k, d)
        self.assertEqual(d["frames"], 61)
        self.assertEqual(d["enters"], 0, "nobody is on the band in the first seconds")

    def test_bad_zones_files(self):
        bow = self.path("bow.json")
        zones_file(bow, [[100, 100], [200, 200], [200, 100], [100, 200]])
        err = self.assertBadInput("zones", "check", "--zones", bow, "--source", "sim", "--seconds", "1")
        self.assertIn("crosses itself", err)
        outside = self.path("outside.json")
        zones_file(outside, [[100, 100], [400, 100], [200, 200]])
        err = self.assertBadInput("zones", "check", "--zones", outside, "--source", "sim", "--seconds", "1")
        self.assertIn("outside", err)
        broken = self.path("broken.json")
        with open(broken, "w") as f:
            f.write("{\"format\": ")
        self.assertBadInput("zones", "check", "--zones", broken, "--source", "sim")
        self.assertBadInput("zones", "check", "--zones", self.path("missing.json"), "--source", "sim")
        other = self.path("other_ratio.json")
        zones_file(other, [[10, 10], [100, 10], [50, 80]], size=(320, 180))
        self.assertBadInput("zones", "check", "--zones", other, "--source", "sim", "--seconds", "1")

    def test_bad_sources_write_nothing(self):
        snaps = self.path("never")
        self.assertBadInput("zones", "check", "--zones", self.zones, "--snapshots", snaps)
        self.assertBadInput("zones", "check", "--zones", self.zones, "--source", "sim", "--video", self.zones)
        self.assertBadInput("zones", "check", "--zones", self.zones, "--source", "camera0")
        self.assertBadInput("zones", "check", "--zones", self.zones, "--video", self.zones, "--snapshots", snaps)
        self.assertBadInput("zones", "check", "--zones", self.zones, "--video", self.path("no-such.avi"))
        self.assertBadInput("zones", "check", "--zones", self.zones, "--source", "sim", "--seconds", "-3")
        self.assertBadInput("zones", "check", "--zones", self.zones, "--source", "sim", "--warmup", "0")
        self.assertFalse(os.path.exists(snaps))
        self.assertBadInput("zones", "init", "--source", "sim", "--out", self.tmp.name)
        self.assertBadInput("zones", "init", "--source", "sim", "--out", self.path("z.json"), "--clusters", "1")
        self.assertFalse(os.path.exists(self.path("z.json")))


if __name__ == "__main__":
    unittest.main()
