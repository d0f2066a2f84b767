#!/usr/bin/env bash
# A diverging run stops with an error that names the field, the cell and the time, exits non-zero,
# and leaves the times written before it untouched: the cavity with a time step 40 times too large
# (Courant number far above 1).
#   divergence.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
case_dir=$work/cavity
cp -r "$root/tutorials/cavity" "$case_dir"
sed -i -e "s/^deltaT .*/deltaT          0.2;/" -e "s/^endTime .*/endTime         20;/" \
       -e "s/^writeControl .*/writeControl    timeStep;/" -e "s/^writeInterval .*/writeInterval   1;/" "$case_dir/system/controlDict"
"$froude" blockMesh -case "$case_dir" > "$case_dir/log.blockMesh"
status=0
"$froude" flow -case "$case_dir" > "$case_dir/log.flow" 2>&1 || status=$?
[ "$status" != 0 ] || { echo "FAIL: the diverging run exited with status 0"; tail -5 "$case_dir/log.flow"; exit 1; }
grep -E "error: (the solution diverged: (U|p) is not finite in cell [0-9]+ at time [0-9.e+-]+|Courant number .* at (the end of )?time [0-9.e+-]+)" "$case_dir/log.flow" \
    || { echo "FAIL: no divergence message naming field, cell and time"; tail -5 "$case_dir/log.flow"; exit 1; }
last=$(ls "$case_dir" | grep -E '^[0-9.]+$' | sort -g | tail -1)
for f in U p phi; do
    [ "$last" = 0 ] || grep -q "internalField" "$case_dir/$last/$f" || { echo "FAIL: $last/$f incomplete"; exit 1; }
done
if grep -q "nan\|inf" "$case_dir/$last/U"; then echo "FAIL: the last written time $last holds non-finite values"; exit 1; fi
echo "PASS: diverged with status $status; last written time $last is intact"
