#!/usr/bin/env bash
# Validation (issue 8, moving grids): Galilean invariance. A cylinder (D = 1) translating at 1 m/s
# through fluid at rest on a moving overset O-grid must feel the drag of the fixed cylinder in a
# 1 m/s stream (Re = 100, impulsive start, no wake kick: the symmetric-wake phase up to t = 9 s).
# Both on the grids of the coarse cylinder validation (background 0.2 D, O-grid 48 x 20 to 2.5 D);
# the moving one travels 9 D in +x through the background (its relative stream is -x, so its
# drag direction is -x). Mean Cd over t in [3, 9] within 2% of the fixed cylinder's; zero orphans.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
"$here/make_case.sh" "$work/fixed" fixed
"$here/make_case.sh" "$work/moving" moving
for c in fixed moving; do
    (cd "$work/$c" && "$froude" blockMesh -case . > log.blockMesh && "$froude" setFields -case . > log.setFields &&
        "$froude" flow -case . -strict > log.flow)
    grep -q "^Overset:.* 0 orphans" "$work/$c/log.flow" || { echo "FAIL: orphans in the $c run"; exit 1; }
    if grep "^Overset:.* orphans" "$work/$c/log.flow" | grep -qv " 0 orphans"; then echo "FAIL: orphans in the $c run"; exit 1; fi
    echo "$c: $(grep -m1 "^Mesh motion" "$work/$c/log.flow" || echo "static grids"); last $(grep "^Overset:.* orphans" "$work/$c/log.flow" | tail -1)"
    grep "continuity errors" "$work/$c/log.flow" | tail -1
done
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" "$here/compare.py" "$work/fixed/postProcessing/forceCoeffs/0/coefficient.dat" "$work/moving/postProcessing/forceCoeffs/0/coefficient.dat" 3 9 0.02
