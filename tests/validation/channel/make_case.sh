#!/usr/bin/env bash
# Makes a copy of tutorials/channel for the OpenFOAM comparison: `hex` (the tutorial's blockMesh)
# or `prism` (20 x 20 cells of 0.1 x 0.05 m, each split into two triangular prisms: faces up to
# 26.6 degrees non-orthogonal, with one non-orthogonal corrector). The mesh is written by
# ../poiseuille/prism_mesh.py or by the given blockMesh command.
#   make_case.sh <dir> hex|prism <blockMesh command...>
set -euo pipefail
dir=$1 kind=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$dir"
cp -r "$root/tutorials/channel" "$dir"
rm -f "$dir/Allrun" "$dir/Allclean" "$dir/plot.py"
if [ "$kind" = hex ]; then
    (cd "$dir" && "$@" > log.blockMesh 2>&1)
else
    python3 "$here/../poiseuille/prism_mesh.py" "$dir" 20 20 same > /dev/null
    sed -i "s/nNonOrthogonalCorrectors 0;/nNonOrthogonalCorrectors 1;/" "$dir/system/fvSolution"
fi
