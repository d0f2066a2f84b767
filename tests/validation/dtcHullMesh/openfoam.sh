#!/usr/bin/env bash
# Regenerates reference/openfoam-v1912-counts.csv: OpenFOAM v1912's blockMesh and six topoSet +
# refineMesh passes on the DTCHull tutorial's dictionaries (needs the openfoam package), with
# checkMesh's counts and quality after each pass.
#   openfoam.sh <scratch dir>
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$1
rm -rf "$work" && mkdir -p "$work" && cp -r "$here/case/system" "$work/" && mkdir -p "$work/constant"
tutorial=/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/RAS/DTCHull
cp "$tutorial/system/controlDict" "$tutorial/system/fvSchemes" "$tutorial/system/fvSolution" "$work/system/"  # OpenFOAM needs them to start
cd "$work"
set +u
source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true
set -u
blockMesh > log.blockMesh 2>&1
checkMesh > log.checkMesh.0 2>&1
for i in 1 2 3 4 5 6; do
    topoSet -dict system/topoSetDict.$i > log.topoSet.$i 2>&1
    refineMesh -dict system/refineMeshDict -overwrite > log.refineMesh.$i 2>&1
    checkMesh > log.checkMesh.$i 2>&1
done
python3 "$here/counts.py" log.checkMesh > "$here/reference/openfoam-v1912-counts.csv"
