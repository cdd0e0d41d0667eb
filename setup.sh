#!/usr/bin/env bash
# VariPlan set-up on a fresh Debian 12 machine (run as root, or with sudo available).
#   bash setup.sh run    install what is missing, build, and run the main job
#   bash setup.sh test   install what is missing, build, and run every test
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-}
case "$mode" in run|test) ;; *) echo "usage: bash setup.sh run|test" >&2; exit 2 ;; esac

packages=(build-essential cmake ninja-build pkgconf qt6-base-dev libqcustomplot-dev libeigen3-dev
          coinor-libipopt-dev fonts-dejavu-core xvfb xauth ccache)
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

# Main job (headless until the GUI lands): solve the three seed paths with both IK solvers and
# plan seed 001's two cases with both planners and the arm along the circle's IK path (Ipopt: the
# AL takes ~30 s there); CSVs and summaries go to out/.
mkdir -p out
for path in square lozenge circle; do
  for method in seed newton; do
    echo "== seed000-$path, $method solver"
    "$build/app/variplan-cli" solve "seed000-$path" --method "$method" \
      --out "out/seed000-$path-$method-joints.csv" | tee "out/seed000-$path-$method-summary.txt"
  done
done
for case in seed001-line seed001-passage; do
  for solver in ipopt al; do
    echo "== $case, $solver planner"
    "$build/app/variplan-cli" plan "$case" --solver "$solver" \
      --out "out/$case-$solver-plan.csv" | tee "out/$case-$solver-summary.txt" || true
  done
done
echo "== seed000-circle arm, timed along its IK path, ipopt planner"
"$build/app/variplan-cli" plan seed000-circle --solver ipopt \
  --out out/seed000-circle-arm-ipopt-plan.csv | tee out/seed000-circle-arm-ipopt-summary.txt || true
echo "== joint and plan CSVs with their summaries in $(pwd)/out"
