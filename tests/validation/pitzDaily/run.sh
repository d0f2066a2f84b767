#!/usr/bin/env bash
# Validation: Froude `flow` on OpenFOAM's simpleFoam pitzDaily tutorial (unmodified case files:
# kEpsilon with wall functions, SIMPLEC, residualControl) against simpleFoam v1912 on the same
# mesh: converged U within 2 % of the inlet velocity and k within 2 % of its maximum in every
# cell, and the reattachment length within 2 % (compare.py); convergence within 10 % of
# simpleFoam's 282 iterations.
#   run.sh <froude command> <scratch dir> [plot.png]
set -euo pipefail
froude=$1 work=$2 png=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cp -r "$here/../../../tutorials/pitzDaily/"{0,constant,system} "$work/"
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" flow > log.flow
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
n=$(sed -n 's/^SIMPLE solution converged in \([0-9]*\) iterations/\1/p' log.flow)
[ -n "$n" ] || { echo "FAIL: SIMPLE did not converge"; tail -20 log.flow; exit 1; }
echo "converged in $n iterations (simpleFoam v1912: 282)"
[ "$n" -ge 254 ] && [ "$n" -le 310 ] || { echo "FAIL: iterations outside 282 +- 10 %"; exit 1; }
"$py" "$here/compare.py" . "$here/reference/simpleFoam.dat.gz" 0.02 $png
