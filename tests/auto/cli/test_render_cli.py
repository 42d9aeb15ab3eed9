#!/usr/bin/env python3
"""vigil-cli render and the general contract (DESIGN.md): exit 0/2/1, one line on stderr for
bad input, nothing on stdout then, no partial files. Standard library only."""
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest

CLI = sys.argv.pop(1) if len(sys.argv) > 1 else "vigil-cli"


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", head[16:24])


class Contract(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def assertBadInput(self, *args, mentions=None):
        code, out, err = run(*args)
        self.assertEqual(code, 2, f"{args}: exit {code}, stderr {err!r}")
        self.assertEqual(out, "", f"{args}: stdout must stay empty")
        lines = [l for l in err.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, f"{args}: want one line, got {lines!r}")
        if mentions:
            self.assertIn(mentions, lines[0])
        return lines[0]

    def test_help_and_version(self):
        code, out, _ = run("--help")
        self.assertEqual(code, 0)
        self.assertIn("render", out)
        code, out, _ = run("--version")
        self.assertEqual(code, 0)
        self.assertRegex(out, r"vigil-cli \d+\.\d+\.\d+")
        code, out, _ = run("render", "--help")
        self.assertEqual(code, 0)
        self.assertIn("--scene", out)

    def test_render_writes_every_file(self):
        out = os.path.join(self.dir, "knife")
        code, stdout, err = run("render", "--scene", "knife", "--seed", "3", "--width", "320",
                                "--height", "240", "--out", out, "--json")
        self.assertEqual(code, 0, err)
        summary = json.loads(stdout)
        self.assertEqual(summary["scene"], "knife")
        for f in ("ambient.png", "light1.png", "light2.png", "gt_normals.tiff", "gt_mask.png",
                  "truth.json"):
            self.assertTrue(os.path.getsize(os.path.join(out, f)) > 0, f)
        self.assertEqual(png_size(os.path.join(out, "light1.png")), (320, 240))
        truth = json.load(open(os.path.join(out, "truth.json")))
        for key in ("scene", "seed", "width", "height", "K", "lights", "roi", "label", "angle", "vps"):
            self.assertIn(key, truth)
        self.assertEqual(truth["label"], "knife")
        self.assertEqual((truth["width"], truth["height"]), (320, 240))
        self.assertEqual(len(truth["lights"]), 2)
        for light in truth["lights"]:
            d = light["direction"]
            self.assertAlmostEqual(sum(v * v for v in d), 1.0, places=9)
        x, y, w, h = truth["roi"]
        self.assertTrue(0 <= x and 0 <= y and x + w <= 320 and y + h <= 240)
        self.assertEqual([f for f in os.listdir(out) if f.startswith(".")], [], "no staging left")

    def test_station_has_three_vanishing_points_and_lights(self):
        out = os.path.join(self.dir, "st")
        code, _, err = run("render", "--scene", "station", "--width", "320", "--height", "240",
                           "--lights", "4", "--out", out)
        self.assertEqual(code, 0, err)
        truth = json.load(open(os.path.join(out, "truth.json")))
        self.assertEqual(sorted(v["label"] for v in truth["vps"]), ["horizontal", "tracks", "vertical"])
        self.assertTrue(all(v["w"] in (0, 1) for v in truth["vps"]))
        self.assertEqual(len(truth["lights"]), 4)
        self.assertTrue(all(l["position"] is not None for l in truth["lights"]), "station: near lights")
        for k in range(1, 5):
            self.assertTrue(os.path.exists(os.path.join(out, f"light{k}.png")))

    def test_bad_input_exits_2_with_one_line_and_no_files(self):
        out = os.path.join(self.dir, "none")
        self.assertBadInput("render", "--scene", "garden", "--out", out, mentions="garden")
        self.assertBadInput("render", "--scene", "board", "--seed", "-1", "--out", out, mentions="seed")
        self.assertBadInput("render", "--scene", "board", "--seed", "abc", "--out", out)
        self.assertBadInput("render", "--scene", "board", "--out", out, "--no-such-flag")
        self.assertBadInput("render", "--scene", "board")  # no --out
        self.assertBadInput("render", "--scene", "board", "--lights", "1", "--out", out)
        self.assertBadInput("render", "--scene", "board", "--width", "0", "--out", out)
        self.assertBadInput("render", "--scene", "board", "--light-model", "laser", "--out", out)
        self.assertBadInput("no-such-command")
        self.assertBadInput("no-such-command", "--help")
        self.assertBadInput()
        self.assertFalse(os.path.exists(out), "bad input must not create the output folder")

    def test_unwritable_output_folder(self):
        blocker = os.path.join(self.dir, "file")
        open(blocker, "w").write("x")
        self.assertBadInput("render", "--scene", "board", "--width", "64", "--height", "48",
                            "--out", os.path.join(blocker, "sub"))
        self.assertBadInput("render", "--scene", "board", "--width", "64", "--height", "48",
                            "--out", blocker)
        self.assertEqual(os.listdir(self.dir), ["file"])

    def test_existing_folder_keeps_other_files(self):
        out = os.path.join(self.dir, "keep")
        os.mkdir(out)
        open(os.path.join(out, "notes.txt"), "w").write("mine")
        code, _, err = run("render", "--scene", "board", "--width", "64", "--height", "48", "--out", out)
        self.assertEqual(code, 0, err)
        self.assertEqual(open(os.path.join(out, "notes.txt")).read(), "mine")


if __name__ == "__main__":
    unittest.main(verbosity=2)
