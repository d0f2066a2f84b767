#!/usr/bin/env bash
# Validation (issues 5 and 8): turbulence on a moving mesh is Galilean invariant. The transient pitzDaily of
# validation_pitzDaily_pimpleFoam (50 steps of 1e-4 s, solvers to 1e-12) with kEpsilon (wall functions) and
# with kOmegaSST (its wall distance recomputed after every move), once on a static mesh and once on the mesh
# translating at V = (3 1 0) m/s as a whole (solidBody linearMotion): the inflow at (10 0 0) + V, the walls
# movingWallVelocity, the fluid starting at V. U - V, p, k, epsilon or omega and nut must equal the static
# run's to 1e-6 of their maxima in every cell (the moving-mesh path, with its face velocity Uf in the ddt
# correction, against the static one with phi).
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
rm -rf "$work"
mkdir -p "$work"
status=0
for model in kEpsilon kOmegaSST; do
    second=$([ "$model" = kEpsilon ] && echo epsilon || echo omega)
    for c in static moving; do
        d=$work/$model-$c
        "$root/tests/validation/pitzDailyPimple/make_case.sh" "$d"
        sed -i -E "s/^( *RASModel +)kEpsilon;/\1$model;/" "$d/constant/turbulenceProperties"
        sed -i "s/^writePrecision .*/writePrecision  15;/" "$d/system/controlDict"
        # bounded: the convection of U less U div(phi). The initial flux (from U at rest with the inflow) is not
        # solenoidal in the inlet cells, and there plain Gauss convects V div(phi) in the moving run: 7.6 % of
        # max |U| apart after one step (in OpenFOAM too); with bounded, 5e-13.
        sed -i "s/div(phi,U)      Gauss linearUpwind grad(U);/div(phi,U)      bounded Gauss linearUpwind grad(U);/" "$d/system/fvSchemes"
        grep -q "bounded Gauss linearUpwind" "$d/system/fvSchemes"
        if [ "$model" = kOmegaSST ]; then
            cp "$root/tutorials/pitzDaily/0/omega" "$d/0/omega"
            sed -i 's/div(phi,epsilon)/div(phi,omega)/' "$d/system/fvSchemes"
            sed -i 's/(U|k|epsilon)/(U|k|omega)/g' "$d/system/fvSolution"
        fi
    done
    m=$work/$model-moving
    cat > "$m/constant/dynamicMeshDict" <<'EOF2'
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh   dynamicMotionSolverFvMesh;
solver          solidBody;
solidBodyCoeffs
{
    solidBodyMotionFunction linearMotion;
    linearMotionCoeffs { velocity (3 1 0); }
}
EOF2
    "$py" - "$m/0/U" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s = s.replace("internalField   uniform (0 0 0);", "internalField   uniform (3 1 0);")
s = re.sub(r"(inlet\s*\{[^}]*value\s+)uniform \(10 0 0\);", r"\1uniform (13 1 0);", s)
for wall in ("upperWall", "lowerWall"):
    s = re.sub(wall + r"\s*\{[^}]*\}", wall + " { type movingWallVelocity; value uniform (3 1 0); }", s)
open(p, "w").write(s)
PY
    grep -q "uniform (13 1 0)" "$m/0/U"
    grep -q "movingWallVelocity" "$m/0/U"
    for c in static moving; do
        d=$work/$model-$c
        "$froude" blockMesh -case "$d" > "$d/log.blockMesh"
        "$froude" flow -case "$d" > "$d/log.flow"
    done
    grep -q "^Mesh motion: the whole mesh" "$m/log.flow"
    "$py" - "$work/$model-static/0.005" "$m/0.005" "$model" "$second" <<'PY' || status=1
import re
import sys

import numpy as np


def field(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*\d+\s*\((.*?)\)\s*;", text, re.S)
    if m.group(1) == "vector":
        return np.array([[float(v) for v in q.split()] for q in re.findall(r"\(([^()]*)\)", m.group(2) + ")")])
    return np.array(m.group(2).split(), dtype=float)


rest, moving, model, second = sys.argv[1:5]
V = np.array([3.0, 1.0, 0.0])
worst = 0.0
parts = []
for name in ("U", "p", "k", second, "nut"):
    a, b = field(f"{rest}/{name}"), field(f"{moving}/{name}")
    if name == "U":
        b = b - V
    e = np.abs(b - a).max() / np.abs(a).max()
    worst = max(worst, e)
    parts.append(f"{name} {e:.1e}")
ok = worst < 1e-6
print(f"{'PASS' if ok else 'FAIL'} ({model}): translating mesh against the mesh at rest, t = 0.005: " + ", ".join(parts) +
      " of each field's maximum (tolerance 1e-6)")
sys.exit(0 if ok else 1)
PY
done
exit $status
