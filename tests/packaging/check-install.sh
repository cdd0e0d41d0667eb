#!/usr/bin/env bash
# The install tree as a user meets it (CTest: packaging_install). Installs the build into a
# temporary prefix, runs the installed programs from another folder, validates the desktop entry and
# the AppStream metadata, and builds examples/consumer against the installed core twice: with
# find_package(VariPlan) and with pkg-config.
#   check-install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1"); source=$(realpath "$2")
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >/dev/null
cd "$work"   # anywhere but the build folder

echo "== the CLI from the install tree"
"$prefix/bin/variplan-cli" solve seed000-circle --out "$work/circle.csv" >"$work/solve.txt"
grep -q "every point converged" "$work/solve.txt" || fail "installed variplan-cli solve: $(cat "$work/solve.txt")"
"$prefix/bin/variplan-cli" plan "$prefix/share/variplan/scenarios/pkm-line.json" --intervals 10 --out "$work/line.csv" >"$work/plan.txt"
grep -q "optimal" "$work/plan.txt" || fail "installed variplan-cli plan of the installed pkm-line.json: $(cat "$work/plan.txt")"
"$prefix/bin/variplan-cli" scenarios | grep -qx "editable copies: $prefix/share/variplan/scenarios" \
  || fail "variplan-cli scenarios does not name the installed scenario folder"
for f in arm-square arm-lozenge arm-circle pkm-line pkm-passage hexapod-lift-and-turn five-bar-pick; do
  [ -s "$prefix/share/variplan/scenarios/$f.json" ] || fail "scenario $f.json not installed"
done
[ -s "$prefix/share/man/man1/variplan-cli.1.gz" ] || fail "no man page for variplan-cli"

if [ -x "$prefix/bin/variplan" ]; then
  echo "== the window from the install tree (offscreen screenshots)"
  QT_QPA_PLATFORM=offscreen "$prefix/bin/variplan" --screenshot "$work/shots" >/dev/null 2>&1
  [ -s "$work/shots/window.png" ] || fail "installed variplan --screenshot wrote no window.png"
  [ -s "$prefix/share/man/man1/variplan.1.gz" ] || fail "no man page for variplan"
  echo "== desktop entry, AppStream metadata, MIME type, icon"
  desktop-file-validate "$prefix/share/applications/org.variplan.VariPlan.desktop"
  appstreamcli validate --no-net --explain "$prefix/share/metainfo/org.variplan.VariPlan.metainfo.xml"
  [ -s "$prefix/share/icons/hicolor/scalable/apps/org.variplan.VariPlan.svg" ] || fail "no icon"
  if command -v update-mime-database >/dev/null; then
    # shared-mime-info compiles the project type into its database (a bad definition is left out).
    update-mime-database "$prefix/share/mime" >/dev/null 2>&1
    [ -s "$prefix/share/mime/application/x-variplan-project.xml" ] || fail "the project MIME type was not taken up"
  fi
fi

if [ -n "${VARIPLAN_PYTHON:-}" ]; then
  echo "== the Python module from the install tree"
  PYTHONPATH=$prefix/lib/python3/dist-packages "$VARIPLAN_PYTHON" -c '
import variplan, sys
assert variplan.__file__.startswith(sys.argv[1]), variplan.__file__
ik = variplan.load("seed000-circle").solve_ik()
assert ik.converged and ik.joints.shape == (1000, 3)
plan = variplan.load(sys.argv[1] + "/../../../share/variplan/scenarios/pkm-line.json").plan()
assert plan.succeeded, plan.message
print("installed module:", variplan.__file__, "|", plan)
' "$prefix/lib/python3/dist-packages" || fail "the installed Python module"
fi

echo "== examples/consumer with find_package(VariPlan)"
cmake -S "$source/examples/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/solve_and_plan" | tee "$work/consumer.txt"
grep -q "^IK adaptive-gain: 1000/1000 solved" "$work/consumer.txt" || fail "the consumer's IK"
[ "$(grep -c "optimal: T = " "$work/consumer.txt")" = 2 ] || fail "the consumer's two plans"

echo "== the same program with pkg-config"
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
g++ -O1 -o "$work/solve_and_plan_pc" "$source/examples/consumer/solve_and_plan.cpp" $(pkg-config --cflags --libs variplan)
"$work/solve_and_plan_pc" >"$work/consumer-pc.txt"
grep -q "^IK adaptive-gain: 1000/1000 solved" "$work/consumer-pc.txt" || fail "the pkg-config build's IK"
[ "$(grep -c "optimal: T = " "$work/consumer-pc.txt")" = 2 ] || fail "the pkg-config build's two plans"
echo "OK: install tree"
