#!/usr/bin/env bash
# The guides' screenshots, made by the workstation itself (--screenshot) on its simulated
# station, so that the pictures never go stale:
#
#   docs/make-screenshots.sh [VIGIL]      # default build/release/app/gui/vigil; or /usr/bin/vigil
#
# Writes docs/screenshots/*.png under a virtual display (xvfb-run) with a fresh home folder
# (no user's settings or incidents), in English, then checks that each picture shows
# something. Takes about 40 s. The pictures (0.5-1.5 MB each) are not committed: the package
# build makes them (packaging/smoke-test.sh, or `cmake --build --preset release --target docs`).
set -euo pipefail
cd "$(dirname "$0")/.."
vigil=${1:-build/release/app/gui/vigil}
[ -x "$vigil" ] || { echo "make-screenshots: $vigil is not an executable (build it first)" >&2; exit 2; }
command -v xvfb-run >/dev/null || { echo "make-screenshots: xvfb-run missing (packaging/install-deps.sh)" >&2; exit 2; }
out=docs/screenshots
mkdir -p "$out"
home=$(mktemp -d /tmp/vigil-shots.XXXXXX)
trap 'rm -rf "$home"' EXIT
export HOME="$home"
unset XDG_CONFIG_HOME XDG_DATA_HOME XDG_CACHE_HOME QT_QPA_PLATFORM

shoot() {  # shoot NAME [vigil options]
  local name=$1; shift
  xvfb-run -a -s "-screen 0 1600x1000x24" "$vigil" --lang en "$@" --screenshot "$out/$name.png" --timeout 60
  python3 packaging/check_png.py "$out/$name.png"
}

shoot operator-live                                  # the live station, no analysis
shoot operator-verdict --scene knife --demo          # click to verdict on the held item
shoot operator-umbrella --scene umbrella --demo
shoot technician-commissioning --view commissioning --demo
shoot supervisor-review --view review --demo
shoot admin-users --view users --demo
ls -l "$out"
