#!/usr/bin/env bash
# Validation (issue 10): the DTCHull tutorial's mesh pre-steps, unmodified (blockMesh, then six
# topoSet + refineMesh -overwrite passes), against OpenFOAM v1912 (reference/ from openfoam.sh):
# point, face, cell and shape counts equal after every pass, checkMesh's worst non-orthogonality
# and skewness within 1e-3. With `castellate`, then surfaceFeatureExtract and snappyHexMesh's
# castellation (the tutorial's snappyHexMeshDict with snap and addLayers off), against OpenFOAM's
# castellated mesh: cells, faces, distinct points and patch sizes equal (needs DTC-scaled.stl.gz
# from the openfoam-examples package).
# With `snap`, snappyHexMesh with snapping (addLayers off) against the issue's targets: the
# castellated cell count, the wetted area below z = 0.244 m within 0.5 % of the surface's, max
# non-orthogonality not above 69.96 and no face skewness above 4 (validation-full: the skewness
# target is not met yet, see docs/VALIDATION.md).
# With `layers`, the tutorial's snappyHexMeshDict unmodified (layers on the hull) against the
# issue's targets: cells within 10 % of OpenFOAM's 845,539, hull layer coverage not below
# OpenFOAM's (2.87 of 3 layers, 95.6 % of the thickness), checkMesh passing with max
# non-orthogonality <= 69.96 and skewness <= 4, the wetted area within 0.5 % (validation-full:
# the coverage and skewness targets are not met yet, see docs/VALIDATION.md).
#   run.sh <froude command> <scratch dir> [castellate|snap|layers]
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
[ "$stage" = refine ] && exit 0
py=python3   # numpy: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
mkdir -p constant/triSurface
cp /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz constant/triSurface/
"$froude" surfaceFeatureExtract > log.surfaceFeatureExtract
if [ "$stage" = castellate ]; then
    zcat system/snappyHexMeshDict.gz | sed 's/^snap  *true;/snap false;/; s/^addLayers  *true;/addLayers false;/' > system/snappyHexMeshDict.castellated
    "$froude" snappyHexMesh -dict system/snappyHexMeshDict.castellated -overwrite > log.snappyHexMesh
    "$froude" checkMesh > log.checkMesh.castellated
    "$py" "$here/compare_castellated.py" compare log.checkMesh.castellated constant/polyMesh/points "$here/reference/openfoam-v1912-castellated.csv"
    exit 0
fi
if [ "$stage" = layers ]; then
    zcat system/snappyHexMeshDict.gz > system/snappyHexMeshDict
    "$froude" snappyHexMesh -overwrite > log.snappyHexMesh
    "$froude" checkMesh > log.checkMesh.layers || true   # its verdict is one of the checks below
    status=0
    "$py" "$here/wetted_area.py" constant/polyMesh hull constant/triSurface/DTC-scaled.stl.gz 0.244 0 --max-percent 0.5 || status=1
    "$py" "$here/targets.py" layers log.checkMesh.layers log.snappyHexMesh || status=1
    exit $status
fi
zcat system/snappyHexMeshDict.gz | sed 's/^addLayers  *true;/addLayers false;/' > system/snappyHexMeshDict.snapped
"$froude" snappyHexMesh -dict system/snappyHexMeshDict.snapped -overwrite > log.snappyHexMesh
"$froude" checkMesh > log.checkMesh.snapped || true   # its verdict is one of the checks below
"$py" "$here/wetted_area.py" constant/polyMesh hull constant/triSurface/DTC-scaled.stl.gz 0.244 0 --max-percent 0.5
"$py" "$here/targets.py" snapped log.checkMesh.snapped
