#!/usr/bin/env bash
# Regenerates reference/<method>/processorN/constant/polyMesh: OpenFOAM v1912's decomposePar of
# the cavity tutorial with the decomposeParDict files beside this script, and reference/twoBlocks
# (tests/data/blockMesh/twoBlocks, cell zones) (needs OpenFOAM:
# scripts/install-deps --openfoam). Only the mesh and addressing files are kept.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../openfoam-env.sh
. "$here/../openfoam-env.sh"

# keep_processor_meshes <case> <name>: reference/<name>/processorN/constant/polyMesh from the case.
keep_processor_meshes() {
    rm -rf "$here/reference/$2"
    for p in "$1"/processor*; do
        mkdir -p "$here/reference/$2/$(basename "$p")/constant"
        cp -r "$p/constant/polyMesh" "$here/reference/$2/$(basename "$p")/constant/"
    done
}
for method in simple hierarchical; do
    case_dir=$work/$method
    cp -r "$here/../../../tutorials/cavity" "$case_dir"
    cp "$here/decomposeParDict.$method" "$case_dir/system/decomposeParDict"
    blockMesh -case "$case_dir" > /dev/null
    decomposePar -case "$case_dir" > /dev/null
    keep_processor_meshes "$case_dir" "$method"
done
# A two-block mesh with cell zones (OpenFOAM's own blockMesh output, tests/data): hierarchical (2 1 1).
case_dir=$work/twoBlocks
cp -r "$here/../../data/blockMesh/twoBlocks" "$case_dir"
cp "$here/../../../tutorials/cavity/system/controlDict" "$case_dir/system/"
cp "$here/decomposeParDict.twoBlocks" "$case_dir/system/decomposeParDict"
mkdir -p "$case_dir/0"
decomposePar -case "$case_dir" > /dev/null
keep_processor_meshes "$case_dir" twoBlocks
echo "wrote $here/reference"
