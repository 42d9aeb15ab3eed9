#!/usr/bin/env bash
# Writes the fuzz seed corpora (tests/fuzz/corpus/<target>/) from files the project itself
# writes, kept small: vigil-cli for zones files, PLY clouds, renders and incident logs and
# evidence files; vigil-fuzz-seeds for the rest. Run from a release build:
#   tests/fuzz/make_seeds.sh [build/release]
# Inputs of fixed crashes (crash-*, leak-*, timeout-*) in the corpus folders are kept.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
cli=$build/app/vigil-cli
corpus=tests/fuzz/corpus
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$build/tests/fuzz/vigil-fuzz-seeds" "$corpus"

# Station files as `station init` writes them (the commissioning window writes the same
# format), and one of them turned into a real station's: USB camera, relay board, depth folder.
mkdir -p $corpus/station_file
rm -f $corpus/station_file/station_*.json
"$cli" station init --sim --out $corpus/station_file/station_3_cameras.json >/dev/null
"$cli" station init --sim --uncalibrated --cameras 1 --seed 4 --out $corpus/station_file/station_uncalibrated.json >/dev/null
python3 - "$corpus/station_file" <<'PY'
import json, sys
folder = sys.argv[1]
station = json.load(open(folder + "/station_3_cameras.json"))
camera = station["cameras"][0]
camera["source"] = {"kind": "usb", "usb_index": 0, "fps": 15.0}
camera["lights"] = {"kind": "dcttech", "serial": "QWERT", "relays": [1, 2]}
camera["depth"] = {"kind": "folder", "path": "depth", "fps": 15.0, "loop": True,
                   "intrinsics": {"fx": 365.0, "fy": 365.0, "cx": 255.5, "cy": 211.5, "width": 512, "height": 424}}
station["cameras"] = [camera]
json.dump(station, open(folder + "/station_usb_relays_depth.json", "w"), indent=2, sort_keys=True)
PY

# Zones files as `zones init` writes them for the simulated station (the commissioning
# window writes the same format).
mkdir -p $corpus/zones_file
"$cli" zones init --source sim --width 64 --height 48 --clusters 4 --out $corpus/zones_file/station_64x48.json >/dev/null
"$cli" zones init --source sim --seed 3 --width 80 --height 60 --clusters 3 --out $corpus/zones_file/station_80x60.json >/dev/null

# PLY as `planes --out` writes it, from the depth seed.
mkdir -p $corpus/ply_cloud
tail -c +16 $corpus/depth_png/board_24x16 >"$work/depth.png"
"$cli" planes "$work/depth.png" --intrinsics 24,24,11.5,7.5 --min-inliers 5 --out $corpus/ply_cloud/board_planes.ply >/dev/null
python3 - "$corpus/ply_cloud" <<'PY'
# The same cloud as binary little-endian PLY (what depth sensors' tools write).
import struct, sys
lines = open(sys.argv[1] + "/board_planes.ply").read().splitlines()
end = lines.index("end_header")
rows = [l.split() for l in lines[end + 1:] if l.strip()]
head = "ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\nend_header\n" % len(rows)
with open(sys.argv[1] + "/board_binary.ply", "wb") as f:
    f.write(head.encode())
    for r in rows:
        f.write(struct.pack("<3f", *map(float, r[:3])))
PY

# A photometric set as `render` writes it: the lights' directions, two lit frames, ambient.
"$cli" render --scene board --width 24 --height 16 --out "$work/board" >/dev/null
python3 - "$work/board" "$corpus/photometric_set" <<'PY'
import json, os, sys
src, out = sys.argv[1], sys.argv[2]
truth = json.load(open(src + "/truth.json"))
specs = "\n".join(",".join("%.6f" % c for c in l["direction"]) for l in truth["lights"])
near = "\n".join("pos:" + ",".join("%.4f" % c for c in l["position"]) for l in truth["lights"] if l["position"])
sep = b"\n--next-file--\n"
frames = [open(src + "/light%d.png" % (k + 1), "rb").read() for k in range(len(truth["lights"]))]
ambient = open(src + "/ambient.png", "rb").read()
os.makedirs(out, exist_ok=True)
open(out + "/board_distant", "wb").write(sep.join([specs.encode()] + frames + [ambient]))
if not near:  # the board's lights are distant: the same frames with near lights 2 m out
    near = "\n".join("pos:" + ",".join("%.4f" % (a + 2 * c) for a, c in zip((0, 0, -2), l["direction"]))
                     for l in truth["lights"])
open(out + "/board_near", "wb").write(sep.join([near.encode()] + frames + [ambient]))
PY

# An incident log with one small incident, and its signed evidence file.
mkdir -p $corpus/evidence_file
db=$work/log.db
echo "admin password 1" | "$cli" incidents users add root --role admin --db "$db" >/dev/null
printf 'admin password 1\nsuper password 1\n' | "$cli" incidents users add sup --role supervisor --db "$db" --user root >/dev/null
VIGIL_PASSWORD="super password 1" "$cli" incidents demo --count 1 --width 64 --height 48 --db "$db" --user sup >/dev/null
VIGIL_PASSWORD="super password 1" "$cli" incidents note 1 --text "seed <b>note</b>" --db "$db" --user sup >/dev/null
VIGIL_PASSWORD="super password 1" "$cli" incidents export 1 --db "$db" --out "$work/evidence.sqlite" --user sup >/dev/null
# The log keeps its content and WAL mode but goes from the store's 64 KiB pages to 4 KiB
# ones (1 MB -> about 80 kB: the fuzzer mutates every byte of its inputs).
sqlite3 "$db" "PRAGMA journal_mode=DELETE; PRAGMA page_size=4096; VACUUM; PRAGMA journal_mode=WAL;" >/dev/null
cp "$db" $corpus/evidence_file/incident_log.sqlite
cp "$work/evidence.sqlite" $corpus/evidence_file/evidence.sqlite
du -sh $corpus/*
