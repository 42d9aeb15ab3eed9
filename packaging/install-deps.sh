#!/usr/bin/env bash
# Installs every Debian 12 package that Vigil's build, tests, benchmarks and GUI need.
# Idempotent and non-interactive; run as root (or through sudo).
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
  exec sudo -E "$0" "$@"
fi

export DEBIAN_FRONTEND=noninteractive

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git python3
  # Qt 6 (Widgets, Charts, Concurrent, Test, LinguistTools) and its X11/offscreen plugins
  qt6-base-dev qt6-base-dev-tools qt6-charts-dev qt6-tools-dev qt6-tools-dev-tools
  qt6-l10n-tools qt6-qpa-plugins qt6-translations-l10n libqt6opengl6-dev libgl-dev libxkbcommon-dev
  # vision and geometry
  libopencv-dev libeigen3-dev libpcl-dev
  # the 3D view (widgets/depth): VTK 9 (its Qt-free modules) and Mesa's software OpenGL under Xvfb
  libvtk9-dev libgl1-mesa-dri
  # devices, storage, crypto
  libusb-1.0-0-dev libsqlite3-dev sqlite3 libsodium-dev libssl-dev
  # the incident store's PostgreSQL backend (libpq) and the server its tests start
  libpq-dev postgresql postgresql-client
  # parsing and serialisation
  libcli11-dev nlohmann-json3-dev
  # tests and benchmarks; clang and its runtimes (libFuzzer, sanitizers) for the fuzz preset
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  umockdev libumockdev-dev python3-skimage python3-numpy
  # a real RTSP server for the IP camera tests (tests/support/rtsp_server.py): GStreamer's
  # RTSP server through Python, PNG decoding, MJPEG encoding and its RTP payloader
  gir1.2-gst-rtsp-server-1.0 gir1.2-gstreamer-1.0 python3-gi gstreamer1.0-plugins-base
  gstreamer1.0-plugins-good
  # GUI under a virtual display, screenshots; the hostile-strings script renders the PDF
  # report's first page (pdftoppm) and the soak plots its samples (gnuplot)
  xvfb xauth fonts-dejavu-core poppler-utils gnuplot-nox
  # the Debian package (cpack -G DEB, dpkg-shlibdeps), its icons and its checks (smoke-test.sh)
  dpkg-dev fakeroot file librsvg2-bin lintian appstream desktop-file-utils man-db
)

# The tests run the PostgreSQL server as this unprivileged user (the server refuses root).
ensure_test_user() {
  if ! id vigil-pgtest >/dev/null 2>&1; then
    useradd --system --no-create-home --home-dir /nonexistent --shell /usr/sbin/nologin vigil-pgtest
    echo "install-deps: created the user vigil-pgtest (for the PostgreSQL test server)"
  fi
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  ensure_test_user
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
ensure_test_user
echo "install-deps: done"
