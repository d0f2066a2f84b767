#!/usr/bin/env bash
# Validation: the unmodified OpenFOAM cavity tutorial run with Froude (blockMesh, flow) against
# OpenFOAM v1912's icoFoam result at t = 0.5 (reference/, made by generate-reference.sh).
# Tolerance: 1e-4 in U (max over cells and components), as the finite-volume core issue asks.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
cp -r "$root/tutorials/cavity" "$work/"
cd "$work/cavity"
"$froude" blockMesh -case . > log.blockMesh
"$froude" flow -case . -strict > log.flow
python3 "$here/../compare_fields.py" "$here/reference/0.5/U" 0.5/U 1e-4
python3 "$here/../compare_fields.py" "$here/reference/0.5/p" 0.5/p 1e-4
