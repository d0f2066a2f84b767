#!/usr/bin/env bash
# Validation: Froude `flow` on OpenFOAM's simpleFoam pitzDaily tutorial (unmodified case files:
# wall functions, SIMPLEC, residualControl) with the tutorial's kEpsilon or with kOmegaSST (the
# one word RASModel changed), against simpleFoam v1912 on the same mesh with the same model:
# converged U within 2 % of the inlet velocity and k within 2 % of its maximum in every cell, and
# the reattachment length within 2 % (compare.py); convergence within 10 % of simpleFoam's
# iteration count (282 kEpsilon, 381 kOmegaSST).
#   run.sh <froude command> <scratch dir> <kEpsilon|kOmegaSST> [plot.png]
set -euo pipefail
froude=$1 work=$2 model=$3 png=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
case $model in
    kEpsilon) reference_iterations=282 ;;
    kOmegaSST) reference_iterations=381 ;;
    *) echo "unknown model $model" >&2; exit 2 ;;
esac
rm -rf "$work"
mkdir -p "$work"
cp -r "$here/../../../tutorials/pitzDaily/"{0,constant,system} "$work/"
cd "$work"
sed -i -E "s/^( *RASModel +)kEpsilon;/\1$model;/" constant/turbulenceProperties
grep -q "RASModel *$model;" constant/turbulenceProperties
"$froude" blockMesh > log.blockMesh
"$froude" flow > log.flow
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
n=$(sed -n 's/^SIMPLE solution converged in \([0-9]*\) iterations/\1/p' log.flow)
[ -n "$n" ] || { echo "FAIL: SIMPLE did not converge"; tail -20 log.flow; exit 1; }
echo "$model: converged in $n iterations (simpleFoam v1912: $reference_iterations)"
[ $((10 * n)) -ge $((9 * reference_iterations)) ] && [ $((10 * n)) -le $((11 * reference_iterations)) ] ||
    { echo "FAIL: iterations outside $reference_iterations +- 10 %"; exit 1; }
"$py" "$here/compare.py" . "$here/reference/simpleFoam_$model.dat.gz" 0.02 $png
