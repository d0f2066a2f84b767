#!/usr/bin/env bash
# Validation: Froude `vof` on OpenFOAM's capillaryRise laminar tutorial (unmodified case files: a
# 45-degree contact angle on the walls, nAlphaSubCycles 2) against interFoam v1912 on the same
# mesh: the mean height of the water column within 3 % of the wall distance (30 um) of
# interFoam's at every reference time up to endTime; the log's alpha bounds [-1e-6, 1 + 1e-6]
# at every step.
#   run.sh <froude command> <scratch dir> <endTime> [plot.png]
set -euo pipefail
froude=$1 work=$2 end=$3 plot=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
"$here/make_case.sh" "$work" "$end"
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" setFields -strict > log.setFields
"$froude" vof -strict > log.vof
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" "$here/heights.py" log.vof heights.dat
"$py" "$here/compare.py" "$here/reference/height.interFoam.dat" heights.dat 3e-5 $plot
python3 - log.vof <<'PY'
import re, sys
lo, hi, n = 1e300, -1e300, 0
for line in open(sys.argv[1]):
    m = re.search(r"Min\(alpha\.water\) = (\S+)  Max\(alpha\.water\) = (\S+)", line)
    if m:
        lo, hi, n = min(lo, float(m.group(1))), max(hi, float(m.group(2))), n + 1
print(f"alpha over {n} solves: [{lo:.3g}, 1 + {hi - 1:.3g}]")
if n == 0 or lo < -1e-6 or hi > 1 + 1e-6:
    sys.exit("FAIL: alpha left [-1e-6, 1 + 1e-6]")
print("PASS")
PY
