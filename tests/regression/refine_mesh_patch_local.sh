#!/usr/bin/env bash
# refineMesh with coordinateSystem patchLocal (OpenFOAM's refineMeshDict, unmodified keys) on a
# quarter annulus: split in the inner wall's normal direction, 120 -> 240 hexahedra and 429 points
# (OpenFOAM v1912's refineMesh on the same mesh and dictionary gives the same counts); a patch that
# does not exist and a zero tan1 are errors naming the key, and nothing is written.
#   refine_mesh_patch_local.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
rm -rf "$work"
mkdir -p "$work/system"
cd "$work"
cat > system/blockMeshDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
vertices ( (1 0 0) (3 0 0) (0 3 0) (0 1 0) (1 0 0.2) (3 0 0.2) (0 3 0.2) (0 1 0.2) );
blocks ( hex (0 1 2 3 4 5 6 7) (6 10 2) simpleGrading (1 1 1) );
edges ( arc 1 2 (2.1213203 2.1213203 0) arc 0 3 (0.70710678 0.70710678 0) arc 5 6 (2.1213203 2.1213203 0.2) arc 4 7 (0.70710678 0.70710678 0.2) );
boundary ( inner { type wall; faces ((0 4 7 3)); } outer { type patch; faces ((1 2 6 5)); }
  sides { type patch; faces ((0 1 5 4) (3 7 6 2)); } frontBack { type patch; faces ((0 3 2 1) (4 5 6 7)); } );
DICT
cat > system/controlDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application refineMesh; startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1; writeControl timeStep; writeInterval 1;
DICT
cat > system/topoSetDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }
actions ( { name c0; type cellSet; action new; source boxToCell; box (-10 -10 -10) (10 10 10); } );
DICT
cat > system/refineMeshDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object refineMeshDict; }
set c0;
coordinateSystem patchLocal;
globalCoeffs { tan1 (1 0 0); tan2 (0 1 0); }
patchLocalCoeffs { patch inner; tan1 (0 0 1); }
directions ( normal );
useHexTopology no;
geometricCut yes;
writeMesh no;
DICT
"$froude" blockMesh > log.blockMesh
"$froude" topoSet > log.topoSet
cp -r constant/polyMesh polyMesh.before
# expect_error <pattern> <sed script for refineMeshDict>: refineMesh fails naming the key, the mesh is untouched.
expect_error() {
    cp system/refineMeshDict refineMeshDict.good
    sed -i "$2" system/refineMeshDict
    if "$froude" refineMesh -overwrite > log.bad 2>&1; then echo "FAIL: refineMesh accepted: $2"; exit 1; fi
    grep -q "$1" log.bad || { echo "FAIL: no '$1' in:"; cat log.bad; exit 1; }
    diff -r polyMesh.before constant/polyMesh > /dev/null || { echo "FAIL: the mesh was written after an error"; exit 1; }
    cp refineMeshDict.good system/refineMeshDict
    echo "error as expected: $(grep -m1 error log.bad)"
}
expect_error "there is no patch 'nosuch'" 's/patch inner;/patch nosuch;/'
expect_error "patchLocalCoeffs / tan1" 's/tan1 (0 0 1); }/tan1 (0 0 0); }/'
"$froude" refineMesh -overwrite > log.refineMesh
"$froude" checkMesh > log.checkMesh
grep -q "^    cells: *240$" log.checkMesh && grep -q "^    hexahedra: *240$" log.checkMesh && grep -q "^    points: *429$" log.checkMesh ||
    { echo "FAIL: expected 240 hexahedra and 429 points:"; grep -E "points:|cells:|hexahedra:" log.checkMesh; exit 1; }
grep -q "Mesh OK" log.checkMesh || { echo "FAIL: checkMesh"; exit 1; }
echo "PASS: 120 -> 240 hexahedra, 429 points, split along the inner wall's normals"
