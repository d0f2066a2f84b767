#!/usr/bin/env bash
# Restart of `vof` with a body moving its overset grid (tests/validation/springCylinderVof: the spring-mounted
# cylinder in water under gravity): a run stopped at t = 0.5 (8 digits) and continued to 1 (17 digits)
# writes the same 1/U, p_rgh, alpha.water, phi, polyMesh/points and uniform/rigidBodyMotionState, to the
# last bit, as an uninterrupted run (the face velocity Uf and the old levels from froude/0.5.h5).
#   restart_moving_vof.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
for c in whole split; do
    python3 "$root/tests/validation/springCylinderVof/make_case.py" "$root/tutorials/springCylinder" "$work/$c"
    cp "$work/$c/0/U.orig" "$work/$c/0/U"
    cp "$work/$c/0/zoneID.orig" "$work/$c/0/zoneID"
    sed -i "s/^writePrecision .*/writePrecision  17;/; s/^endTime .*/endTime         1;/; s/^writeInterval .*/writeInterval   0.5;/" "$work/$c/system/controlDict"
    "$froude" blockMesh -case "$work/$c" > "$work/$c/log.blockMesh"
    "$froude" setFields -case "$work/$c" > "$work/$c/log.setFields"
done
"$froude" vof -case "$work/whole" > "$work/whole/log.vof"
sed -i "s/^endTime .*/endTime         0.5;/; s/^writePrecision .*/writePrecision  8;/" "$work/split/system/controlDict"
"$froude" vof -case "$work/split" > "$work/split/log.vof.1"
sed -i "s/^endTime .*/endTime         1;/; s/^writePrecision .*/writePrecision  17;/" "$work/split/system/controlDict"
"$froude" vof -case "$work/split" > "$work/split/log.vof.2"
grep -q "Continuing exactly from froude/0.5.h5" "$work/split/log.vof.2"
for f in U p_rgh alpha.water phi polyMesh/points uniform/rigidBodyMotionState; do
    if ! cmp -s "$work/whole/1/$f" "$work/split/1/$f"; then
        echo "FAIL: 1/$f differs between the whole and the restarted run"
        diff "$work/whole/1/$f" "$work/split/1/$f" | head -6
        exit 1
    fi
done
echo "PASS: 1/{U,p_rgh,alpha.water,phi,polyMesh/points,uniform/rigidBodyMotionState} identical after a restart at 0.5 of a body moving its grid in vof"
