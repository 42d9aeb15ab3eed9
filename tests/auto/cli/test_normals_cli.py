#!/usr/bin/env python3
"""vigil-cli normals / classify / ps-eval from outside (DESIGN.md contract): the files and JSON
keys, 16-bit and colour inputs, and every bad input -> exit 2, one line on stderr, nothing on
stdout, no files written. Standard library only."""
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

CLI = sys.argv.pop(1) if len(sys.argv) > 1 else "vigil-cli"


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def write_png(path, width, height, rows, bit_depth=8, colour_type=0):
    """rows: list of bytes per row (already packed, big-endian for 16-bit)."""
    raw = b"".join(b"\x00" + r for r in rows)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def sphere_value(x, y, w, h, light):
    """Lambertian hemisphere on a frontal background, grey in [0, 1]."""
    r = min(w, h) * 0.4
    u, v = (x - (w - 1) / 2) / r, -(y - (h - 1) / 2) / r
    q = u * u + v * v
    n = (u, v, (1 - q) ** 0.5) if q < 1 else (0.0, 0.0, 1.0)
    norm = sum(c * c for c in light) ** 0.5
    return 0.1 + 0.7 * max(0.0, sum(a * b / norm for a, b in zip(n, light)))


LIGHTS = [(-0.5, 0.0, 0.866), (0.5, 0.0, 0.866), (0.0, 0.5, 0.866)]


def make_set(folder, w=48, h=40, bits=8, colour=False, lights=LIGHTS):
    paths = []
    for k, l in enumerate(lights):
        rows = []
        for y in range(h):
            row = bytearray()
            for x in range(w):
                v = sphere_value(x, y, w, h, l)
                if bits == 16:
                    row += struct.pack(">H", int(round(v * 65535)))
                else:
                    row += bytes([int(round(v * 255))] * (3 if colour else 1))
            rows.append(bytes(row))
        p = os.path.join(folder, f"l{k + 1}_{w}x{h}_{bits}{'c' if colour else ''}.png")
        write_png(p, w, h, rows, bits, 2 if colour else 0)
        paths.append(p)
    amb_rows = [bytes([int(round(0.1 * 255))] * w * (3 if colour else 1)) for _ in range(h)] if bits == 8 else \
        [struct.pack(">H", int(round(0.1 * 65535))) * w for _ in range(h)]
    amb = os.path.join(folder, f"amb_{w}x{h}_{bits}{'c' if colour else ''}.png")
    write_png(amb, w, h, amb_rows, bits, 2 if colour else 0)
    return paths, amb


def light_args(paths, lights):
    args = []
    for p, l in zip(paths, lights):
        args += ["--image", p, "--light=" + ",".join(str(c) for c in l)]
    return args


def tiff_size(path):
    with open(path, "rb") as f:
        data = f.read()
    little = data[:2] == b"II"
    fmt = "<" if little else ">"
    (offset,) = struct.unpack(fmt + "I", data[4:8])
    (count,) = struct.unpack(fmt + "H", data[offset:offset + 2])
    tags = {}
    for i in range(count):
        e = data[offset + 2 + 12 * i: offset + 14 + 12 * i]
        tag, typ, _n = struct.unpack(fmt + "HHI", e[:8])
        val = struct.unpack(fmt + ("H" if typ == 3 else "I"), e[8:10] if typ == 3 else e[8:12])[0]
        tags[tag] = val
    return tags[256], tags[257], tags.get(258), tags.get(339)  # width, height, bits, format


class NormalsCli(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def assertBadInput(self, *args, mentions=None, out_dir=None):
        code, out, err = run(*args)
        self.assertEqual(code, 2, f"{args}: exit {code}, stderr {err!r}")
        self.assertEqual(out, "", f"{args}: stdout must stay empty")
        lines = [l for l in err.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, f"{args}: want one line, got {lines!r}")
        if mentions:
            self.assertIn(mentions, lines[0])
        if out_dir:
            self.assertFalse(os.path.exists(out_dir), f"{out_dir} must not be created on bad input")
        return lines[0]

    def test_two_lights_write_every_file_and_json(self):
        paths, amb = make_set(self.dir)
        out = os.path.join(self.dir, "n2")
        code, stdout, err = run("normals", *light_args(paths[:2], LIGHTS[:2]), "--ambient", amb,
                                "--out", out, "--json")
        self.assertEqual(code, 0, err)
        summary = json.loads(stdout)
        self.assertIn("valid_fraction", summary)
        self.assertIn("ms", summary)
        self.assertTrue(0.5 < summary["valid_fraction"] <= 1.0, summary)
        self.assertEqual(sorted(os.listdir(out)),
                         ["albedo.tiff", "mask.png", "normals.png", "nx.tiff", "nz.tiff"])
        w, h, bits, fmt = tiff_size(os.path.join(out, "nx.tiff"))
        self.assertEqual((w, h, bits, fmt), (48, 40, 32, 3))  # float32 samples

    def test_two_lights_complete_attached_shadows_and_say_so(self):
        # The sphere's rims beyond 60 degrees lie in one light's attached shadow.
        paths, amb = make_set(self.dir)
        summaries = {}
        for flag in ([], ["--no-completion"]):
            out = os.path.join(self.dir, "c" + str(len(flag)))
            code, stdout, err = run("normals", *light_args(paths[:2], LIGHTS[:2]), "--ambient", amb,
                                    "--out", out, "--json", *flag)
            self.assertEqual(code, 0, err)
            summaries[bool(flag)] = json.loads(stdout)
        on, off = summaries[False], summaries[True]
        self.assertTrue(on["shadow_completion"])
        self.assertGreater(on["completed_fraction"], 0.0)
        self.assertAlmostEqual(on["covered_fraction"], on["valid_fraction"] + on["completed_fraction"])
        self.assertFalse(off["shadow_completion"])
        self.assertEqual(off["completed_fraction"], 0.0)
        self.assertEqual(on["valid_fraction"], off["valid_fraction"])

    def test_three_lights_add_ny(self):
        paths, amb = make_set(self.dir)
        out = os.path.join(self.dir, "n3")
        code, stdout, err = run("normals", *light_args(paths, LIGHTS), "--ambient", amb, "--out", out, "--json")
        self.assertEqual(code, 0, err)
        self.assertIn("ny.tiff", os.listdir(out))

    def test_sixteen_bit_and_colour_inputs_are_accepted(self):
        for bits, colour in ((16, False), (8, True)):
            paths, amb = make_set(self.dir, bits=bits, colour=colour)
            out = os.path.join(self.dir, f"n_{bits}_{colour}")
            code, stdout, err = run("normals", *light_args(paths[:2], LIGHTS[:2]), "--ambient", amb,
                                    "--out", out, "--json")
            self.assertEqual(code, 0, err)
            self.assertGreater(json.loads(stdout)["valid_fraction"], 0.5)

    def test_near_light_positions(self):
        paths, amb = make_set(self.dir)
        out = os.path.join(self.dir, "near")
        code, stdout, err = run("normals", "--image", paths[0], "--light", "pos:-0.76,0,0", "--image",
                                paths[1], "--light", "pos:0.76,0,0", "--ambient", amb, "--distance",
                                "1.95", "--out", out, "--json")
        self.assertEqual(code, 0, err)

    def test_bad_input(self):
        paths, amb = make_set(self.dir)
        small, small_amb = make_set(self.dir, w=24, h=20)
        out = os.path.join(self.dir, "never")
        two = light_args(paths[:2], LIGHTS[:2])
        self.assertBadInput("normals", "--image", paths[0], "--light", "-0.5,0,0.866", "--image", small[1],
                            "--light", "0.5,0,0.866", "--out", out, mentions="light 2 image is 24×20 but light 1 image is 48×40",
                            out_dir=out)
        self.assertBadInput("normals", *two, "--ambient", small_amb, "--out", out,
                            mentions="ambient image is 24×20", out_dir=out)
        self.assertBadInput("normals", *two, "--ambient", os.path.join(self.dir, "missing.png"), "--out", out,
                            mentions="does not exist", out_dir=out)
        corrupt = os.path.join(self.dir, "corrupt.png")
        with open(corrupt, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n this is not an image")
        self.assertBadInput("normals", "--image", corrupt, "--light", "-0.5,0,0.866", "--image", paths[1],
                            "--light", "0.5,0,0.866", "--out", out, mentions="cannot be read", out_dir=out)
        self.assertBadInput("normals", "--image", paths[0], "--light", "0,0,0", "--image", paths[1],
                            "--light", "0.5,0,0.866", "--out", out, mentions="zero vector", out_dir=out)
        self.assertBadInput("normals", "--image", paths[0], "--light", "1,0,1", "--image", paths[1],
                            "--light", "2,0,2", "--out", out, mentions="colinear", out_dir=out)
        self.assertBadInput("normals", *two, "--image", paths[2], "--out", out,
                            mentions="3 images but 2 lights", out_dir=out)
        self.assertBadInput("normals", "--image", paths[0], "--light", "0,0,1", "--out", out,
                            mentions="at least 2 images", out_dir=out)
        self.assertBadInput("normals", *light_args(paths, [(-1, 0, 1), (0, 0, 1), (1, 0, 1)]), "--out", out,
                            mentions="coplanar", out_dir=out)
        self.assertBadInput("normals", "--image", paths[0], "--light", "1,2", "--image", paths[1],
                            "--light", "0.5,0,0.866", "--out", out, mentions="\"1,2\"", out_dir=out)

    def test_failed_run_leaves_an_existing_folder_untouched(self):
        paths, amb = make_set(self.dir)
        out = os.path.join(self.dir, "existing")
        os.makedirs(out)
        with open(os.path.join(out, "keep.txt"), "w") as f:
            f.write("x")
        self.assertBadInput("normals", "--image", paths[0], "--light", "1,0,1", "--image", paths[1],
                            "--light", "2,0,2", "--out", out)
        self.assertEqual(os.listdir(out), ["keep.txt"])


class ClassifyCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.scene = os.path.join(cls.tmp.name, "knife")
        code, _, err = run("render", "--scene", "knife", "--seed", "4", "--width", "640", "--height", "480",
                           "--out", cls.scene)
        assert code == 0, err
        truth = json.load(open(os.path.join(cls.scene, "truth.json")))
        cls.args = []
        for k, light in enumerate(truth["lights"]):
            cls.args += ["--image", os.path.join(cls.scene, f"light{k + 1}.png"),
                         "--light=" + ",".join(str(c) for c in light["direction"])]
        cls.args += ["--ambient", os.path.join(cls.scene, "ambient.png")]
        x, y, w, h = truth["roi"]
        m = 0.15
        cls.roi = f"{int(x - m * w)},{int(y - m * h)},{int(w * (1 + 2 * m))},{int(h * (1 + 2 * m))}"

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_vertical_knife_json(self):
        code, out, err = run("classify", *self.args, "--roi", self.roi, "--json")
        self.assertEqual(code, 0, err)
        v = json.loads(out)
        for key in ("shape", "verdict", "confidence", "distances", "valid_fraction", "reason"):
            self.assertIn(key, v)
        self.assertEqual(v["verdict"], "knife")
        self.assertEqual(v["shape"], "cuboid")
        self.assertEqual(sorted(v["distances"]), ["cuboid", "half-cylinder", "prism"])
        self.assertTrue(0.0 <= v["confidence"] <= 1.0)
        # The solve policy, as normals and ps-eval: attached shadows completed, and said so.
        self.assertTrue(v["shadow_completion"])
        self.assertTrue(0.0 <= v["completed_fraction"] <= 1.0)

    def test_profile_across_the_item(self):
        code, out, err = run("classify", *self.args, "--roi", self.roi, "--json")
        self.assertEqual(code, 0, err)
        p = json.loads(out)["profile"]
        n = len(p["offset"])
        self.assertGreaterEqual(n, 10)
        self.assertEqual(p["offset"], sorted(p["offset"]))
        self.assertTrue(all(-1.0 <= t <= 1.0 for t in p["offset"]))
        self.assertEqual(len(p["measured_nx"]), n)
        self.assertEqual(len(p["measured_nz"]), n)
        self.assertEqual(sorted(p["templates"]), ["cuboid", "half-cylinder", "prism"])
        for t in p["templates"].values():
            self.assertEqual(len(t["nx"]), n)
            self.assertEqual(len(t["nz"]), n)
        # A flat blade: the measured profile is nearer the cuboid's than the half-cylinder's.
        def dist(name):
            t = p["templates"][name]
            return sum(((a - b) ** 2 + (c - d) ** 2) ** 0.5 for a, b, c, d in
                       zip(t["nx"], p["measured_nx"], t["nz"], p["measured_nz"])) / n
        self.assertLess(dist("cuboid"), dist("half-cylinder"))

    def test_object_class_from_the_shipped_tree(self):
        model = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                             "resources", "object_tree.yml")
        code, out, err = run("classify", *self.args, "--roi", self.roi, "--model", model, "--json")
        self.assertEqual(code, 0, err)
        o = json.loads(out)["object"]
        self.assertEqual(o["class"], "knife")
        self.assertTrue(0.0 < o["confidence"] <= 1.0)
        self.assertTrue(o["abnormal_behaviour"])
        junk = os.path.join(self.tmp.name, "junk.yml")
        with open(junk, "w") as f:
            f.write("%YAML:1.0\n---\nformat: other\n")
        for bad in (junk, os.path.join(self.tmp.name, "none.yml")):
            code, out, err = run("classify", *self.args, "--roi", self.roi, "--model", bad, "--json")
            self.assertEqual(code, 2, err)
            self.assertEqual(out, "")
            self.assertEqual(len([l for l in err.splitlines() if l.strip()]), 1, err)

    def test_bad_rectangles(self):
        for roi, mention in (("630,470,20,20", "not inside"), ("-5,10,40,40", "not inside"),
                             ("10,10,7,40", "at least 8×8"), ("1,2,3", "x,y,w,h")):
            code, out, err = run("classify", *self.args, "--roi", roi, "--json")
            self.assertEqual(code, 2, f"{roi}: {err}")
            self.assertEqual(out, "")
            lines = [l for l in err.splitlines() if l.strip()]
            self.assertEqual(len(lines), 1, lines)
            self.assertIn(mention, lines[0])


if __name__ == "__main__":
    unittest.main()
