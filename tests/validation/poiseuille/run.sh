#!/usr/bin/env bash
# Validation: plane Poiseuille flow in the channel tutorial (SIMPLE, steady) against the exact
# parabola, every cell within 0.1% of the centreline velocity.
#   run.sh <froude command> <scratch dir> hex     the tutorial's 10 x 40 hexahedra (label validation)
#   run.sh <froude command> <scratch dir> prism   80 x 40 squares each split into two triangular
#                                                 prisms (prism_mesh.py; label validation-full)
#   run.sh <froude command> <scratch dir> cyclic  5 x 40 hexahedra, periodic in x (cyclic inlet and
#                                                 outlet, cyclic/ over the tutorial), the pressure
#                                                 drop as a momentum source (label validation)
set -euo pipefail
froude=$1 work=$2 kind=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
case_dir=$work/$kind
cp -r "$root/tutorials/channel" "$case_dir"
if [ "$kind" = cyclic ]; then
    cp -r "$here/cyclic/." "$case_dir/"
fi
if [ "$kind" = hex ] || [ "$kind" = cyclic ]; then
    "$froude" blockMesh -case "$case_dir" > "$case_dir/log.blockMesh"
else
    python3 "$here/prism_mesh.py" "$case_dir" 80 40 same
    sed -i "s/^endTime .*/endTime         30000;/; s/^writeInterval .*/writeInterval   30000;/" "$case_dir/system/controlDict"
fi
"$froude" checkMesh -case "$case_dir" > "$case_dir/log.checkMesh"
"$froude" flow -case "$case_dir" -strict > "$case_dir/log.flow"
grep "SIMPLE solution converged" "$case_dir/log.flow" || echo "note: residualControl not met by endTime"
python3 "$here/compare.py" "$case_dir" 1e-3
