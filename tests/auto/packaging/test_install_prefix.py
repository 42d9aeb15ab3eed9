#!/usr/bin/env python3
"""test_install_prefix.py CMAKE BUILD_DIR BUILD_VIGIL_CLI: `cmake --install` into a scratch
prefix; the installed vigil-cli finds the object tree under <prefix>/share/vigil, still after
the whole prefix is moved (relocatable), and names what it looked for (exit 2, one line) once
the file is gone instead of falling back on the source tree. The build tree's own vigil-cli
finds the source's resources/. Standard library only."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

CMAKE, BUILD, BUILD_CLI = sys.argv[1:4]
del sys.argv[1:4]


def run(cli, *args):
    p = subprocess.run([cli, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


class InstallPrefix(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = cls.tmp.name
        cls.prefix = os.path.join(cls.root, "opt", "vigil")
        p = subprocess.run([CMAKE, "--install", BUILD, "--prefix", cls.prefix],
                           capture_output=True, text=True, timeout=120)
        assert p.returncode == 0, p.stdout + p.stderr
        scene = os.path.join(cls.root, "knife")
        code, _, err = run(BUILD_CLI, "render", "--scene", "knife", "--seed", "3", "--out", scene)
        assert code == 0, err
        truth = json.load(open(os.path.join(scene, "truth.json")))
        cls.args = []
        for k, light in enumerate(truth["lights"], 1):
            cls.args += ["--image", os.path.join(scene, f"light{k}.png"),
                         "--light", ",".join(f"{v:.6f}" for v in light["direction"])]
        cls.args += ["--ambient", os.path.join(scene, "ambient.png"),
                     "--roi", ",".join(str(v) for v in truth["roi"]), "--object-class", "--json"]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def object_class(self, cli):
        code, out, err = run(cli, "classify", *self.args)
        self.assertEqual(code, 0, err)
        return json.loads(out)["object"]["class"]

    def test_1_layout(self):
        for f in ["bin/vigil-cli", "share/vigil/object_tree.yml", "lib/udev/rules.d/50-vigil-usbrelay.rules",
                  "share/man/man1/vigil-cli.1.gz", "share/doc/vigil/copyright"]:
            self.assertTrue(os.path.exists(os.path.join(self.prefix, f)), f)

    def test_2_installed_and_moved_copies_find_the_tree(self):
        self.assertEqual(self.object_class(os.path.join(self.prefix, "bin", "vigil-cli")), "knife")
        moved = os.path.join(self.root, "elsewhere")
        shutil.move(self.prefix, moved)
        try:
            self.assertEqual(self.object_class(os.path.join(moved, "bin", "vigil-cli")), "knife")
        finally:
            shutil.move(moved, self.prefix)

    def test_3_build_tree_copy_finds_the_source_resources(self):
        self.assertEqual(self.object_class(BUILD_CLI), "knife")

    def test_4_missing_tree_is_named_not_taken_from_the_source(self):
        model = os.path.join(self.prefix, "share", "vigil", "object_tree.yml")
        os.rename(model, model + ".away")
        try:
            code, out, err = run(os.path.join(self.prefix, "bin", "vigil-cli"), "classify", *self.args)
        finally:
            os.rename(model + ".away", model)
        self.assertEqual(code, 2, err)
        self.assertEqual(out, "")
        lines = err.strip().splitlines()
        self.assertEqual(len(lines), 1, lines)
        self.assertIn("object_tree.yml", lines[0])
        self.assertIn(os.path.join(self.prefix, "share", "vigil"), lines[0])


if __name__ == "__main__":
    unittest.main(verbosity=2)
