#!/usr/bin/env bash
# The two cases of the Galilean check (run.sh), from tutorials/oversetCylinder on the coarse
# validation grids (background 0.2 D, O-grid 48 x 20 to 2.5 D), no wake kick, 9 s:
#   make_case.sh <dir> fixed    the cylinder fixed in a 1 m/s stream (the tutorial's conditions)
#   make_case.sh <dir> moving   fluid at rest, the O-grid's cellZone in linearMotion at (1 0 0),
#                               its wall a movingWallVelocity (drag direction -x)
set -euo pipefail
c=$1 kind=$2
root=$(cd "$(dirname "$0")/../../.." && pwd)
rm -rf "$c"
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
[ "$kind" = fixed ] && exit 0
cat > "$c/constant/dynamicMeshDict" <<'EOF2'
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
    -e "s/cylinder +\{ type noSlip; \}/cylinder        { type movingWallVelocity; value uniform (0 0 0); }/" "$c/0/U"
sed -i "s/dragDir .*/dragDir         (-1 0 0);/" "$c/system/controlDict"
grep -q movingWallVelocity "$c/0/U"
grep -q "internalField   uniform (0 0 0)" "$c/0/U"
