#!/usr/bin/env bash
# Validation: the flatPlate tutorial (zero-pressure-gradient plate, Re_L = 1e7, kOmegaSST) on its
# sublayer-resolving mesh (lowRe: y+ 0.2-0.4, nutLowReWallFunction, Menter's wall omega) or on a
# wall-function mesh (wallFunction: 40 cells across, y+ 30-60, nutUSpaldingWallFunction,
# kqRWallFunction, omegaWallFunction): the local skin friction within 5 % of Schoenherr's line in
# local form for Re_x in [1e6, 1e7] (the tutorial's plot.py --check 0.05).
#   run.sh <froude command> <scratch dir> <lowRe|wallFunction> [plot.png]
set -euo pipefail
froude=$1 work=$2 variant=$3 png=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
tutorial=$here/../../../tutorials/flatPlate
rm -rf "$work"
mkdir -p "$work"
cp -r "$tutorial/"{0,constant,system} "$work/"
cd "$work"
case $variant in
    lowRe) ;;
    wallFunction)
        # 40 cells across, the first 5.6e-4 m high (expansion 22); the wall treatment for y+ > 30.
        sed -i -E 's/\((20|120) 150 1\) simpleGrading \(([0-9.]+) 4070 1\)/(\1 40 1) simpleGrading (\2 22 1)/' system/blockMeshDict
        sed -i -E 's/plate( +)\{ type fixedValue; value uniform 0; \}/plate\1{ type kqRWallFunction; value $internalField; }/' 0/k
        sed -i -E 's/plate( +)\{ type fixedValue; value uniform 2e8; \}/plate\1{ type omegaWallFunction; value $internalField; }/' 0/omega
        sed -i -E 's/nutLowReWallFunction/nutUSpaldingWallFunction/' 0/nut
        grep -q "40 1) simpleGrading" system/blockMeshDict && grep -q kqRWallFunction 0/k && grep -q omegaWallFunction 0/omega &&
            grep -q nutUSpaldingWallFunction 0/nut || { echo "the tutorial's files changed: update run.sh"; exit 2; }
        ;;
    *) echo "unknown variant $variant" >&2; exit 2 ;;
esac
"$froude" blockMesh > log.blockMesh
"$froude" flow > log.flow
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
tail -1 postProcessing/yPlus/0/yPlus.dat | awk '{print "y+ on the plate: min " $3 ", max " $4 ", average " $5}'
"$py" "$tutorial/plot.py" . --check 0.05 ${png:+--png "$png"}
