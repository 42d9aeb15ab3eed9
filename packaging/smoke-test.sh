#!/usr/bin/env bash
# Install smoke test (issue 17): build the Debian package, check it (size, lintian, AppStream,
# desktop entry), unpack it into a scratch root with dpkg -x, move the build folder out of
# the way, and run both programs from the installed files only. Prints the time from
# unpacking to the first picture of the simulated station (measured, not asserted).
#
#   packaging/smoke-test.sh [BUILD_DIR] [--system]
#
# BUILD_DIR (default build/release) must have vigil and vigil-cli built. --system (as root)
# also installs the package into this machine with apt-get, reinstalls it over itself,
# removes and purges it, and checks that an incident database in /var/lib/vigil survives all
# of it; what was there before is put back. The build folder is restored however this ends.
set -euo pipefail
cd "$(dirname "$0")/.."

build=build/release
system=0
for arg in "$@"; do
  case "$arg" in
    --system) system=1 ;;
    -*) echo "smoke-test: unknown option $arg" >&2; exit 2 ;;
    *) build=${arg%/} ;;
  esac
done
[ -x "$build/app/vigil-cli" ] || { echo "smoke-test: $build/app/vigil-cli is not built" >&2; exit 2; }
for tool in cpack dpkg-deb dpkg-shlibdeps lintian appstreamcli desktop-file-validate rsvg-convert xvfb-run man; do
  command -v "$tool" >/dev/null ||
    { echo "smoke-test: $tool is missing: run packaging/install-deps.sh" >&2; exit 2; }
done

started=$(date +%s.%N)
seconds_since() { python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$1" "$(date +%s.%N)"; }
step() { printf '\n== smoke-test: %s\n' "$*"; }
fail() { echo "smoke-test: FAILED: $*" >&2; exit 1; }

scratch=$(mktemp -d /tmp/vigil-smoke.XXXXXX)
away=""
installed=0 had_group=1 had_dir=1 evidence=""
restore() {
  if [ "$installed" -eq 1 ]; then  # --system: leave the machine as it was
    dpkg -P vigil >/dev/null 2>&1 || true
    [ -z "$evidence" ] || rm -f "$evidence"
    [ "$had_dir" -eq 1 ] || rmdir /var/lib/vigil 2>/dev/null || true
    [ "$had_group" -eq 1 ] || delgroup --system --quiet vigil 2>/dev/null || true
  fi
  if [ -n "$away" ] && [ -d "$away" ]; then mv "$away" "$build" && echo "smoke-test: $build restored"; fi
  rm -rf "$scratch"
}
trap restore EXIT

# --- 1. the package -------------------------------------------------------------------------
step "the guides' screenshots, then cpack -G DEB"
cmake --build "$build" --target vigil vigil-cli vigil_package_files >/dev/null
bash docs/make-screenshots.sh "$build/app/gui/vigil" >"$scratch/shots.log" 2>&1 ||
  { cat "$scratch/shots.log"; fail "docs/make-screenshots.sh"; }
grep -v XDG_RUNTIME_DIR "$scratch/shots.log" || true
rm -f "$build"/vigil_*.deb
(cd "$build" && cpack -G DEB >"$scratch/cpack.log" 2>&1) || { cat "$scratch/cpack.log"; fail "cpack"; }
deb=$(ls "$build"/vigil_*.deb)
cp "$deb" "$scratch/"
deb="$scratch/$(basename "$deb")"
size=$(stat -c %s "$deb")
echo "package: $(basename "$deb"), $((size / 1024)) KiB"
[ "$size" -le $((30 * 1024 * 1024)) ] || fail "the package is over 30 MB"
dpkg-deb --field "$deb" Package Version Architecture Depends

step "lintian (errors fail; accepted warnings: packaging/debian/lintian-overrides)"
code=0
lintian --fail-on error --tag-display-limit 0 "$deb" >"$scratch/lintian.log" 2>&1 || code=$?
grep -v "running with root privileges" "$scratch/lintian.log" || true
[ "$code" -eq 0 ] || fail "lintian reported errors (exit $code)"
echo "lintian: no errors"

# --- 2. into a scratch root -----------------------------------------------------------------
step "dpkg -x into a scratch root, build folder moved away"
away="$build.away-$$"
mv "$build" "$away"
root="$scratch/root"
unpack_start=$(date +%s.%N)
dpkg -x "$deb" "$root"
unpack_seconds=$(seconds_since "$unpack_start")
bin="$root/usr/bin"
share="$root/usr/share"
for f in bin/vigil bin/vigil-cli share/vigil/object_tree.yml lib/udev/rules.d/50-vigil-usbrelay.rules \
         share/applications/org.vigilproject.Vigil.desktop \
         share/metainfo/org.vigilproject.Vigil.metainfo.xml \
         share/icons/hicolor/scalable/apps/org.vigilproject.Vigil.svg \
         share/icons/hicolor/48x48/apps/org.vigilproject.Vigil.png \
         share/man/man1/vigil.1.gz share/man/man1/vigil-cli.1.gz \
         share/doc/vigil/copyright share/doc/vigil/changelog.gz; do
  [ -e "$root/usr/$f" ] || fail "the package has no /usr/$f"
done
appstreamcli validate --no-net "$share/metainfo/org.vigilproject.Vigil.metainfo.xml" || fail "appstreamcli"
desktop-file-validate "$share/applications/org.vigilproject.Vigil.desktop" || fail "desktop-file-validate"
man --warnings -l "$share/man/man1/vigil.1.gz" "$share/man/man1/vigil-cli.1.gz" 2>&1 >/dev/null |
  grep . && fail "the man pages have troff warnings"

# The installed programs with a fresh home: nothing of the user's, nothing of the build's.
export HOME="$scratch/home" && mkdir -p "$HOME"
unset XDG_CONFIG_HOME XDG_DATA_HOME XDG_CACHE_HOME
export QT_QPA_PLATFORM=offscreen
gui() { if command -v xvfb-run >/dev/null; then env -u QT_QPA_PLATFORM xvfb-run -a "$@"; else "$@"; fi; }

step "vigil --version, vigil-cli --help, vigil --help in French"
"$bin/vigil" --version
"$bin/vigil-cli" --version
"$bin/vigil-cli" --help | head -3
"$bin/vigil" --lang fr --help | grep -q "langue" || fail "vigil --lang fr --help is not in French"
echo "French catalogue: ok"

step "vigil-cli render, then classify --object-class (the installed object tree)"
out="$scratch/knife"
"$bin/vigil-cli" render --scene knife --seed 3 --out "$out" --json >"$scratch/render.json"
python3 - "$scratch/render.json" "$out" >"$scratch/classify-args" <<'EOF'
import json, sys
truth = json.load(open(sys.argv[2] + "/truth.json"))
args = []
for k, light in enumerate(truth["lights"], 1):
    args += ["--image", f"{sys.argv[2]}/light{k}.png", "--light", ",".join(str(v) for v in light["direction"])]
args += ["--ambient", sys.argv[2] + "/ambient.png", "--roi", ",".join(str(v) for v in truth["roi"])]
print("\n".join(args))
EOF
mapfile -t classify_args <"$scratch/classify-args"
"$bin/vigil-cli" classify "${classify_args[@]}" --object-class --json >"$scratch/classify.json"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print('verdict:', d['verdict'], '| object:', d['object']['class'])" \
  "$scratch/classify.json"

step "vigil --screenshot (the simulated station)"
shot_start=$(date +%s.%N)
gui "$bin/vigil" --screenshot "$scratch/first.png" --timeout 60 2>&1 | grep -v XDG_RUNTIME_DIR || true
shot_seconds=$(seconds_since "$shot_start")
python3 packaging/check_png.py "$scratch/first.png" || fail "the screenshot is not a picture"
first_picture=$(python3 -c "print(f'{float(\"$unpack_seconds\") + float(\"$shot_seconds\"):.1f}')")
echo "install to first picture: ${first_picture} s (dpkg -x ${unpack_seconds} s, vigil start to saved screenshot ${shot_seconds} s)"

step "bad input: a corrupt settings file, no writable data folder"
conf="$HOME/.config/Vigil/vigil.conf"
mkdir -p "$(dirname "$conf")"
printf '[General\n\x01garbage=' >"$conf"
gui "$bin/vigil" --lang en --screenshot "$scratch/second.png" --timeout 60 2>"$scratch/settings.err"
grep -q "set aside" "$scratch/settings.err" || { cat "$scratch/settings.err"; fail "the corrupt settings were not named"; }
ls "$conf".corrupt-* >/dev/null || fail "the corrupt settings file was not kept aside"
grep "set aside" "$scratch/settings.err"
touch "$scratch/not-a-folder"
set +e
# Offscreen: vigil refuses before it opens a window, and xvfb-run's own exit status (5 when
# its clean-up of its temporary folder fails, seen once in CI) would hide vigil's.
XDG_DATA_HOME="$scratch/not-a-folder" QT_QPA_PLATFORM=offscreen "$bin/vigil" --lang en --screenshot "$scratch/third.png" 2>"$scratch/data.err"
code=$?
set -e
[ "$code" -eq 2 ] || fail "no writable data folder: exit $code, want 2"
grep -q "no writable data folder" "$scratch/data.err" || { cat "$scratch/data.err"; fail "no clear message"; }
grep "data folder" "$scratch/data.err"

# --- 3. into this machine (optional) --------------------------------------------------------
if [ "$system" -eq 1 ]; then
  step "apt-get install ./$(basename "$deb"), reinstall over it, remove, purge"
  [ "$(id -u)" -eq 0 ] || fail "--system needs root"
  ! dpkg-query -W -f='${Status}' vigil 2>/dev/null | grep -q "install ok installed" ||
    fail "a vigil package is already installed here; not touching it"
  had_group=0; getent group vigil >/dev/null && had_group=1
  had_dir=0; [ -d /var/lib/vigil ] && had_dir=1
  installed=1
  apt_start=$(date +%s.%N)
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "$deb" >"$scratch/apt.log" 2>&1 ||
    { tail -20 "$scratch/apt.log"; fail "apt-get install"; }
  apt_seconds=$(seconds_since "$apt_start")
  shot_start=$(date +%s.%N)
  gui vigil --screenshot "$scratch/system.png" --timeout 60 2>&1 | grep -v XDG_RUNTIME_DIR || true
  [ -s "$scratch/system.png" ] || fail "the installed vigil gave no screenshot"
  shot_seconds=$(seconds_since "$shot_start")
  echo "apt-get install to first picture: $(python3 -c "print(f'{$apt_seconds + $shot_seconds:.1f}')") s" \
       "(apt-get install ${apt_seconds} s, vigil start to saved screenshot ${shot_seconds} s)"
  getent group vigil >/dev/null || fail "no vigil group"
  [ "$(stat -c %G:%a /var/lib/vigil)" = "vigil:2770" ] || fail "/var/lib/vigil is $(stat -c %G:%a /var/lib/vigil)"
  evidence=/var/lib/vigil/smoke-test-evidence.sqlite
  sqlite3 "$evidence" "create table t(x); insert into t values (42);"
  dpkg -i "$deb" >/dev/null  # over itself: the upgrade path of the maintainer scripts
  [ "$(stat -c %G:%a /var/lib/vigil)" = "vigil:2770" ] || fail "reinstalling changed /var/lib/vigil"
  dpkg -r vigil >/dev/null
  [ ! -e /usr/bin/vigil ] || fail "vigil still installed after remove"
  dpkg -P vigil 2>&1 | grep -v "^(Reading" || true
  getent group vigil >/dev/null || fail "purge removed the vigil group"
  [ "$(sqlite3 "$evidence" "select x from t")" = 42 ] || fail "the incident database did not survive"
  echo "reinstall, remove and purge kept $evidence and the vigil group"
fi

step "passed in $(seconds_since "$started") s"
