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
    "widgets": [(r"libusb", "libusb")],
}
# The app's headers are included by their own names ("main_window.h"), not under vigil/:
# a widget including a header that exists only in app/ includes the app.
app_headers = {p.name for p in (root / "app").rglob("*.h")}
widget_headers = {p.name for p in (root / "widgets").rglob("*.h")}
problems = []
for layer, checks in rules.items():
    for path in sorted((root / layer).rglob("*")):
        if path.suffix not in (".h", ".hpp", ".cpp", ".cc"):
            continue
        for header in include.findall(path.read_text(errors="replace")):
            for pattern, what in checks:
                if re.search(pattern, header):
                    problems.append(f"{path.relative_to(root)} includes {header} ({what} in {layer}/)")
for path in sorted((root / "widgets").rglob("*")):
    if path.suffix not in (".h", ".hpp", ".cpp", ".cc"):
        continue
    for header in include.findall(path.read_text(errors="replace")):
        name = header.rsplit("/", 1)[-1]
        if name in app_headers and name not in widget_headers:
            problems.append(f"{path.relative_to(root)} includes {header} (the app in widgets/)")
for p in problems:
    print(p)
print(f"layering: {len(problems)} violations")
sys.exit(1 if problems else 0)
