#!/usr/bin/env python3
"""The layers of DESIGN.md, checked on the build as configured: the include paths that CMake
gives each translation unit (compile_commands.json) are what its targets link, so a layer
that links an upper one, Qt where none may be, or libusb outside hw/ shows here even when no
header names it yet. Arguments: the source folder and compile_commands.json."""
import json
import pathlib
import re
import shlex
import sys

root = pathlib.Path(sys.argv[1]).resolve()
commands = json.loads(pathlib.Path(sys.argv[2]).read_text())

QT = re.compile(r"/qt6(/|$)|/Qt6?[A-Za-z]*(/|$)")
LIBUSB = re.compile(r"libusb")


def layer_of(path):
    try:
        rel = path.resolve().relative_to(root)
    except ValueError:
        return None, None
    parts = rel.parts
    if not parts or parts[0] not in ("engine", "hw", "widgets", "app"):
        return None, rel
    return parts[0], rel


def include_dirs(entry):
    args = entry.get("arguments") or shlex.split(entry["command"])
    dirs = []
    i = 0
    while i < len(args):
        a = args[i]
        for flag in ("-I", "-isystem", "-iquote"):
            if a == flag and i + 1 < len(args):
                dirs.append(args[i + 1])
                i += 1
                break
            if a.startswith(flag) and len(a) > len(flag):
                dirs.append(a[len(flag):])
                break
        i += 1
    base = pathlib.Path(entry["directory"])
    return [(base / d).resolve() for d in dirs]


# A layer, and the folders of the source tree it must never see.
forbidden = {
    "engine": ["hw", "widgets", "app"],
    "hw": ["widgets", "app"],
    "widgets": ["app"],
}
problems = []
checked = 0
for entry in commands:
    src = pathlib.Path(entry["directory"]) / entry["file"]
    layer, rel = layer_of(src)
    if layer is None:
        continue
    checked += 1
    for d in include_dirs(entry):
        dl, drel = layer_of(d)
        if layer in forbidden and dl in forbidden[layer]:
            problems.append(f"{rel} is compiled with {drel}/ on its include path ({dl} above {layer})")
        if layer in ("engine", "hw") and QT.search(str(d)):
            problems.append(f"{rel} is compiled with Qt's {d} on its include path (Qt in {layer}/)")
        # PCL's io module exports libusb's include path (its OpenNI grabbers) to engine/planes,
        # PCL's only user; check_layers.py still forbids including libusb there.
        if layer != "hw" and LIBUSB.search(str(d)) and rel.parts[:2] != ("engine", "planes"):
            problems.append(f"{rel} is compiled with libusb's {d} on its include path (libusb outside hw/)")
        # The operator's workstation (vigil_gui: app/gui/*.cpp and its rooms station/,
        # analysis/, window/), the review and what both roles read (station_files/) do not
        # build on the technician's screens; main.cpp and login/ wire the roles together and
        # may. A new folder of app/gui is checked too until it is named here.
        if rel.parts[:2] == ("app", "gui") and rel.name != "main.cpp" \
                and (len(rel.parts) == 3 or rel.parts[2] not in ("commissioning", "login")) \
                and drel is not None and drel.parts[:3] == ("app", "gui", "commissioning"):
            problems.append(f"{rel} is compiled with {drel}/ on its include path (operator on technician)")
for p in sorted(set(problems)):
    print(p)
print(f"layering (include paths of {checked} translation units): {len(set(problems))} violations")
sys.exit(1 if problems or checked == 0 else 0)
