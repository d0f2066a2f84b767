#!/usr/bin/env bash
# Validation: tutorials/waveTank2D (StokesI, H/lambda = 0.02, a 1.5-wavelength spongeLayer before the end
# wall, or in its place a relaxationZone towards calm water) against the wave's theory over t in [20, 28.4] s
# (tank_check.py):
#   full   (80 cells per wavelength, 16 per height; issue 6's targets): mean height at 1 to 5 wavelengths
#          within 3 % of H, phase within 5 % of a period, reflection (gauges 13.0, 13.35, 13.9 m) < 5 %;
#   coarse (40 and 8): reflection < 5 % only (the absorber's job; the height at this resolution is not a target);
# and in both the water volume change under 0.1 %.
#   absorption.sh <froude command> <scratch dir> <resolution: coarse|full> <absorber: sponge|relaxation> [plot.png]
set -euo pipefail
froude=$1 work=$2 resolution=$3 absorber=$4 plot=${5:-}
[ -z "$plot" ] || plot=$(realpath -m "$plot")   # the checks run in the case directory
py=python3   # numpy and matplotlib: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
"$here/make_case.sh" "$work" "$resolution" "$absorber" froude
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" setFields > log.setFields
"$froude" vof -strict > log.vof
args=(-file postProcessing/gauges/0/height.dat -from 20 -depth 1.6 -reflection "5 6 7" -period 1.4221)
[ -n "$plot" ] && args+=(-plot "$plot")
"$froude" waveGauges "${args[@]}" > log.waveGauges
cat log.waveGauges
if [ "$resolution" = full ]; then tol_h=0.03 tol_p=0.05; else tol_h=none tol_p=none; fi
"$py" "$here/tank_check.py" postProcessing/gauges/0/height.dat log.waveGauges 0.06294 1.4221 1.6 4.71238898 20 "0 1 2 3 4" \
    $tol_h $tol_p 0.05
python3 "$here/volume_check.py" log.vof 1e-3
