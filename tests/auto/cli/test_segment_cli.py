#!/usr/bin/env python3
"""vigil-cli fcm and threshold (engine/segment) from outside: JSON keys, exit 2 with one line
on bad input, labels written only on success. Standard library only (PNGs built by hand)."""
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

CLI = sys.argv.pop(1) if len(sys.argv) > 1 else "vigil-cli"
METHODS = ["default", "huang", "intermodes", "isodata", "li", "maxentropy", "mean", "minerror",
           "minimum", "moments", "otsu", "percentile", "renyientropy", "shanbhag", "triangle", "yen"]


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def write_png(path, width, height, pixel, depth=8, colour=True):
    """pixel(x, y) -> (r, g, b) or grey value; depth 8 or 16."""
    channels = 3 if colour else 1
    rows = []
    for y in range(height):
        row = bytearray([0])
        for x in range(width):
            v = pixel(x, y)
            vals = v if colour else (v,)
            for c in vals:
                row += struct.pack(">H", c) if depth == 16 else bytes([c])
        rows.append(bytes(row))
    ctype = 2 if colour else 0

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, ctype, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(b"".join(rows))))
        f.write(chunk(b"IEND", b""))
    _ = channels


# Four flat colour blocks (RGB) with a little deterministic dither: 4 distinct regions.
BLOCKS = [(200, 40, 40), (40, 200, 40), (40, 40, 200), (220, 220, 60)]


def blocks(x, y):
    r, g, b = BLOCKS[(x // 40) % 2 + 2 * ((y // 30) % 2)]
    d = ((x * 7 + y * 13) % 5) - 2
    return (r + d, g - d, b + d)


class Segment(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.img = os.path.join(self.dir, "blocks.png")
        write_png(self.img, 80, 60, blocks)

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

    def test_fcm_finds_the_block_colours(self):
        labels = os.path.join(self.dir, "labels.png")
        code, out, err = run("fcm", self.img, "--clusters", "4", "--seed", "3", "--out", labels, "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        for key in ("clusters", "centres", "iterations", "objective", "ms"):
            self.assertIn(key, d)
        self.assertEqual(d["clusters"], 4)
        for r, g, b in BLOCKS:  # centres are BGR
            best = min(max(abs(c[0] - b), abs(c[1] - g), abs(c[2] - r)) for c in d["centres"])
            self.assertLess(best, 1.5, (r, g, b, d["centres"]))
        self.assertTrue(os.path.getsize(labels) > 0)
        with open(labels, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_fcm_auto_reports_every_candidate(self):
        code, out, err = run("fcm", self.img, "--clusters", "auto", "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        self.assertEqual(d["clusters"], 4)
        self.assertEqual([c["clusters"] for c in d["candidates"]], list(range(2, 11)))
        for c in d["candidates"]:
            self.assertIn("xie_beni", c)

    def test_fcm_is_deterministic(self):
        a = json.loads(run("fcm", self.img, "--clusters", "3", "--seed", "9", "--json")[1])
        b = json.loads(run("fcm", self.img, "--clusters", "3", "--seed", "9", "--json")[1])
        self.assertEqual(a["centres"], b["centres"])

    def test_fcm_bad_input(self):
        labels = os.path.join(self.dir, "never.png")
        self.assertBadInput("fcm", self.img, "--clusters", "0", "--out", labels, "--json")
        self.assertFalse(os.path.exists(labels))
        self.assertBadInput("fcm", self.img, "--clusters", "many", "--json")
        self.assertBadInput("fcm", self.img, "--clusters", "3", "--m", "1", "--json")
        self.assertBadInput("fcm", self.img, "--clusters", "3", "--eps", "0", "--json")
        self.assertBadInput("fcm", os.path.join(self.dir, "missing.png"), "--clusters", "3", "--json",
                            mentions="no such file")
        junk = os.path.join(self.dir, "junk.png")
        with open(junk, "wb") as f:
            f.write(b"not a png")
        self.assertBadInput("fcm", junk, "--clusters", "3", "--json")
        deep = os.path.join(self.dir, "deep.png")
        write_png(deep, 8, 8, lambda x, y: (x * 8000, y * 8000, 100), depth=16)
        self.assertBadInput("fcm", deep, "--clusters", "2", "--json", mentions="16-bit")
        one = os.path.join(self.dir, "one.png")
        write_png(one, 1, 1, lambda x, y: (1, 2, 3))
        self.assertBadInput("fcm", one, "--clusters", "2", "--out", labels, "--json", mentions="distinct")
        self.assertFalse(os.path.exists(labels))
        self.assertBadInput("fcm", self.img, "--clusters", "3", "--out", os.path.join(self.dir, "l.jpg"))

    def test_fcm_degenerate_images_are_sensible(self):
        one = os.path.join(self.dir, "one.png")
        write_png(one, 1, 1, lambda x, y: (1, 2, 3))
        code, out, err = run("fcm", one, "--clusters", "1", "--json")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["centres"], [[3, 2, 1]])
        flat = os.path.join(self.dir, "flat.png")
        write_png(flat, 20, 10, lambda x, y: (90, 90, 90))
        code, out, err = run("fcm", flat, "--clusters", "auto", "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        self.assertEqual(d["clusters"], 1)
        self.assertEqual(d["centres"], [[90, 90, 90]])

    def test_threshold_every_method(self):
        grey = os.path.join(self.dir, "grey.png")
        # Two populations: 40..49 on the left half, 200..209 on the right.
        write_png(grey, 100, 20, lambda x, y: (40 if x < 50 else 200) + (x + y) % 10, colour=False)
        for m in METHODS:
            code, out, err = run("threshold", grey, "--method", m, "--json")
            self.assertEqual(code, 0, f"{m}: {err}")
            d = json.loads(out)
            self.assertEqual(d["method"], m)
            self.assertTrue(0 <= d["threshold"] <= 255)
        d = json.loads(run("threshold", grey, "--method", "otsu", "--json")[1])
        self.assertTrue(49 <= d["threshold"] < 200, d)
        d = json.loads(run("threshold", self.img, "--method", "otsu", "--channel", "r", "--json")[1])
        self.assertTrue(40 <= d["threshold"] < 200, d)

    def test_threshold_bad_input(self):
        self.assertBadInput("threshold", self.img, "--method", "no-such-method", "--json", mentions="otsu")
        self.assertBadInput("threshold", os.path.join(self.dir, "missing.png"), "--method", "otsu", "--json")
        self.assertBadInput("threshold", self.img, "--method", "otsu", "--channel", "x", "--json")
        deep = os.path.join(self.dir, "deep.png")
        write_png(deep, 8, 8, lambda x, y: x * 8000, depth=16, colour=False)
        self.assertBadInput("threshold", deep, "--method", "otsu", "--json", mentions="8-bit")

    def test_segment_valleys_fixed_and_methods(self):
        grey = os.path.join(self.dir, "levels.png")
        # Three grey levels (50, 120, 200, +-4 dither) in vertical bands: two valleys.
        write_png(grey, 120, 40, lambda x, y: (50, 120, 200)[x // 40] + ((x * 7 + y * 3) % 9) - 4, colour=False)
        out_png = os.path.join(self.dir, "regions.png")
        code, out, err = run("segment", grey, "--threshold", "valleys", "--out", out_png, "--json")
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        self.assertEqual(len(d["peaks"]["grey"]), 3, d)
        t = d["thresholds"]["grey"]
        self.assertEqual(len(t), 2, d)
        self.assertTrue(54 < t[0] < 116 and 124 < t[1] < 196, d)
        self.assertEqual(d["regions"], 2)  # the two upper levels; the darkest is background
        with open(out_png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        d = json.loads(run("segment", grey, "--json")[1])  # thesis: t = 75 on grey
        self.assertEqual(d["thresholds"]["grey"], [75])
        self.assertEqual(d["regions"], 1)
        d = json.loads(run("segment", self.img, "--channels", "rgb", "--fixed", "110,80,80", "--json")[1])
        self.assertEqual(d["thresholds"], {"b": [80], "g": [80], "r": [110]})
        self.assertEqual(d["regions"], 4, d)  # 4 blocks, each its own above/below pattern
        d = json.loads(run("segment", self.img, "--channels", "rgb", "--threshold", "otsu", "--json")[1])
        self.assertEqual(sorted(d["thresholds"]), ["b", "g", "r"])

    def test_segment_bad_input(self):
        never = os.path.join(self.dir, "never.png")
        self.assertBadInput("segment", self.img, "--threshold", "no-such", "--out", never, "--json")
        self.assertBadInput("segment", self.img, "--fixed", "300", "--out", never, "--json")
        self.assertBadInput("segment", self.img, "--fixed", "a,b", "--json")
        self.assertBadInput("segment", self.img, "--channels", "rgb", "--fixed", "75", "--json")
        self.assertBadInput("segment", self.img, "--channels", "hsv", "--json")
        self.assertBadInput("segment", self.img, "--iterations", "-1", "--json")
        self.assertBadInput("segment", self.img, "--filter", "box", "--json")
        self.assertBadInput("segment", os.path.join(self.dir, "missing.png"), "--json", mentions="no such file")
        self.assertBadInput("segment", self.img, "--out", self.dir, "--json")
        grey = os.path.join(self.dir, "g.png")
        write_png(grey, 8, 8, lambda x, y: x * 30, colour=False)
        self.assertBadInput("segment", grey, "--channels", "rgb", "--out", never, "--json")
        deep = os.path.join(self.dir, "deep.png")
        write_png(deep, 8, 8, lambda x, y: x * 8000, depth=16, colour=False)
        self.assertBadInput("segment", deep, "--threshold", "valleys", "--json", mentions="8-bit")
        self.assertFalse(os.path.exists(never))
        one = os.path.join(self.dir, "one.png")
        write_png(one, 1, 1, lambda x, y: (1, 2, 3))
        code, out, err = run("segment", one, "--threshold", "valleys", "--channels", "rgb", "--json")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["regions"], 0)


if __name__ == "__main__":
    unittest.main()
