#!/usr/bin/env bash
# Validation (issue 10): the DTCHull tutorial's mesh pre-steps, unmodified (blockMesh, then six
# topoSet + refineMesh -overwrite passes), against OpenFOAM v1912 (reference/ from openfoam.sh):
# point, face, cell and shape counts equal after every pass, checkMesh's worst non-orthogonality
# and skewness within 1e-3.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cp -r "$here/case/system" "$work/" && mkdir -p "$work/constant"
cd "$work"
"$froude" blockMesh -noXdmf > log.blockMesh
"$froude" checkMesh > log.checkMesh.0
for i in 1 2 3 4 5 6; do
    "$froude" topoSet -dict system/topoSetDict.$i > log.topoSet.$i
    "$froude" refineMesh -dict system/refineMeshDict -overwrite > log.refineMesh.$i
    "$froude" checkMesh > log.checkMesh.$i
done
python3 "$here/counts.py" log.checkMesh > counts.csv
python3 "$here/compare.py" counts.csv "$here/reference/openfoam-v1912-counts.csv"
