#!/usr/bin/env bash
# VariPlan set-up on a fresh Debian 12 machine (run as root, or with sudo available).
#   bash setup.sh run    install what is missing, build, and run the main job
#   bash setup.sh test   install what is missing, build, and run every test
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-}
case "$mode" in run|test) ;; *) echo "usage: bash setup.sh run|test" >&2; exit 2 ;; esac

packages=(build-essential cmake ninja-build pkgconf qt6-base-dev libqcustomplot-dev libeigen3-dev
          coinor-libipopt-dev fonts-dejavu-core xvfb xauth ccache
          help2man desktop-file-utils appstream shared-mime-info dpkg-dev lintian
          pybind11-dev python3-dev python3-numpy python3-pytest ffmpeg)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "== installing: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build=${VARIPLAN_BUILD_DIR:-build}
launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$build" --parallel "$(nproc)"

if [ "$mode" = test ]; then
  ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)"
  exit $?
fi

# Main job: the window on the default project when a display exists; without one the same job
# headless (variplan --batch): seed 000's paths with both IK solvers, seed 001's cases with both
# planners, the arm along the circle; CSVs, summaries and plot PNGs go to out/.
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$build/app/variplan"
fi
"$build/app/variplan" --batch out
