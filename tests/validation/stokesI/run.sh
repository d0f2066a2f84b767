#!/usr/bin/env bash
# Validation: Froude `vof` on OpenFOAM's stokesI tutorial (case/, unmodified; interfaceHeight gauges added at
# its eight sample lines) against interFoam v1912 on the same case (reference/, generate-reference.sh): over
# t in [8, 20] s (the waves established at every gauge) the elevation at each gauge within 5 % of the wave
# height H = 0.05 m of interFoam's at every sample (issue 6), and the mean wave height within 5 % of H.
#   run.sh <froude command> <scratch dir> [plot.png]
set -euo pipefail
froude=$1 work=$2 plot=${3:-}
py=python3   # numpy and matplotlib: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
"$here/make_case.sh" "$work" froude
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" setFields > log.setFields
"$froude" vof > log.vof
"$py" "$here/../waveTank/compare.py" "$here/reference/height.interFoam.dat.gz" postProcessing/gauges/0/height.dat 0.05 8 \
    "0 1 2 3 4 5 6 7" 0.05 0.05 max $plot
