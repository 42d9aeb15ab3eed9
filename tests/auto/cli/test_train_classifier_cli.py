#!/usr/bin/env python3
"""vigil-cli train-classifier from outside: the JSON (held-out accuracy, all five classes
rendered and trained), the same seed gives a byte-identical model, the samples CSV, the shipped
model (resources/object_tree.yml) loads and classifies simulated scenes of another seed than it
was trained on above the stated rates, shelters and dustbins included, and every bad input ->
exit 2, one line on stderr, nothing on stdout, no file. Standard library only."""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

CLI = sys.argv.pop(1) if len(sys.argv) > 1 else "vigil-cli"
SHIPPED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "resources",
                       "object_tree.yml")
# The shipped model on scenes of seed 2 (it was trained on seed 1): see resources/README.md.
# Measured 0.94 on 108 samples, each class 0.92-1.0.
SHIPPED_MIN_ACCURACY = 0.88
# ... and per class (recall: the share of the class's samples given their own class; 16 to 32
# samples a class, one miss costs 3-6 %).
SHIPPED_MIN_RECALL = {"bench": 0.8, "shelter": 0.8, "dustbin": 0.8, "knife": 0.85, "umbrella": 0.85}
CLASSES = ["bench", "dustbin", "knife", "shelter", "umbrella"]


def run(*args, timeout=600):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


class TrainClassifierCli(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def test_trains_reproducibly_with_a_held_out_score(self):
        a, b = os.path.join(self.tmp.name, "a.yml"), os.path.join(self.tmp.name, "b.yml")
        table = os.path.join(self.tmp.name, "samples.csv")
        code, out, err = run("train-classifier", "--out", a, "--seed", "5", "--count", "4", "--json",
                             "--samples-csv", table)
        self.assertEqual(code, 0, err)
        v = json.loads(out)
        self.assertTrue(0.0 <= v["held_out_accuracy"] <= 1.0)
        self.assertGreater(v["held_out"], 0)
        self.assertEqual(v["classes_not_rendered"], [])
        self.assertEqual(v["scenes"]["furniture"], 12)
        self.assertEqual(sorted(v["per_class"]), CLASSES)
        for name in CLASSES:
            self.assertGreater(v["per_class"][name]["train"], 0, name)
            self.assertGreater(v["per_class"][name]["held_out"], 0, name)
        # Sizes measured in metres: a shelter is larger than a bench, a bench than a dustbin,
        # and a dustbin wider than a folded umbrella.
        m = v["feature_medians_calibrated"]
        self.assertGreater(m["shelter"]["length_m"], m["bench"]["length_m"])
        self.assertGreater(m["bench"]["length_m"], m["dustbin"]["length_m"])
        self.assertGreater(m["dustbin"]["width_m"], 3 * m["umbrella"]["width_m"])
        with open(table, newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), v["samples"])
        self.assertEqual(sorted({r["class"] for r in rows}), CLASSES)
        self.assertEqual({r["scene"] for r in rows if r["class"] in ("shelter", "dustbin")}, {"furniture"})
        held = [r for r in rows if r["part"] == "held_out"]
        self.assertEqual(len(held), v["held_out"])
        self.assertAlmostEqual(sum(r["class"] == r["predicted"] for r in held) / len(held),
                               v["held_out_accuracy"])
        self.assertEqual({r["length_m"] for r in rows if r["calibrated"] == "0"}, {"-1"})
        code, _, err = run("train-classifier", "--out", b, "--seed", "5", "--count", "4")
        self.assertEqual(code, 0, err)
        with open(a, "rb") as fa, open(b, "rb") as fb:
            self.assertEqual(fa.read(), fb.read())

    def test_shipped_model_on_held_out_scenes(self):
        self.assertTrue(os.path.exists(SHIPPED), SHIPPED)
        code, out, err = run("train-classifier", "--evaluate", SHIPPED, "--seed", "2", "--count", "8",
                             "--json")
        self.assertEqual(code, 0, err)
        v = json.loads(out)
        print("shipped model, seed 2:", v["accuracy"], v["confusion"], file=sys.stderr)
        self.assertGreaterEqual(v["samples"], 80)
        self.assertGreaterEqual(v["accuracy"], SHIPPED_MIN_ACCURACY)
        for name, least in SHIPPED_MIN_RECALL.items():
            row = v["confusion"][name]
            recall = row.get(name, 0) / sum(row.values())
            self.assertGreaterEqual(recall, least, f"{name}: {row}")

    def test_bad_input(self):
        model = os.path.join(self.tmp.name, "m.yml")
        junk = os.path.join(self.tmp.name, "junk.yml")
        with open(junk, "w") as f:
            f.write("%YAML:1.0\n---\nformat: other\n")
        cases = ((["--out", model, "--count", "0"], "--count"),
                 (["--out", model, "--seed", "-1"], "--seed"),
                 (["--out", model, "--max-depth", "99"], "--max-depth"),
                 ([], "--out"),
                 (["--out", model, "--evaluate", junk], "either"),
                 (["--evaluate", os.path.join(self.tmp.name, "none.yml")], "model file"),
                 (["--evaluate", junk], "not a Vigil object tree"),
                 (["--out", os.path.join(self.tmp.name, "no", "dir", "m.yml"), "--count", "4"], "cannot write"),
                 (["--out", model, "--samples-csv", os.path.join(self.tmp.name, "no", "s.csv")], "samples file"))
        for args, mention in cases:
            code, out, err = run("train-classifier", *args, "--json")
            self.assertEqual(code, 2, f"{args}: {err}")
            self.assertEqual(out, "")
            lines = [l for l in err.splitlines() if l.strip()]
            self.assertEqual(len(lines), 1, lines)
            self.assertIn(mention, lines[0])
        self.assertFalse(os.path.exists(model))


if __name__ == "__main__":
    unittest.main()
