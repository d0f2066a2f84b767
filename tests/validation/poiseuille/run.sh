#!/usr/bin/env bash
# Validation: plane Poiseuille flow in the channel tutorial (SIMPLE, steady) against the exact
# parabola, every cell within 0.1% of the centreline velocity.
#   run.sh <froude command> <scratch dir> hex     the tutorial's 10 x 40 hexahedra (label validation)
#   run.sh <froude command> <scratch dir> prism   80 x 40 squares each split into two triangular
#                                                 prisms (prism_mesh.py; label validation-full)
#   run.sh <froude command> <scratch dir> cyclic  5 x 40 hexahedra, periodic in x (cyclic inlet and
#                                                 outlet, cyclic/ over the tutorial), the pressure
#                                                 drop as a momentum source (label validation)
#   run.sh <froude command> <scratch dir> meanVelocityForce   the same driven at the exact mean
#                                                 velocity (meanVelocityForce); the gradient found
#                                                 within 0.5 % of G as well
set -euo pipefail
froude=$1 work=$2 kind=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
case_dir=$work/$kind
cp -r "$root/tutorials/channel" "$case_dir"
if [ "$kind" = cyclic ] || [ "$kind" = meanVelocityForce ]; then
    cp -r "$here/cyclic/." "$case_dir/"
fi
if [ "$kind" = meanVelocityForce ]; then
    cp -r "$here/meanVelocityForce/." "$case_dir/"
fi
if [ "$kind" != prism ]; then
    "$froude" blockMesh -case "$case_dir" > "$case_dir/log.blockMesh"
else
    python3 "$here/prism_mesh.py" "$case_dir" 80 40 same
    sed -i "s/^endTime .*/endTime         30000;/; s/^writeInterval .*/writeInterval   30000;/" "$case_dir/system/controlDict"
fi
"$froude" checkMesh -case "$case_dir" > "$case_dir/log.checkMesh"
"$froude" flow -case "$case_dir" -strict > "$case_dir/log.flow"
grep "SIMPLE solution converged" "$case_dir/log.flow" || echo "note: residualControl not met by endTime"
python3 "$here/compare.py" "$case_dir" 1e-3
if [ "$kind" = meanVelocityForce ]; then
    # The driving gradient the source settled on, against the exact G = 0.08 m/s^2.
    grep "Pressure gradient source" "$case_dir/log.flow" | tail -1 | python3 -c '
import sys
g = float(sys.stdin.read().split("pressure gradient = ")[1])
err = abs(g - 0.08) / 0.08
print("%s: pressure gradient %.9g, exact 0.08, difference %.3g %%, tolerance 0.5 %%" % ("PASS" if err <= 5e-3 else "FAIL", g, 100 * err))
sys.exit(0 if err <= 5e-3 else 1)'
fi
