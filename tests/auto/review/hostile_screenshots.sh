#!/usr/bin/env bash
# The hostile-strings screens (issue 19) as pictures to look at: runs review/hostile_screens
# under a virtual display with VIGIL_HOSTILE_SHOTS set, then renders the PDF report's first
# page (pdftoppm, poppler-utils) beside the review and operator screenshots.
#   tests/auto/review/hostile_screenshots.sh [OUT (default docs/screenshots/hostile)] [BUILD (default build/release)]
set -euo pipefail
cd "$(dirname "$0")/../../.."
out=${1:-docs/screenshots/hostile}
build=${2:-build/release}
exe=$build/tests/auto/review/tst_review_hostile_screens
[ -x "$exe" ] || { echo "hostile_screenshots: build $exe first (--target tst_review_hostile_screens)" >&2; exit 2; }
mkdir -p "$out"
rm -f "$out"/review.png "$out"/operator.png "$out"/report.pdf "$out"/report-page1.png
home=$(mktemp -d)  # the run's own settings and data, never the user's
trap 'rm -rf "$home"' EXIT
VIGIL_HOSTILE_SHOTS=$(realpath "$out") XDG_CONFIG_HOME=$home/config XDG_DATA_HOME=$home/data \
  xvfb-run -a -s "-screen 0 1920x1200x24" "$exe"
pdftoppm -png -gray -r 60 -f 1 -l 1 -singlefile "$out/report.pdf" "$out/report-page1"
rm -f "$out/report.pdf"  # the PNG is what to look at; the PDF is remade every run
ls -l "$out"
