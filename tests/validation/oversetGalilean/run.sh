#!/usr/bin/env bash
# Validation (issue 8, moving grids): Galilean invariance. A cylinder (D = 1) translating at 1 m/s
# through fluid at rest on a moving overset O-grid must feel the drag of the fixed cylinder in a
# 1 m/s stream (Re = 100, impulsive start, no wake kick: the symmetric-wake phase up to t = 9 s).
# Both on the grids of the coarse cylinder validation (background 0.2 D, O-grid 48 x 20 to 2.5 D);
# the moving one travels 9 D in +x through the background (its relative stream is -x, so its
# drag direction is -x). Mean Cd over t in [3, 9] within 2% of the fixed cylinder's; zero orphans.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
prepare() {  # <case name>
    local c=$work/$1
    cp -r "$root/tutorials/oversetCylinder" "$c"
    rm -rf "$c"/constant/polyMesh "$c"/froude "$c"/postProcessing "$c"/log.* "$c"/*.png "$c"/*.xdmf
    (cd "$c" && python3 makeBlockMeshDict.py 0.2 48 20 2.5 > /dev/null)
    cp "$c/0/zoneID.orig" "$c/0/zoneID"
    cp "$c/0/U.orig" "$c/0/U"
    # No wake kick: only the zoneID region of setFieldsDict.
    python3 - "$c/system/setFieldsDict" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
open(p, "w").write(re.sub(r"    boxToCell\n    \{.*?\n    \}\n", "", s, flags=re.S))
PY
    sed -i -E "s/^endTime[[:space:]]+[^;]+;/endTime         9;/; s/^writeInterval[[:space:]]+[^;]+;/writeInterval   9;/" "$c/system/controlDict"
}
prepare fixed
prepare moving
# The moving cylinder: fluid at rest, the O-grid's cellZone in linearMotion, a movingWallVelocity wall.
cat > "$work/moving/constant/dynamicMeshDict" <<'EOF2'
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh   dynamicOversetFvMesh;
solver          multiSolidBodyMotionSolver;
multiSolidBodyMotionSolverCoeffs
{
    cylinder
    {
        solidBodyMotionFunction linearMotion;
        linearMotionCoeffs { velocity (1 0 0); }
    }
}
EOF2
sed -i -E -e "s/^internalField.*/internalField   uniform (0 0 0);/" \
    -e "s/inlet +\{ type fixedValue; value uniform \(1 0 0\); \}/inlet           { type fixedValue; value uniform (0 0 0); }/" \
    -e "s/value uniform \(1 0 0\); \}/value uniform (0 0 0); }/" \
    -e "s/cylinder +\{ type noSlip; \}/cylinder        { type movingWallVelocity; value uniform (0 0 0); }/" "$work/moving/0/U"
sed -i "s/dragDir .*/dragDir         (-1 0 0);/" "$work/moving/system/controlDict"
grep -q movingWallVelocity "$work/moving/0/U"
grep -q "internalField   uniform (0 0 0)" "$work/moving/0/U"
for c in fixed moving; do
    (cd "$work/$c" && "$froude" blockMesh -case . > log.blockMesh && "$froude" setFields -case . > log.setFields &&
        "$froude" flow -case . -strict > log.flow)
    grep -q "^Overset:.* 0 orphans" "$work/$c/log.flow" || { echo "FAIL: orphans in the $c run"; exit 1; }
    if grep "^Overset:.* orphans" "$work/$c/log.flow" | grep -qv " 0 orphans"; then echo "FAIL: orphans in the $c run"; exit 1; fi
    echo "$c: $(grep -m1 "^Mesh motion" "$work/$c/log.flow" || echo "static grids"); last $(grep "^Overset:.* orphans" "$work/$c/log.flow" | tail -1)"
    grep "continuity errors" "$work/$c/log.flow" | tail -1
done
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" "$here/compare.py" "$work/fixed/postProcessing/forceCoeffs/0/coefficient.dat" "$work/moving/postProcessing/forceCoeffs/0/coefficient.dat" 3 9 0.02
