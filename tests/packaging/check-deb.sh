#!/usr/bin/env bash
# The Debian package (CTest: packaging_deb): cpack builds variplan_<version>_amd64.deb; its files and
# Depends are checked, lintian reports no error, and the CLI runs from the extracted package.
#   check-deb.sh BUILD_DIR VERSION
set -euo pipefail
build=$(realpath "$1"); version=$2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work" >/dev/null
deb=$work/variplan_${version}_amd64.deb
[ -s "$deb" ] || fail "cpack wrote no $(basename "$deb"): $(ls "$work")"

echo "== contents"
dpkg-deb -c "$deb" | awk '{print $6}' >"$work/files.txt"
for f in ./usr/bin/variplan ./usr/bin/variplan-cli \
         ./usr/share/applications/org.variplan.VariPlan.desktop ./usr/share/metainfo/org.variplan.VariPlan.metainfo.xml \
         ./usr/share/icons/hicolor/scalable/apps/org.variplan.VariPlan.svg ./usr/share/mime/packages/org.variplan.VariPlan.xml \
         ./usr/share/man/man1/variplan.1.gz ./usr/share/man/man1/variplan-cli.1.gz \
         ./usr/share/variplan/scenarios/arm-circle.json ./usr/share/variplan/scenarios/hexapod-lift-and-turn.json \
         ./usr/share/doc/variplan/copyright ./usr/share/doc/variplan/changelog.gz \
         ./usr/include/variplan/run/ProjectRuns.h ./usr/lib/libvariplan_planning.a \
         ./usr/lib/cmake/VariPlan/VariPlanConfig.cmake ./usr/lib/pkgconfig/variplan.pc; do
  grep -qx "$f" "$work/files.txt" || fail "the package lacks $f"
done
echo "$(wc -l <"$work/files.txt") entries"

echo "== Depends (from the programs' shared libraries)"
depends=$(dpkg-deb -f "$deb" Depends)
echo "$depends"
for p in qt6-qpa-plugins libqt6core6 libqt6widgets6 libqcustomplot2.1-qt6 coinor-libipopt1v5 libstdc++6; do
  [[ ", $depends," == *", $p"[\ ,]* ]] || fail "Depends lacks $p"
done

if command -v lintian >/dev/null; then
  echo "== lintian"
  lintian "$deb" 2>&1 | grep -v "running with root privileges" | tee "$work/lintian.txt" || true
  ! grep -q "^E:" "$work/lintian.txt" || fail "lintian reports errors"
fi

echo "== the CLI from the extracted package"
dpkg-deb -x "$deb" "$work/root"
cd "$work"
"$work/root/usr/bin/variplan-cli" solve seed000-circle --out "$work/circle.csv" | grep -q "every point converged" \
  || fail "the packaged variplan-cli did not solve seed000-circle"
"$work/root/usr/bin/variplan-cli" scenarios | grep -qx "editable copies: $work/root/usr/share/variplan/scenarios" \
  || fail "the packaged variplan-cli does not find its scenarios"
if [ -n "${VARIPLAN_PYTHON:-}" ]; then
  echo "== the Python module from the extracted package"
  module=$(grep -x './usr/lib/python3/dist-packages/variplan\.cpython-.*\.so' "$work/files.txt") \
    || fail "the package lacks the Python module in /usr/lib/python3/dist-packages"
  dpkg-deb -f "$deb" Recommends | grep -q "python3-numpy" || fail "Recommends lacks python3-numpy"
  PYTHONPATH=$work/root/usr/lib/python3/dist-packages "$VARIPLAN_PYTHON" -c \
    'import variplan; p = variplan.load("pkm-line"); p.intervals = 10; assert p.plan().succeeded' \
    || fail "the packaged Python module ($module) did not plan pkm-line"
fi
echo "OK: $(basename "$deb")"
