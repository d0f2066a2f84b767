#!/usr/bin/env bash
# Exact restart of a turbulent run, on OpenFOAM's pitzDaily tutorial (SIMPLE) with kEpsilon and with
# kOmegaSST: a run stopped after 30 iterations (fields written with the tutorial's 6 digits) and
# continued (startFrom latestTime, now writing 17 digits) to 60 writes the same 60/{U,p,phi,k,
# epsilon or omega,nut}, to the last bit, as an uninterrupted run writing 17 digits: the model's
# fields and what it derives from them (nuEff) come from the full-precision state in froude/30.h5.
# The same on tutorials/channel395 (kOmegaSST, cyclic patches, meanVelocityForce): the driving
# gradient continues from the state too, and 60/uniform/momentumSourceProperties is identical.
#   restart_turbulence.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
for model in kEpsilon kOmegaSST; do
    second=$([ "$model" = kEpsilon ] && echo epsilon || echo omega)
    for run in whole split; do
        c=$work/$run-$model
        cp -r "$root/tutorials/pitzDaily" "$c"
        sed -i -E "s/^( *RASModel +)kEpsilon;/\1$model;/" "$c/constant/turbulenceProperties"
        sed -i -e 's/^startFrom .*/startFrom       latestTime;/' -e 's/^writeInterval .*/writeInterval   30;/' "$c/system/controlDict"
        "$froude" blockMesh -case "$c" > "$c/log.blockMesh"
    done
    sed -i -e 's/^endTime .*/endTime         60;/' -e 's/^writePrecision .*/writePrecision  17;/' "$work/whole-$model/system/controlDict"
    "$froude" flow -case "$work/whole-$model" > "$work/whole-$model/log.flow"
    sed -i -e 's/^endTime .*/endTime         30;/' "$work/split-$model/system/controlDict"
    "$froude" flow -case "$work/split-$model" > "$work/split-$model/log.flow.1"
    sed -i -e 's/^endTime .*/endTime         60;/' -e 's/^writePrecision .*/writePrecision  17;/' "$work/split-$model/system/controlDict"
    "$froude" flow -case "$work/split-$model" > "$work/split-$model/log.flow.2"
    grep -q "Continuing exactly from froude/30.h5" "$work/split-$model/log.flow.2" || { echo "FAIL ($model): no continuation from the h5 state"; exit 1; }
    for f in U p phi k $second nut; do
        if ! cmp -s "$work/whole-$model/60/$f" "$work/split-$model/60/$f"; then
            echo "FAIL ($model): 60/$f differs between the uninterrupted and the continued run"
            diff "$work/whole-$model/60/$f" "$work/split-$model/60/$f" | head -6
            exit 1
        fi
    done
    echo "PASS ($model): 60/{U,p,phi,k,$second,nut} identical"
done

# The periodic channel: cyclic patches and the meanVelocityForce state.
for run in whole split; do
    c=$work/$run-channel395
    cp -r "$root/tutorials/channel395" "$c"
    sed -i -e 's/^startFrom .*/startFrom       latestTime;/' -e 's/^writeInterval .*/writeInterval   30;/' "$c/system/controlDict"
    "$froude" blockMesh -case "$c" > "$c/log.blockMesh"
done
sed -i -e 's/^endTime .*/endTime         60;/' -e 's/^writePrecision .*/writePrecision  17;/' "$work/whole-channel395/system/controlDict"
"$froude" flow -case "$work/whole-channel395" > "$work/whole-channel395/log.flow"
sed -i -e 's/^endTime .*/endTime         30;/' -e 's/^writePrecision .*/writePrecision  6;/' "$work/split-channel395/system/controlDict"
"$froude" flow -case "$work/split-channel395" > "$work/split-channel395/log.flow.1"
sed -i -e 's/^endTime .*/endTime         60;/' -e 's/^writePrecision .*/writePrecision  17;/' "$work/split-channel395/system/controlDict"
"$froude" flow -case "$work/split-channel395" > "$work/split-channel395/log.flow.2"
grep -q "Continuing exactly from froude/30.h5" "$work/split-channel395/log.flow.2" || { echo "FAIL (channel395): no continuation from the h5 state"; exit 1; }
for f in U p phi k omega nut uniform/momentumSourceProperties; do
    if ! cmp -s "$work/whole-channel395/60/$f" "$work/split-channel395/60/$f"; then
        echo "FAIL (channel395): 60/$f differs between the uninterrupted and the continued run"
        diff "$work/whole-channel395/60/$f" "$work/split-channel395/60/$f" | head -6
        exit 1
    fi
done
echo "PASS (channel395): 60/{U,p,phi,k,omega,nut,uniform/momentumSourceProperties} identical"
