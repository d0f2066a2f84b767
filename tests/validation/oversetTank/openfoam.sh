#!/usr/bin/env bash
# The overset tank cases run by OpenFOAM v1912's overInterDyMFoam (Debian packages openfoam and
# openfoam-examples; not a build dependency), for the comparison in docs/VALIDATION.md: the same case
# directory make_case.py writes, with what OpenFOAM needs besides (a motion solver with no zones for a
# static overset mesh, oversetInterpolationSuppressed, fluxRequired, `value` on the overset patches),
# meshed and set by OpenFOAM's own blockMesh and setFields; prints max |U| in the water and the air at
# 1 and 2 s and the mean phase fraction over all cells at the start and the end.
#   openfoam.sh <scratch dir> crossing|box
set -euo pipefail
work=$1 kind=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$(dirname "$work")"
case $kind in
    crossing) python3 "$here/make_case.py" "$root/tutorials/hydrostaticTank" "$work" ;;
    box) python3 "$here/make_case.py" "$root/tutorials/hydrostaticTank" "$work" box ;;
    *) echo "usage: openfoam.sh <dir> crossing|box" >&2; exit 2 ;;
esac
cd "$work"
printf 'solver multiSolidBodyMotionSolver;\nmultiSolidBodyMotionSolverCoeffs { }\n' >> constant/dynamicMeshDict
printf 'oversetInterpolationSuppressed { grad(p_rgh); surfaceIntegrate(phiHbyA); }\nfluxRequired { default no; p_rgh; pcorr; alpha.water; }\n' >> system/fvSchemes
for f in U p_rgh alpha.water.orig zoneID; do sed -i 's/type overset;/type overset; value $internalField;/' "0/$f"; done
sed -i 's/^endTime .*/endTime 2;/; s/^writeInterval .*/writeInterval 1;/; s/^application .*/application overInterDyMFoam;/' system/controlDict
bash -c 'set +u; source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1
    blockMesh > log.blockMesh 2>&1 && cp 0/alpha.water.orig 0/alpha.water && setFields > log.setFields 2>&1 && overInterDyMFoam > log.overInterDyMFoam 2>&1'
grep -m1 -A2 "calculated   :" log.overInterDyMFoam
python3 check.py 1
python3 check.py 2
grep "Phase-1 volume fraction" log.overInterDyMFoam | sed -n '1p;$p'
