#!/usr/bin/env bash
# Validation: Froude `vof` on one of OpenFOAM's wave tutorials (stokesI, stokesII, stokesV: unmodified;
# interfaceHeight gauges added at their eight sample lines) against interFoam v1912 on the same case
# (reference/, generate-reference.sh): from the start of the window (params.sh: the waves established at every
# gauge) to the end, the elevation at each gauge within 5 % of the wave height H of interFoam's at every sample
# (issue 6), and the mean wave height within 5 % of H.
#   run.sh <froude command> <scratch dir> <tutorial> [plot.png]
set -euo pipefail
froude=$1 work=$2 tutorial=$3 plot=${4:-}
[ -z "$plot" ] || plot=$(realpath -m "$plot")   # the comparison runs in the case directory
py=python3   # numpy and matplotlib: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/params.sh"
"$here/make_case.sh" "$work" "$tutorial" froude
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" setFields > log.setFields
"$froude" vof > log.vof
"$py" "$here/../waveTank/compare.py" "$here/reference/height.interFoam.$tutorial.dat.gz" postProcessing/gauges/0/height.dat \
    "$H" "$from" "0 1 2 3 4 5 6 7" 0.05 0.05 max $plot
