#!/usr/bin/env bash
# Validation (issue 8, moving meshes): Galilean invariance of the moving-mesh discretisation. The
# cavity tutorial (icoFoam's algorithm, 0.5 s) on a mesh translating at V = (0.3 -0.2 0) m/s as a
# whole (dynamicMotionSolverFvMesh, solidBody, linearMotion), its fixed walls movingWallVelocity,
# its lid at (1 0 0) + V, the fluid starting at V: the velocity relative to the mesh, U - V, and p
# must equal the cavity at rest to the solver's tolerance (1e-6 of the largest |U| and |p|).
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
for c in static moving; do
    cp -r "$root/tutorials/cavity" "$work/$c"
    sed -i "s/^writePrecision .*/writePrecision  14;/" "$work/$c/system/controlDict"
done
cat > "$work/moving/constant/dynamicMeshDict" <<'EOF2'
FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh   dynamicMotionSolverFvMesh;
solver          solidBody;
solidBodyCoeffs
{
    solidBodyMotionFunction linearMotion;
    linearMotionCoeffs { velocity (0.3 -0.2 0); }
}
EOF2
python3 - "$work/moving/0/U" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s = s.replace("internalField   uniform (0 0 0);", "internalField   uniform (0.3 -0.2 0);")
s = re.sub(r"movingWall\s*\{[^}]*\}", "movingWall { type fixedValue; value uniform (1.3 -0.2 0); }", s)
s = re.sub(r"fixedWalls\s*\{[^}]*\}", "fixedWalls { type movingWallVelocity; value uniform (0 0 0); }", s)
open(p, "w").write(s)
PY
grep -q "uniform (0.3 -0.2 0)" "$work/moving/0/U"
grep -q movingWallVelocity "$work/moving/0/U"
for c in static moving; do
    "$froude" blockMesh -case "$work/$c" > "$work/$c/log.blockMesh"
    "$froude" flow -case "$work/$c" -strict > "$work/$c/log.flow"
done
grep -q "^Mesh motion: the whole mesh" "$work/moving/log.flow"
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" - "$work" <<'PY'
import re
import sys

import numpy as np


def field(path, vector):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*\d+\s*\((.*?)\)\s*;", text, re.S)
    if vector:
        return np.array([[float(v) for v in q.split()] for q in re.findall(r"\(([^()]*)\)", m.group(1) + ")")])
    return np.array(m.group(1).split(), dtype=float)


work = sys.argv[1]
V = np.array([0.3, -0.2, 0.0])
Us, Um = field(f"{work}/static/0.5/U", True), field(f"{work}/moving/0.5/U", True)
ps, pm = field(f"{work}/static/0.5/p", False), field(f"{work}/moving/0.5/p", False)
eu = np.abs(Um - V - Us).max() / np.abs(Us).max()
ep = np.abs(pm - ps).max() / np.abs(ps).max()
ok = eu < 1e-6 and ep < 1e-6
print(f"{'PASS' if ok else 'FAIL'}: translating cavity against the cavity at rest, t = 0.5: max |U - V - U_rest| = {eu:.2e} of max |U|, "
      f"max |p - p_rest| = {ep:.2e} of max |p| (tolerance 1e-6)")
sys.exit(0 if ok else 1)
PY
