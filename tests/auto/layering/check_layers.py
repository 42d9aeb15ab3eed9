#!/usr/bin/env python3
"""The layers of DESIGN.md, checked on the sources: engine knows no Qt and nothing above it;
hw knows no Qt and no widgets; widgets do not include the app; libusb only in hw/."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
include = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
rules = {
    "engine": [(r"^Q[A-Za-z]+$|^Qt[A-Za-z]*/", "Qt"), (r"^vigil/(hw|widgets|app)/", "an upper layer"),
               (r"libusb", "libusb")],
    "hw": [(r"^Q[A-Za-z]+$|^Qt[A-Za-z]*/", "Qt"), (r"^vigil/(widgets|app)/", "an upper layer")],
    "widgets": [(r"^vigil/app/", "the app"), (r"libusb", "libusb")],
}
problems = []
for layer, checks in rules.items():
    for path in sorted((root / layer).rglob("*")):
        if path.suffix not in (".h", ".hpp", ".cpp", ".cc"):
            continue
        for header in include.findall(path.read_text(errors="replace")):
            for pattern, what in checks:
                if re.search(pattern, header):
                    problems.append(f"{path.relative_to(root)} includes {header} ({what} in {layer}/)")
for p in problems:
    print(p)
print(f"layering: {len(problems)} violations")
sys.exit(1 if problems else 0)
