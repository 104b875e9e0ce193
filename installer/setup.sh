#!/usr/bin/env bash
# Installs exactly the Debian 12 packages Isolab needs to build, test and run.
# Idempotent: installs only what is missing; runs apt-get update at most once.
# Works as root or through sudo.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config
  # Qt 6.4: Widgets, PrintSupport, Concurrent, Test (qt6-base-dev), Svg
  qt6-base-dev qt6-base-dev-tools qt6-svg-dev libqt6svg6 qt6-qpa-plugins libgl-dev
  # plotting: QCustomPlot 2.1, the Qt 6 build (never link the Qt 5 libQCustomPlot)
  libqcustomplot-dev libqcustomplot2.1-qt6
  # numerics
  libeigen3-dev libboost-dev libmuparser-dev
  # optimisation (isolab optimize): NLopt's C++ API
  libnlopt-cxx-dev
  # benchmarks
  libbenchmark-dev
  # looking at the GUI and the report as a user would, and report tests
  xvfb xauth imagemagick poppler-utils fonts-dejavu-core
  # real X events in the GUI tests (tests/gui-x11): a window manager and a synthetic mouse
  xdotool openbox x11-utils
  # packaging (cpack DEB: dpkg-shlibdeps) and checking the desktop files; rendering the icon PNGs
  dpkg-dev desktop-file-utils appstream shared-mime-info librsvg2-bin
  # checking the package as Debian would (lintian) and its man page (man-db)
  lintian man-db
  # large tolerance studies: GNU parallel, and the single-node Slurm cluster of the tests
  parallel munge slurmctld slurmd slurm-client
)
# `setup.sh fuzz` (installer/dev.sh fuzz): clang and its libFuzzer/ASan/UBSan runtime too.
if [ "${1:-}" = "fuzz" ]; then
  PACKAGES+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages are installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1
  fi
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
