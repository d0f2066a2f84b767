#!/usr/bin/env bash
# Validation: Froude `vof` on OpenFOAM's damBreak laminar tutorial (unmodified case files, probes
# added) against interFoam v1912 on the same mesh, t in [0, 0.4] s:
#   - the surge front on the floor and the water height on the left wall (front_height.py) within
#     3 % of the tank width (17.5 mm) of interFoam's;
#   - alpha's excursion beyond [0, 1] over all steps (the log's Min/Max lines, 10 digits) no larger
#     than interFoam's on the same case (reference/log.interFoam.gz). The [-1e-6, 1 + 1e-6] target
#     is enforced on the closed-tank columns; here the pressure tolerance of the tutorial (1e-7)
#     leaves the flux a divergence that takes alpha to 1 + 2e-6 (Froude) and -5.3e-5 (interFoam);
#   - the log's phase-volume line present every step (the tank is open at the top: water may
#     leave, so conservation is tested on the closed tank, not here).
#   run.sh <froude command> <scratch dir> [plot.png]
set -euo pipefail
froude=$1 work=$2 plot=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
"$here/make_case.sh" "$work" 0.4
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" setFields > log.setFields
"$froude" vof -strict > log.vof
python3 "$here/front_height.py" postProcessing/gauges/0/alpha.water front_height.dat
py=python3
[ -n "$plot" ] && [ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" "$here/compare.py" "$here/reference/front_height.interFoam.dat" front_height.dat 0.01752 $plot
python3 - log.vof "$here/reference/log.interFoam.gz" <<'PY'
import gzip, re, sys
def extremes(lines):
    lo, hi, n = 1e300, -1e300, 0
    for line in lines:
        m = re.search(r"Min\(alpha\.water\) = (\S+)  Max\(alpha\.water\) = (\S+)", line)
        if m:
            lo, hi, n = min(lo, float(m.group(1))), max(hi, float(m.group(2))), n + 1
    return lo, hi, n
lo, hi, n = extremes(open(sys.argv[1]))
rlo, rhi, _ = extremes(gzip.open(sys.argv[2], "rt"))
steps = sum(1 for l in open(sys.argv[1]) if l.startswith("Time = "))
volumes = sum(1 for l in open(sys.argv[1]) if l.startswith("Phase-1 volume = "))
ours, theirs = max(-lo, hi - 1, 0), max(-rlo, rhi - 1, 0)
print(f"alpha over {steps} steps: [{lo:.3g}, 1 + {hi - 1:.3g}]; interFoam: [{rlo:.3g}, 1 + {rhi - 1:.3g}] (6 digits)")
if n < steps or volumes != steps or ours > theirs:
    sys.exit("FAIL: alpha left [0, 1] by more than interFoam's, or the log lacks the per-step alpha and volume lines")
print("PASS")
PY
