#!/usr/bin/env bash
# Regenerates reference/openfoam-v1912-counts.csv: OpenFOAM v1912's blockMesh and six topoSet +
# refineMesh passes on the DTCHull tutorial's dictionaries (needs the openfoam package), with
# checkMesh's counts and quality after each pass; then its surfaceFeatureExtract and snappyHexMesh's
# castellation (snap and addLayers off), reference/openfoam-v1912-castellated.csv.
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
# The castellation stage: snappyHexMesh with snap and addLayers off.
mkdir -p constant/triSurface
cp /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz constant/triSurface/
surfaceFeatureExtract > log.surfaceFeatureExtract 2>&1
zcat system/snappyHexMeshDict.gz | sed 's/^snap  *true;/snap false;/; s/^addLayers  *true;/addLayers false;/' > system/snappyHexMeshDict
snappyHexMesh -overwrite > log.snappyHexMesh 2>&1
checkMesh > log.checkMesh.castellated 2>&1
/usr/bin/python3 "$here/compare_castellated.py" measure log.checkMesh.castellated constant/polyMesh/points > "$here/reference/openfoam-v1912-castellated.csv"
