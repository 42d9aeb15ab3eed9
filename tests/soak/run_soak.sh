#!/usr/bin/env bash
# The workstation's soak (issue 19): vigil_soak (tests/soak/soak.cpp) on the three-camera
# simulated station for N minutes, then its samples plotted (gnuplot, soak.png) and judged
# against the issue's numbers:
#   - resident memory grows <= 5 % after the warm-up (the first 10 minutes; a sixth of a
#     shorter run);
#   - file descriptors and threads constant after the warm-up;
#   - no GUI stall over 100 ms (only meaningful on an otherwise idle machine: the samples
#     keep the load average);
#   - 15 frames/s shown throughout (every 10 s sample >= 14.5);
#   - every raised incident in the verified incident log.
# Not part of CI (an hour). Needs a release build with benchmarks (the default):
#   cmake --build --preset release --target vigil_soak
#   tests/soak/run_soak.sh [--minutes 60] [--out build/soak] [--build build/release]
# Exit 0: every number held; 3: the run happened but a number was missed; 1: the run failed.
set -uo pipefail
cd "$(dirname "$0")/../.."
minutes=60 out=build/soak build=build/release
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    *) echo "run_soak: unknown option $1 (--minutes N, --out DIR, --build DIR)" >&2; exit 2 ;;
  esac
done
exe=$build/tests/soak/vigil_soak
if [ ! -x "$exe" ]; then
  echo "run_soak: $exe is not built (cmake --build --preset release --target vigil_soak)" >&2
  exit 2
fi
mkdir -p "$out"
# A virtual display, as a control room's X server would draw (offscreen when there is no xvfb-run).
if command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1920x1200x24" "$exe" --minutes "$minutes" --out "$out" >"$out/soak.log" 2>&1
else
  QT_QPA_PLATFORM=offscreen "$exe" --minutes "$minutes" --out "$out" >"$out/soak.log" 2>&1
fi
status=$?
if [ ! -s "$out/samples.csv" ]; then
  echo "run_soak: no samples (exit $status); see $out/soak.log" >&2
  exit 1
fi

if command -v gnuplot >/dev/null; then
  gnuplot <<GP
set terminal pngcairo size 1400,1000 font "DejaVu Sans,10" noenhanced
set output "$out/soak.png"
set datafile separator ","
set key top left
set grid
set multiplot layout 2,2 title "vigil soak: $minutes min, three simulated cameras (load average on the right axes)"
set xlabel "minutes"
set y2tics
set ytics nomirror
set y2label "load average"
set y2range [0:*]
set ylabel "resident memory (MB)"
plot "$out/samples.csv" every ::1 using (\$1/60):(\$2/1024) with lines lw 2 title "RSS", \
     "" every ::1 using (\$1/60):9 axes x1y2 with lines lc rgb "#bbbbbb" title "load"
set ylabel "count"
unset y2tics
unset y2label
set offsets 0, 0, 3, 3
plot "$out/samples.csv" every ::1 using (\$1/60):3 with lines lw 2 title "file descriptors", \
     "" every ::1 using (\$1/60):4 with lines lw 2 title "threads"
set offsets 0, 0, 0, 0
set y2tics
set y2label "load average"
set ylabel "longest GUI stall in 10 s (ms)"
plot "$out/samples.csv" every ::1 using (\$1/60):5 with impulses lw 2 title "stall", \
     100 with lines dt 2 lc rgb "red" title "100 ms", \
     "" every ::1 using (\$1/60):9 axes x1y2 with lines lc rgb "#bbbbbb" title "load"
set ylabel "frames shown per second"
set yrange [0:*]
plot "$out/samples.csv" every ::1 using (\$1/60):6 with lines lw 2 title "fps", \
     15 with lines dt 2 lc rgb "red" title "15 fps", \
     "" every ::1 using (\$1/60):9 axes x1y2 with lines lc rgb "#bbbbbb" title "load"
unset multiplot
GP
else
  echo "run_soak: gnuplot is not installed (packaging/install-deps.sh): no plot" >&2
fi

python3 - "$out" "$minutes" "$status" <<'PY'
import csv, json, statistics, sys
out, minutes, status = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(out + "/samples.csv"))]
summary = json.load(open(out + "/summary.json")) if status in (0, 1) else {}
warm = min(10.0, minutes / 6) * 60
after = [r for r in rows if r["t_s"] >= warm] or rows[-1:]
base = after[0]["rss_kb"]
growth = (max(r["rss_kb"] for r in after) - base) / base * 100
fds = sorted({int(r["fds"]) for r in after})
threads = sorted({int(r["threads"]) for r in after})
stall = max(r["max_stall_ms"] for r in rows)
fps = [r["fps"] for r in rows]
load = [r["load1"] for r in rows]
checks = [
    ("resident memory growth after %.0f min: %.1f %% (%.0f -> max %.0f MB)" % (warm / 60, growth, base / 1024,
                                                                         max(r["rss_kb"] for r in after) / 1024),
     growth <= 5.0),
    ("file descriptors after the warm-up: %s" % fds, len(fds) == 1),
    ("threads after the warm-up: %s" % threads, len(threads) == 1),
    ("longest GUI stall: %.0f ms (load average %.1f .. %.1f, median %.1f)" % (stall, min(load), max(load),
                                                                          statistics.median(load)), stall <= 100),
    ("frames shown per second: min %.1f, median %.1f" % (min(fps), statistics.median(fps)), min(fps) >= 14.5),
    ("incidents: %s raised, %s in the log, log %s" % (summary.get("incidents_raised"), summary.get("incidents_found"),
                                                       "verified" if summary.get("log_ok") else "NOT verified"),
     bool(summary) and summary.get("incidents_raised", 0) > 0 and
     summary.get("incidents_found") == summary.get("incidents_raised") and summary.get("log_ok")),
]
print("soak: %.1f min, %d samples, %s analyses (%s ok), %s camera switches, %s incidents shown in the review" % (
    summary.get("minutes", 0), len(rows), summary.get("analyses"), summary.get("analyses_ok"),
    summary.get("camera_switches"), summary.get("review_incidents_shown")))
for text, ok in checks:
    print("  %-4s %s" % ("ok" if ok else "MISS", text))
json.dump({"checks": [{"what": t, "ok": bool(o)} for t, o in checks]}, open(out + "/verdict.json", "w"), indent=2)
sys.exit(1 if status != 0 and not summary.get("log_ok") else (0 if all(o for _, o in checks) else 3))
PY
