#!/usr/bin/env bash
# Restart on a moving overset mesh (the translating cylinder of validation_overset_galilean, 3 s):
# a run stopped at t = 1.5 (8 digits) and continued to 3 (17 digits) writes the same 3/U, 3/p,
# 3/phi and 3/polyMesh/points, to the last bit, as an uninterrupted run: the points come from the
# motion at the time, the face velocity Uf and the old levels from froude/1.5.h5, the zoneID from 1.5/.
# The same for a body moving its grid (tutorials/springCylinder), its state from 0.5/uniform/rigidBodyMotionState.
#   restart_moving.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
for c in whole split; do
    "$root/tests/validation/oversetGalilean/make_case.sh" "$work/$c" moving
    sed -i "s/^writePrecision .*/writePrecision  17;/; s/^endTime .*/endTime         3;/; s/^writeInterval .*/writeInterval   1.5;/" "$work/$c/system/controlDict"
    "$froude" blockMesh -case "$work/$c" > "$work/$c/log.blockMesh"
    "$froude" setFields -case "$work/$c" > "$work/$c/log.setFields"
done
"$froude" flow -case "$work/whole" > "$work/whole/log.flow"
sed -i "s/^endTime .*/endTime         1.5;/; s/^writePrecision .*/writePrecision  8;/" "$work/split/system/controlDict"
"$froude" flow -case "$work/split" > "$work/split/log.flow.1"
sed -i "s/^endTime .*/endTime         3;/; s/^writePrecision .*/writePrecision  17;/" "$work/split/system/controlDict"
"$froude" flow -case "$work/split" > "$work/split/log.flow.2"
grep -q "Continuing exactly from froude/1.5.h5" "$work/split/log.flow.2"
for f in U p phi polyMesh/points; do
    if ! cmp -s "$work/whole/3/$f" "$work/split/3/$f"; then
        echo "FAIL: 3/$f differs between the whole and the restarted run"
        diff "$work/whole/3/$f" "$work/split/3/$f" | head -6
        exit 1
    fi
done
echo "PASS: 3/{U,p,phi,polyMesh/points} identical after a restart at 1.5 on the moving overset mesh"

# A body moving its grid (tutorials/springCylinder, rigidBodyMotion): stopped at 0.5 and continued to 1, the
# same fields, points and rigid-body state (uniform/rigidBodyMotionState: joints and the fluid wrench in use).
for c in body-whole body-split; do
    cp -r "$root/tutorials/springCylinder" "$work/$c"
    cp "$work/$c/0/U.orig" "$work/$c/0/U"
    cp "$work/$c/0/zoneID.orig" "$work/$c/0/zoneID"
    sed -i "s/^writePrecision .*/writePrecision  17;/; s/^endTime .*/endTime         1;/; s/^writeInterval .*/writeInterval   0.5;/" "$work/$c/system/controlDict"
    "$froude" blockMesh -case "$work/$c" > "$work/$c/log.blockMesh"
    "$froude" setFields -case "$work/$c" > "$work/$c/log.setFields"
done
"$froude" flow -case "$work/body-whole" > "$work/body-whole/log.flow"
sed -i "s/^endTime .*/endTime         0.5;/; s/^writePrecision .*/writePrecision  8;/" "$work/body-split/system/controlDict"
"$froude" flow -case "$work/body-split" > "$work/body-split/log.flow.1"
sed -i "s/^endTime .*/endTime         1;/; s/^writePrecision .*/writePrecision  17;/" "$work/body-split/system/controlDict"
"$froude" flow -case "$work/body-split" > "$work/body-split/log.flow.2"
grep -q "Continuing exactly from froude/0.5.h5" "$work/body-split/log.flow.2"
for f in U p phi polyMesh/points uniform/rigidBodyMotionState; do
    if ! cmp -s "$work/body-whole/1/$f" "$work/body-split/1/$f"; then
        echo "FAIL: 1/$f differs between the whole and the restarted run of the body"
        diff "$work/body-whole/1/$f" "$work/body-split/1/$f" | head -6
        exit 1
    fi
done
echo "PASS: 1/{U,p,phi,polyMesh/points,uniform/rigidBodyMotionState} identical after a restart at 0.5 of a body moving its grid"
