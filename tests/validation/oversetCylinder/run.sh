#!/usr/bin/env bash
# Validation (issue 8): laminar flow past a circular cylinder at Re = 100 on the overset tutorial's
# grids (tutorials/oversetCylinder): Strouhal number and mean drag coefficient against the
# literature, St = 0.165 and Cd = 1.33 to 1.35 (Park, Kwon and Choi 1998; Williamson 1996 for St),
# each within `tolerance` (a fraction), and zero orphans.
#   run.sh <froude command> <scratch dir> coarse   background cells of 0.2 D, O-grid 48 x 20 out to 2.5 D (thick
#                                                 enough for that background to be cut under it), 90 s (CI, 5%)
#   run.sh <froude command> <scratch dir> full     the tutorial's mesh (0.1 D, 96 x 30), 100 s (2%)
#   run.sh <froude command> <scratch dir> conforming   the same domain as one conforming mesh of the same
#                                                 resolution (conforming_mesh.py: 0.1 D, an O-grid of 120 x 30
#                                                 to the square |x|, |y| <= 1.5; 43 844 cells), 100 s (2%)
#   run.sh <froude command> <scratch dir> conforming-coarse   the same at 0.2 D (11 691 cells), 90 s (5%)
# The conforming meshes are symmetric and shed late from a symmetric start: a sideways push on the wake
# (vectorSemiImplicitSource, 0.05 m/s^2 in cellZone `wake` for the first 5 s) starts the shedding.
set -euo pipefail
froude=$1 work=$2 kind=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
case_dir=$work/$kind
cp -r "$root/tutorials/oversetCylinder" "$case_dir"
cd "$case_dir"
rm -rf constant/polyMesh froude postProcessing log.* ./*.png ./*.xdmf 0.[0-9]* [1-9]*  # a user's earlier run
cp 0/U.orig 0/U
cp 0/zoneID.orig 0/zoneID
if [ "$kind" = conforming ] || [ "$kind" = conforming-coarse ]; then
    # One piece of mesh: no overset (dynamicMeshDict, zoneID, the interpolation scheme) and the same run.
    rm -f constant/dynamicMeshDict 0/zoneID
    python3 -c '
import re
p = "system/fvSchemes"
s = open(p).read()
open(p, "w").write(re.sub(r"oversetInterpolation\s*\{[^}]*\}\s*", "", s))'
    cat > constant/fvOptions <<'EOF2'
FoamFile { version 2.0; format ascii; class dictionary; location "constant"; object fvOptions; }
// A sideways push on the wake for the first 5 s: the symmetric mesh and start would otherwise shed late.
wakeKick
{
    type            vectorSemiImplicitSource;
    timeStart       0;
    duration        5;
    selectionMode   cellZone;
    cellZone        wake;
    volumeMode      specific;
    injectionRateSuSp { U ((0 0.05 0) 0); }
}
EOF2
    if [ "$kind" = conforming ]; then
        python3 "$here/conforming_mesh.py" .
        sed -i "s/^endTime .*/endTime         100;/; s/^writeInterval .*/writeInterval   100;/" system/controlDict
        tol=0.02 from=50
    else
        python3 "$here/conforming_mesh.py" . 0.2 15 20
        sed -i "s/^endTime .*/endTime         90;/; s/^writeInterval .*/writeInterval   90;/" system/controlDict
        tol=0.05 from=45
    fi
elif [ "$kind" = coarse ]; then
    python3 makeBlockMeshDict.py 0.2 48 20 2.5
    sed -i "s/^endTime .*/endTime         90;/; s/^writeInterval .*/writeInterval   90;/" system/controlDict
    tol=0.05 from=45
else
    python3 makeBlockMeshDict.py
    sed -i "s/^endTime .*/endTime         100;/; s/^writeInterval .*/writeInterval   100;/" system/controlDict
    tol=0.02 from=50
fi
"$froude" blockMesh -case . > log.blockMesh
case $kind in conforming*) ;; *) "$froude" setFields -case . > log.setFields ;; esac
"$froude" flow -case . -strict > log.flow
if [ "${kind#conforming}" = "$kind" ]; then
    grep -m1 "^Overset:.*orphans" log.flow
    grep -q "^Overset:.* 0 orphans" log.flow || { echo "FAIL: orphans"; exit 1; }
fi
grep "continuity errors" log.flow | tail -1
grep "interface flux imbalance" log.flow | tail -1 || true  # none on a conforming mesh
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" "$here/check.py" postProcessing/forceCoeffs/0/coefficient.dat "$from" "$tol"
