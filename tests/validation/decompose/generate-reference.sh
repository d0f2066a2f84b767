#!/usr/bin/env bash
# Regenerates reference/<method>/processorN/constant/polyMesh: OpenFOAM v1912's decomposePar of
# the cavity tutorial with the decomposeParDict files beside this script (needs OpenFOAM:
# scripts/install-deps --openfoam). Only the mesh and addressing files are kept.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../openfoam-env.sh
. "$here/../openfoam-env.sh"
for method in simple hierarchical; do
    case_dir=$work/$method
    cp -r "$here/../../../tutorials/cavity" "$case_dir"
    cp "$here/decomposeParDict.$method" "$case_dir/system/decomposeParDict"
    blockMesh -case "$case_dir" > /dev/null
    decomposePar -case "$case_dir" > /dev/null
    rm -rf "$here/reference/$method"
    for p in "$case_dir"/processor*; do
        mkdir -p "$here/reference/$method/$(basename "$p")/constant"
        cp -r "$p/constant/polyMesh" "$here/reference/$method/$(basename "$p")/constant/"
    done
done
echo "wrote $here/reference"
