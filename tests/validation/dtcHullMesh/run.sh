#!/usr/bin/env bash
# Validation (issue 10): the DTCHull tutorial's mesh pre-steps, unmodified (blockMesh, then six
# topoSet + refineMesh -overwrite passes), against OpenFOAM v1912 (reference/ from openfoam.sh):
# point, face, cell and shape counts equal after every pass, checkMesh's worst non-orthogonality
# and skewness within 1e-3. With `castellate`, then surfaceFeatureExtract and snappyHexMesh's
# castellation (the tutorial's snappyHexMeshDict with snap and addLayers off), against OpenFOAM's
# castellated mesh: cells, faces, distinct points and patch sizes equal (needs DTC-scaled.stl.gz
# from the openfoam-examples package).
#   run.sh <froude command> <scratch dir> [castellate]
set -euo pipefail
froude=$1 work=$2 stage=${3:-refine}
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
[ "$stage" = castellate ] || exit 0
py=python3   # numpy: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
mkdir -p constant/triSurface
cp /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz constant/triSurface/
"$froude" surfaceFeatureExtract > log.surfaceFeatureExtract
zcat system/snappyHexMeshDict.gz | sed 's/^snap  *true;/snap false;/; s/^addLayers  *true;/addLayers false;/' > system/snappyHexMeshDict.castellated
"$froude" snappyHexMesh -dict system/snappyHexMeshDict.castellated -overwrite > log.snappyHexMesh
"$froude" checkMesh > log.checkMesh.castellated
"$py" "$here/compare_castellated.py" compare log.checkMesh.castellated constant/polyMesh/points "$here/reference/openfoam-v1912-castellated.csv"
