#!/usr/bin/env python3
"""vigil-cli enhance: JSON shifts and an image twice the size on success; frames of
different sizes, missing files and a non-png output are bad input. Standard library only."""
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest

CLI = sys.argv.pop(1)


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def png_size(path):
    with open(path, "rb") as f:
        return struct.unpack(">II", f.read(24)[16:24])


class Enhance(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        # Three renders of the same scene with different noise seeds stand in for frames.
        self.frames = []
        for seed in (1, 2, 3):
            out = os.path.join(self.d, f"r{seed}")
            code, _, err = run("render", "--scene", "board", "--seed", "1", "--noise", "3", "--width", "160",
                               "--height", "120", "--out", out)
            self.assertEqual(code, 0, err)
            self.frames.append(os.path.join(out, "ambient.png" if seed == 1 else "light1.png"))

    def tearDown(self):
        self.tmp.cleanup()

    def test_enhance_writes_a_larger_image(self):
        out = os.path.join(self.d, "big.png")
        code, stdout, err = run("enhance", *self.frames, "--out", out, "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(stdout)
        self.assertEqual(len(d["shifts"]), 3)
        self.assertIn("ms", d)
        self.assertEqual(png_size(out), (320, 240))

    def test_k1_estimated_from_a_station_frame(self):
        # A lit station frame as the reference has long straight edges (rails, platform,
        # walls) and no lens distortion: the estimate stays near 0 and is reported with its
        # fit. (The estimate is taken on the first frame; a dark ambient frame has too few
        # strong edges for it.)
        station = os.path.join(self.d, "station")
        code, _, err = run("render", "--scene", "station", "--seed", "2",
                           "--out", station)
        self.assertEqual(code, 0, err)
        frames = [os.path.join(station, n) for n in ("light1.png", "light2.png", "ambient.png")]
        out = os.path.join(self.d, "k1.png")
        code, stdout, err = run("enhance", *frames, "--estimate-k1", "--out", out, "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(stdout)
        self.assertLess(abs(d["k1"]), 0.01, d)
        self.assertGreaterEqual(d["k1_fit"]["chains"], 8)
        self.assertEqual(png_size(out), (2560, 1920))
        # --k1 and --estimate-k1 exclude each other; a frame without long edges has no estimate.
        code, _, err = run("enhance", *frames, "--estimate-k1", "--k1", "0.1", "--out", out + "2.png")
        self.assertEqual(code, 2, err)
        code, _, err = run("enhance", self.frames[0], self.frames[1], "--estimate-k1", "--out", out + "3.png")
        self.assertEqual(code, 2, err)
        self.assertEqual(len([l for l in err.splitlines() if l.strip()]), 1, err)
        self.assertFalse(os.path.exists(out + "2.png") or os.path.exists(out + "3.png"))

    def test_bad_input(self):
        other = os.path.join(self.d, "other")
        run("render", "--scene", "board", "--width", "200", "--height", "120", "--out", other)
        for args in ([self.frames[0], os.path.join(other, "ambient.png")],
                     [self.frames[0], os.path.join(self.d, "missing.png")],
                     [self.frames[0]]):
            code, out, err = run("enhance", *args, "--out", os.path.join(self.d, "x.png"))
            self.assertEqual(code, 2, err)
            self.assertEqual(out, "")
            self.assertEqual(len([l for l in err.splitlines() if l.strip()]), 1, err)
        code, _, _ = run("enhance", *self.frames, "--out", os.path.join(self.d, "x.jpg"))
        self.assertEqual(code, 2)
        self.assertFalse(os.path.exists(os.path.join(self.d, "x.png")))


if __name__ == "__main__":
    unittest.main(verbosity=2)
