#!/usr/bin/env bash
# Validation: Froude `vof` against OpenFOAM v1912 interFoam on the same wave tank (make_case.sh's shallow
# variant: StokesI inlet, shallowWaterAbsorption outlet, 6 wavelengths, 20 periods; reference/ from
# generate-reference.sh): over t in [20, 28.4] s, at 1 to 5 wavelengths from the inlet,
#   - the elevation at every sample within 5 % of the target height H of interFoam's (issue 6's agreement with
#     interFoam; amplitude and phase together), and the mean wave height within 5 % of H of interFoam's;
# and the water volume change under 0.1 % (the log's last phase-volume line).
#   run.sh <froude command> <scratch dir> <resolution: coarse|full> [plot.png]
set -euo pipefail
py=python3   # numpy and matplotlib: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
froude=$1 work=$2 resolution=$3 plot=${4:-}
[ -z "$plot" ] || plot=$(realpath -m "$plot")   # the checks run in the case directory
here=$(cd "$(dirname "$0")" && pwd)
"$here/make_case.sh" "$work" "$resolution" shallow froude
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" setFields > log.setFields
"$froude" vof -strict > log.vof
"$froude" waveGauges -file postProcessing/gauges/0/height.dat -from 20 -depth 1.6 -reflection "5 6 7" -period 1.4221 > log.waveGauges
cat log.waveGauges
"$py" "$here/compare.py" "$here/reference/height.interFoam.$resolution.dat.gz" postProcessing/gauges/0/height.dat 0.06294 20 "0 1 2 3 4" 0.05 0.05 max $plot
python3 "$here/volume_check.py" log.vof 1e-3
