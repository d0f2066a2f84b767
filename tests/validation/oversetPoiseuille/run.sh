#!/usr/bin/env bash
# Validation (issue 8): plane Poiseuille flow with an overset component grid in the middle of the
# channel (rotated 20 degrees, coarser and finer than the background in its two directions):
# every calculated and interpolated cell within `tolerance` of the exact parabola, and the same
# check on the conforming channel of the same background for comparison.
#   run.sh <froude command> <scratch dir> <method> <tolerance>
set -euo pipefail
froude=$1 work=$2 method=$3 tol=$4
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
case_dir=$work/overset
python3 "$here/make_case.py" "$root/tutorials/channel" "$case_dir" "$method"
"$froude" blockMesh -case "$case_dir" > "$case_dir/log.blockMesh"
"$froude" setFields -case "$case_dir" > "$case_dir/log.setFields"
"$froude" flow -case "$case_dir" -strict > "$case_dir/log.flow"
grep "^Overset:" "$case_dir/log.flow"
grep "SIMPLE solution converged" "$case_dir/log.flow" || echo "note: residualControl not met by endTime"
grep "continuity errors" "$case_dir/log.flow" | tail -1
grep "interface flux imbalance" "$case_dir/log.flow" | tail -1
python3 "$root/tests/validation/poiseuille/compare.py" "$case_dir" "$tol"
# The conforming channel on the same background, for comparison (not a pass/fail figure here:
# validation_poiseuille_hex holds the conforming mesh to 0.1%).
conf=$work/conforming
cp -r "$root/tutorials/channel" "$conf"
sed -i "s/hex (0 1 2 3 4 5 6 7) ([0-9]* [0-9]* 1)/hex (0 1 2 3 4 5 6 7) (40 40 1)/" "$conf/system/blockMeshDict"
"$froude" blockMesh -case "$conf" > "$conf/log.blockMesh"
"$froude" flow -case "$conf" > "$conf/log.flow"
echo "conforming 40 x 40 channel: $(grep "continuity errors" "$conf/log.flow" | tail -1)"
python3 "$root/tests/validation/poiseuille/compare.py" "$conf" 1 | sed 's/^PASS/conforming/'
