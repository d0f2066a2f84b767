#!/usr/bin/env bash
# Validation (issues 4 and 8): still water in a closed tank (tutorials/hydrostaticTank) with an
# overset component grid in it (make_case.py), 2 s of `vof`; p_rgh's reference height hRef at the
# still-water level, so that p_rgh is continuous across the free surface.
#   coincident  the component unrotated, its cells on the background's (weights 1), the free surface
#               crossing its fringes and the hole it cuts: the water stays at rest, max |U| < 1e-6 m/s
#               in the water and < 1e-4 m/s in the air (the hydrostatic tank's criterion), and the
#               water volume keeps its 8 logged digits;
#   submerged   the component rotated 20 degrees and 1.5 times finer, the free surface (0.8 m) above
#               it: the same criteria (interpolation in one phase is exact for still water);
#   moving      the submerged case with the component oscillating, x = 0.05 sin(2 pi t), y = 0.03 sin(2 pi t)
#               (solidBody motion, connectivity every step): the same criteria (the exact solution is
#               still the water at rest);
#   crossing    the rotated component with the free surface (0.4125 m) across it: the water volume
#               within 1 % after 2 s (interpolating a fraction across non-matching grids creates or
#               destroys water: measured, see docs/VALIDATION.md);
#   box         the component a ring round a fixed box that pierces the free surface (make_case.py box: a
#               hull's grid in miniature; the box's wall cuts the hole): the water volume within 1 %;
#   overlap     the crossing case with `priorityHoles no` (only walls cut holes, OpenFOAM's way): the
#               background stays whole and conserves, the component's fringe takes the background's
#               interface: the water volume within 1 %.
# The water volume is `vof`'s "Phase-1 volume" line: over the cells that partition the tank (calculated
# cells not under a calculated cell of a higher-priority grid), so the overlap counts once.
#   run.sh <froude command> <scratch dir> coincident|submerged|moving|crossing|overlap|box
set -euo pipefail
froude=$1 work=$2 kind=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$(dirname "$work")"
level=0.4125
case $kind in
    coincident) python3 "$here/make_case.py" "$root/tutorials/hydrostaticTank" "$work" 40 40 20 16 0 0.425 ;;
    submerged|moving) python3 "$here/make_case.py" "$root/tutorials/hydrostaticTank" "$work"; level=0.8 ;;
    crossing|overlap) python3 "$here/make_case.py" "$root/tutorials/hydrostaticTank" "$work" ;;
    box) python3 "$here/make_case.py" "$root/tutorials/hydrostaticTank" "$work" box ;;
    *) echo "usage: run.sh <froude> <dir> coincident|submerged|moving|crossing|overlap|box" >&2; exit 2 ;;
esac
cd "$work"
sed -i "s/0.4125/$level/" system/setFieldsDict constant/hRef
sed -i 's/^endTime .*/endTime 2;/; s/^writeInterval .*/writeInterval 1;/' system/controlDict
if [ "$kind" = overlap ]; then
    sed -i 's/^    method          inverseDistance;/    method          inverseDistance;\n    priorityHoles   no;/' system/fvSchemes
    grep -q "priorityHoles   no" system/fvSchemes
fi
if [ "$kind" = moving ]; then
    cat >> constant/dynamicMeshDict <<'DICT'
solver          multiSolidBodyMotionSolver;
multiSolidBodyMotionSolverCoeffs
{
    component
    {
        solidBodyMotionFunction oscillatingLinearMotion;
        oscillatingLinearMotionCoeffs { amplitude (0.05 0.03 0); omega 6.283185307179586; }
    }
}
DICT
fi
"$froude" blockMesh > log.blockMesh
cp 0/alpha.water.orig 0/alpha.water
"$froude" setFields -strict > log.setFields
"$froude" vof -strict > log.vof
grep -m2 "^Overset:" log.vof
python3 - log.vof "$kind" <<'PY'
import re, sys
volumes = [float(m.group(1)) for m in re.finditer(r"^Phase-1 volume = (\S+) m\^3", open(sys.argv[1]).read(), re.M)]
change = volumes[-1] / volumes[0] - 1
tol = 0.01 if sys.argv[2] in ("crossing", "overlap", "box") else 1e-8
print(f"water volume (the cells partitioning the tank): {volumes[0]:.8g} -> {volumes[-1]:.8g} m^3 after 2 s, change {change:.3g} (tolerance {tol:g})")
sys.exit(0 if abs(change) <= tol else "FAIL")
PY
if [ "$kind" = crossing ] || [ "$kind" = overlap ] || [ "$kind" = box ]; then
    python3 check.py 2
else
    python3 check.py 2 1e-6 1e-4
fi
echo PASS
