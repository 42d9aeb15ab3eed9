#!/usr/bin/env python3
"""The house rule on size (issue 13): no source file of the project over 600 lines, so that
every file can be read in one sitting. Checks the C++, Python and shell sources under app/,
engine/, hw/, widgets/ and tests/ and names each file over the limit with its length."""
import pathlib
import sys

LIMIT = 600
FOLDERS = ("app", "engine", "hw", "widgets", "tests")
SUFFIXES = (".cpp", ".cc", ".h", ".hpp", ".py", ".sh")

root = pathlib.Path(sys.argv[1])
missing = [f for f in FOLDERS if not (root / f).is_dir()]
if missing:
    print(f"file sizes: {root} has no {', '.join(missing)} folder")
    sys.exit(2)
checked = 0
problems = []
for folder in FOLDERS:
    for path in sorted((root / folder).rglob("*")):
        if path.suffix not in SUFFIXES or not path.is_file():
            continue
        checked += 1
        lines = len(path.read_text(errors="replace").splitlines())
        if lines > LIMIT:
            problems.append(f"{path.relative_to(root)}: {lines} lines (at most {LIMIT})")
for p in problems:
    print(p)
print(f"file sizes: {checked} files checked, {len(problems)} over {LIMIT} lines")
sys.exit(1 if problems else 0)
