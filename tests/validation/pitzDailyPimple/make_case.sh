#!/usr/bin/env bash
# OpenFOAM's pimpleFoam RAS pitzDaily tutorial (kEpsilon, transient PIMPLE with 2 correctors),
# copied from OpenFOAM's examples (needs openfoam-examples: scripts/install-deps --openfoam) or
# from the committed copy of its case files, run for 50 fixed steps of 1e-4 s with every linear
# solver converged to 1e-12 (PCG/DIC for p), so that two codes can be compared to round-off.
#   make_case.sh <case dir>
set -euo pipefail
dir=$1
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir"
cp -r "$here/case" "$dir"
sed -i -E 's/^endTime .*/endTime         0.005;/; s/^adjustTimeStep .*/adjustTimeStep  no;/; s/^writeControl .*/writeControl    timeStep;/; s/^writeInterval .*/writeInterval   50;/; s/^writePrecision .*/writePrecision  10;/' "$dir/system/controlDict"
python3 - "$dir/system/fvSolution" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s, n1 = re.subn(r"solver\s+GAMG;\s*tolerance\s+1e-7;\s*relTol\s+0.01;\s*smoother\s+DICGaussSeidel;", "solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0;", s)
s, n2 = re.subn(r"tolerance\s+1e-05;\s*relTol\s+0.1;", "tolerance 1e-12; relTol 0; maxIter 2000;", s)
assert n1 == 1 and n2 == 1, "the tutorial's fvSolution changed"
open(p, "w").write(s)
PY
