#!/usr/bin/env python3
"""vigil-cli depth-eval and planes --vps from the outside: a saved simulated station depth
frame gives its floor within a degree of the vertical VP and the camera height within 2 cm
of the truth; another scene's VPs flag the planes as suspect; bad VP files and options exit
2 with one line. Standard library only."""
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


class DepthCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        code, out, err = run("depth-eval", "--scene", "station", "--cases", "1", "--half", "tuning",
                             "--save", cls.dir.name, "--json")
        assert code == 0, err
        cls.eval = json.loads(out)
        cls.png = os.path.join(cls.dir.name, "station_1.png")
        cls.truth = os.path.join(cls.dir.name, "station_1.json")

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_eval_reports_the_station_planes(self):
        r = self.eval["station"]["tuning"]
        self.assertEqual(r["cases"], 1)
        self.assertLess(r["planes"]["platform"]["angle_deg"]["max"], 1.0)
        self.assertLess(r["planes"]["platform"]["offset_m"]["max"], 0.01)
        self.assertLess(r["floor_vs_vertical_deg"]["max"], 1.0)
        self.assertLess(r["height_error_m"]["max"], 0.02)

    def test_planes_with_the_vps_give_the_height(self):
        with open(self.truth) as f:
            truth = json.load(f)
        offset = ",".join(str(v) for v in truth["depth_offset"])
        code, out, err = run("planes", self.png, "--intrinsics", "525,525,319.5,239.5", "--max-planes", "3",
                             "--min-inliers", "1500", "--vps", self.truth, "--depth-offset", offset, "--json")
        self.assertEqual(code, 0, err)
        check = json.loads(out)["vp_check"]
        self.assertEqual(check["floor"], 1)
        self.assertFalse(check["suspect"])
        self.assertLess(check["angles"][0]["angle_deg"], 1.0)
        self.assertLess(abs(check["camera_height"] - truth["camera_height"]), 0.02)

    def test_wrong_vps_are_suspect(self):
        with open(self.truth) as f:
            truth = json.load(f)
        # The vertical VP moved 300 px sideways: a tilted "vertical".
        for vp in truth["vps"]:
            if vp["label"] == "vertical":
                vp["x"] += 300
        wrong = os.path.join(self.dir.name, "wrong.json")
        with open(wrong, "w") as f:
            json.dump(truth, f)
        code, out, err = run("planes", self.png, "--intrinsics", "525,525,319.5,239.5", "--max-planes", "3",
                             "--min-inliers", "1500", "--vps", wrong)
        self.assertEqual(code, 0, err)
        self.assertIn("VP or calibration suspect", out)

    def test_bad_vp_files_and_options_are_one_line_errors(self):
        bad = os.path.join(self.dir.name, "bad.json")
        for text in ["not json", '{"vps": 3}', '{"vps": [{"x": 1, "y": 2, "label": "sideways"}]}',
                     '{"vps": [{"x": 1, "y": 2, "label": "vertical"}]}']:
            with open(bad, "w") as f:
                f.write(text)
            code, out, err = run("planes", self.png, "--intrinsics", "525,525,319.5,239.5", "--vps", bad)
            self.assertEqual(code, 2, text)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
        for args in [["--vps", self.truth, "--depth-offset", "1,2"], ["--vps", os.path.join(self.dir.name, "none.json")]]:
            code, out, err = run("planes", self.png, "--intrinsics", "525,525,319.5,239.5", *args)
            self.assertEqual(code, 2, args)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
        for args in [["--scene", "moon"], ["--cases", "0"], ["--half", "third"], ["--save", "/nonexistent/x"]]:
            code, out, err = run("depth-eval", *args)
            self.assertEqual(code, 2, args)
            self.assertEqual(len(err.strip().splitlines()), 1, err)


class StationDepthGeometry(unittest.TestCase):
    """classify-eval --bench station: the held item's distance from the depth sensor's frame
    is nearer the truth than the calibrated floor's, and the verdict is the same or better."""

    def eval(self, geometry):
        code, out, err = run("classify-eval", "--bench", "station", "--geometry", geometry, "--count", "2",
                             "--seed", "1", "--json", timeout=240)
        self.assertEqual(code, 0, err)
        return json.loads(out)

    def test_depth_against_the_floor(self):
        depth, floor = self.eval("depth"), self.eval("floor")
        self.assertEqual(depth["geometry"], "depth")
        self.assertEqual(depth["items"], floor["items"])
        self.assertEqual(depth["depth_used"]["hits"], depth["items"])
        self.assertLess(depth["median_distance_error_m"], 0.3)
        self.assertLess(depth["median_distance_error_m"], floor["median_distance_error_m"])
        self.assertLessEqual(depth["wrong_class"]["hits"], floor["wrong_class"]["hits"])
        self.assertGreaterEqual(depth["knife_umbrella_within_45deg"]["all"]["hits"],
                                floor["knife_umbrella_within_45deg"]["all"]["hits"])

    def test_depth_needs_the_station_bench(self):
        for args in (["--geometry", "depth"], ["--bench", "station", "--geometry", "sonar"]):
            code, out, err = run("classify-eval", *args, "--count", "1")
            self.assertEqual(code, 2, err)
            self.assertEqual(len(err.strip().splitlines()), 1, err)


if __name__ == "__main__":
    unittest.main()
