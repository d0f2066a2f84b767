#!/usr/bin/env bash
# Regenerates the OpenFOAM v1912 reference meshes the blockMesh tests compare against.
# Needs OpenFOAM (scripts/install-deps --openfoam). The tutorials' blockMeshDicts are used
# unmodified; only writePrecision is raised to 17 so that points compare to round-off.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
examples=/usr/share/doc/openfoam-examples/examples
set +u; source /usr/share/openfoam/etc/bashrc 2>/dev/null || true; set -u
for tutorial in incompressible/icoFoam/cavity/cavity multiphase/interFoam/laminar/damBreak/damBreak; do
    name=$(basename "$tutorial")
    rm -rf "$here/$name"
    mkdir -p "$here/$name/system"
    cp "$examples/$tutorial/system/blockMeshDict" "$here/$name/system/"
    sed 's/^writePrecision.*/writePrecision  17;/' "$examples/$tutorial/system/controlDict" > "$here/$name/system/controlDict"
done
for dir in "$here"/*/; do
    (cd "$dir" && rm -rf constant && blockMesh > /dev/null && rm -f constant/polyMesh/*Zones.orig)
    # OpenFOAM's checkMesh figures for the quality test (checkMesh needs fvSchemes/fvSolution).
    cp "$examples/incompressible/icoFoam/cavity/cavity/system/fvSchemes" "$examples/incompressible/icoFoam/cavity/cavity/system/fvSolution" "$dir/system/"
    (cd "$dir" && checkMesh 2>/dev/null | sed -n '/^Checking geometry/,/^Mesh OK\|^Failed/p' > checkMesh.log || true)
    rm -rf "$dir/system/fvSchemes" "$dir/system/fvSolution" "$dir/constant/polyMesh/sets"
    echo "regenerated $(basename "$dir")"
done
