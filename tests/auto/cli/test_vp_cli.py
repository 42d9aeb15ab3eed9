#!/usr/bin/env python3
"""vigil-cli vp and vp-eval from outside (DESIGN.md contract): JSON keys, labels, finite
numbers, exit 2 with one line for bad input. Standard library only."""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

CLI = sys.argv.pop(1) if len(sys.argv) > 1 else "vigil-cli"


def run(*args, timeout=300):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


class VpCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        code, _, err = run("render", "--scene", "station", "--seed", "3", "--out", cls.dir)
        assert code == 0, err
        with open(os.path.join(cls.dir, "truth.json")) as f:
            cls.truth = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assertBadInput(self, *args):
        code, out, err = run(*args)
        self.assertEqual(code, 2, f"{args}: exit {code}, stderr {err!r}")
        self.assertEqual(out, "")
        lines = [l for l in err.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, lines)
        return lines[0]

    def vp(self, *extra):
        code, out, err = run("vp", os.path.join(self.dir, "light1.png"), "--json", *extra)
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        for k in ("width", "height", "method", "ms", "vps", "lines"):
            self.assertIn(k, d)
        self.assertEqual((d["width"], d["height"]), (1280, 960))
        for v in d["vps"]:
            self.assertIn(v["label"], ("tracks", "horizontal", "vertical", "other"))
            self.assertIn(v["w"], (0, 1))
            for k in ("x", "y", "vote"):
                self.assertTrue(math.isfinite(v[k]), v)
        for l in d["lines"]:
            self.assertTrue(-1 <= l["vp"] < len(d["vps"]))
        return d

    def tracks_ratio(self, d):
        gt = next(v for v in self.truth["vps"] if v["label"] == "tracks")
        est = next(v for v in d["vps"] if v["label"] == "tracks")
        cx, cy = (1280 - 1) / 2, (960 - 1) / 2
        return math.hypot(est["x"] - gt["x"], est["y"] - gt["y"]) / math.hypot(est["x"] - cx, est["y"] - cy)

    def test_manhattan_default_hits_the_tracks_vp(self):
        d = self.vp()
        self.assertEqual(d["method"], "manhattan")
        self.assertLessEqual(self.tracks_ratio(d), 0.02)
        self.assertTrue(any(l["vp"] >= 0 for l in d["lines"]))

    def test_known_focal(self):
        d = self.vp("--focal", "1000")
        self.assertEqual(d["focal"], 1000)
        self.assertLessEqual(self.tracks_ratio(d), 0.02)
        labels = [v["label"] for v in d["vps"]]
        for label in ("tracks", "horizontal", "vertical"):
            self.assertIn(label, labels)

    def test_station_method(self):
        d = self.vp("--method", "station")
        self.assertEqual(d["method"], "station")
        self.assertLessEqual(len(d["lines"]), 50)

    def test_black_image_is_an_empty_result(self):
        # A 64×48 black PGM: no structure, exit 0, no VPs.
        path = os.path.join(self.dir, "black.pgm")
        with open(path, "wb") as f:
            f.write(b"P5 64 48 255\n" + bytes(64 * 48))
        code, out, err = run("vp", path, "--json")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["vps"], [])

    def test_bad_input(self):
        self.assertIn("no-such.png", self.assertBadInput("vp", os.path.join(self.dir, "no-such.png"), "--json"))
        corrupt = os.path.join(self.dir, "corrupt.png")
        with open(corrupt, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\nnot really")
        self.assertBadInput("vp", corrupt, "--json")
        self.assertBadInput("vp", os.path.join(self.dir, "light1.png"), "--method", "hough", "--json")
        self.assertBadInput("vp", os.path.join(self.dir, "light1.png"), "--focal", "-3", "--json")

    def test_order_support_and_horizon(self):
        d = self.vp()
        self.assertEqual(d["order"], "best first")
        self.assertEqual([v["rank"] for v in d["vps"]], list(range(1, len(d["vps"]) + 1)))
        for i, v in enumerate(d["vps"]):
            self.assertEqual(v["support"], sum(1 for l in d["lines"] if l["vp"] == i))
        # The structure (vertical, tracks, horizontal) comes first, by decreasing vote.
        structure = [v for v in d["vps"] if v["label"] != "other"]
        self.assertEqual(d["vps"][:len(structure)], structure)
        votes = [v["vote"] for v in structure]
        self.assertEqual(votes, sorted(votes, reverse=True))
        h = d["horizon"]
        self.assertEqual(h["source"], "zenith")
        self.assertAlmostEqual(math.hypot(h["a"], h["b"]), 1.0, places=9)
        self.assertGreaterEqual(h["b"], 0)
        # Through the true tracks and horizontal VPs (both finite in this render), within 1 %
        # of the image height.
        t = {v["label"]: v for v in self.truth["vps"]}
        a, b = t["tracks"], t["horizontal"]
        for x, y in ((0, h["y0"]), (1280, h["yW"])):
            if a["w"] == 1 and b["w"] == 1:
                gy = a["y"] + (b["y"] - a["y"]) * (x - a["x"]) / (b["x"] - a["x"])
                self.assertLess(abs(y - gy) / 960, 0.01)
            self.assertAlmostEqual(h["a"] * x + h["b"] * y + h["c"], 0.0, places=6)

    def test_eval_on_both_bench_halves(self):
        code, out, err = run("vp-eval", "--bench", "1", "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        self.assertEqual(d["scenes_per_half"], 1)
        for half in ("tuning", "held_back"):
            self.assertIn("hits", d[half])
            self.assertIn("auc_0.25", d[half]["horizon"])
        code, out, err = run("vp-eval", "--bench", "1", "--half", "tuning", "--json")
        self.assertEqual(code, 0, err)
        self.assertNotIn("held_back", json.loads(out))
        self.assertBadInput("vp-eval", "--bench", "1", "--half", "nope", "--json")
        self.assertBadInput("vp-eval", "--bench", "-1", "--json")

    def test_eval_on_station_renders(self):
        code, out, err = run("vp-eval", "--station", "2", "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        self.assertEqual(d["scenes"], 2)
        self.assertEqual(d["hits"]["tracks"]["count"], 2)
        self.assertEqual(d["hits"]["tracks"]["hit_0.02"], 1.0)

    def test_eval_bad_ground_truth(self):
        gt = os.path.join(self.dir, "gt.csv")
        with open(gt, "w") as f:
            f.write("image,width,height,kind\nlight1.png,1280,960,vertical\n")
        line = self.assertBadInput("vp-eval", "--images", self.dir, "--gt", gt, "--json")
        self.assertIn("vp_hx", line)
        self.assertBadInput("vp-eval", "--json")

    def test_eval_on_a_folder(self):
        gt = os.path.join(self.dir, "gt_ok.csv")
        t = {v["label"]: v for v in self.truth["vps"]}
        with open(gt, "w") as f:
            f.write("image,width,height,kind,vp_hx,vp_hy,vp_hw,hor_y0,hor_yW\n")
            for label, kind in (("vertical", "vertical"), ("tracks", "horizontal"), ("horizontal", "horizontal")):
                v = t[label]
                f.write(f"light1.png,1280,960,{kind},{v['x']},{v['y']},{v['w']},0,0\n")
        code, out, err = run("vp-eval", "--images", self.dir, "--gt", gt, "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        self.assertEqual(d["images"], 1)
        self.assertEqual(d["hits"]["all"]["count"], 3)

    def test_calibrate_from_the_image(self):
        code, out, err = run("calibrate", "--image", os.path.join(self.dir, "light1.png"), "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        truth = self.truth["K"][0][0]
        self.assertLess(abs(d["focal"] - truth) / truth, 0.02, d["focal"])
        self.assertEqual([v["label"] for v in d["vps"]], ["tracks", "vertical"])
        for key in ("cx", "cy", "rotation", "vps_used"):
            self.assertIn(key, d)

    def test_calibrate_with_k1_estimate(self):
        # The render has no lens distortion: the estimate stays near 0 and the focal right.
        code, out, err = run("calibrate", "--image", os.path.join(self.dir, "light1.png"),
                             "--estimate-k1", "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        self.assertLess(abs(d["k1"]), 0.006)
        self.assertGreaterEqual(d["k1_fit"]["chains"], 8)
        self.assertLess(abs(d["focal"] - self.truth["K"][0][0]) / self.truth["K"][0][0], 0.02)

    def test_calibrate_bad_input(self):
        black = os.path.join(self.dir, "black_cal.pgm")
        with open(black, "wb") as f:
            f.write(b"P5 64 48 255\n" + bytes(64 * 48))
        self.assertIn("orthogonal", self.assertBadInput("calibrate", "--image", black, "--json"))
        self.assertBadInput("calibrate", "--image", os.path.join(self.dir, "no-such.png"), "--json")
        self.assertBadInput("calibrate", "--image", os.path.join(self.dir, "light1.png"),
                            "--vp", "100,100", "--vp", "200,900", "--json")
        self.assertBadInput("calibrate", "--vp", "1640,480", "--vp", "-360,480", "--json")
        self.assertIn("k1", self.assertBadInput("calibrate", "--image", black, "--estimate-k1", "--json"))
        self.assertBadInput("calibrate", "--vp", "1640,480", "--vp", "-360,480", "--width", "1280",
                            "--height", "960", "--estimate-k1", "--json")

    def test_eval_on_ecd_when_present(self):
        data = os.environ.get("VIGIL_SHARED_DATA", "")
        ecd = os.path.join(data, "vp", "ecd")
        if not data or not os.path.isdir(ecd):
            self.skipTest("shared data absent")
        code, out, err = run("vp-eval", "--images", os.path.join(ecd, "images"), "--gt",
                             os.path.join(ecd, "ecd_gt.csv"), "--limit", "3", "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        self.assertEqual(d["images"], 3)
        self.assertTrue(0.0 <= d["horizon"]["auc_0.25"] <= 1.0)


if __name__ == "__main__":
    unittest.main()
