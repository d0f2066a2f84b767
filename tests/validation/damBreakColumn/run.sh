#!/usr/bin/env bash
# Validation: collapsing water columns in a closed tank (make_case.sh), Froude `vof`:
#   mm2     front Z(T) against interFoam v1912 on the same case (reference/) within 3 % of the tank
#           length (0.27 a), and against Martin & Moyce (1952) within 10 % for T >= 1 -- enforced
#           only when `experiment` is given (validation-full, finer mesh), else reported;
#   square  front against Koshizuka & Oka (1996) within 10 % for T >= 1;
#   box3d, obstacle3d  (3-D) no front check;
#   all     alpha within [-1e-6, 1 + 1e-6] after every step, and the water volume of the closed
#           tank constant to 1e-6 (relative) over the run.
#   run.sh <froude command> <scratch dir> <mm2|square|box3d|obstacle3d> <cells per a> [experiment] [plot.png]
set -euo pipefail
froude=$1 work=$2 kind=$3 n=$4 enforce=${5:-} plot=${6:-}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
shared=$root/../shared/reference
[ -d "$shared" ] || shared=/work/shared/reference
"$here/make_case.sh" "$work" "$kind" "$n"
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" setFields > log.setFields
"$froude" vof -strict > log.vof
py=python3
[ -n "$plot" ] && [ -x /usr/bin/python3 ] && py=/usr/bin/python3
status=0
case $kind in
    mm2)
        a=0.05715
        if "$py" "$here/compare.py" postProcessing/floor/0/alpha.water $a "$here/martin_moyce1952_n2_2.csv" 0.1 "$plot" front.dat; then :
        elif [ "$enforce" = experiment ]; then status=1
        else echo "(against the experiment: reported, enforced in the validation-full test)"; fi
        python3 - "$here/reference/front.mm2-20.interFoam.dat" front.dat <<'PY' || status=1
import sys
load = lambda p: [tuple(map(float, l.split())) for l in open(p) if not l.startswith("#")]
ref, res = load(sys.argv[1]), load(sys.argv[2])
def at(c, T):
    for (t0, z0), (t1, z1) in zip(c, c[1:]):
        if t0 <= T <= t1:
            return z0 + (z1 - z0) * (T - t0) / (t1 - t0)
d = max((abs(at(res, T) - Z), T) for T, Z in ref if res[0][0] <= T <= res[-1][0])
print(f"front against interFoam: max |dZ| = {d[0]:.3f} at T = {d[1]:.2f} (tolerance 0.27 = 3 % of the tank length)")
sys.exit(0 if d[0] <= 0.27 else "FAIL")
PY
        ;;
    square)
        "$py" "$here/compare.py" postProcessing/floor/0/alpha.water 0.146 "$shared/koshizuka_oka1996_dambreak.csv" 0.1 "$plot" front.dat || status=1
        ;;
    box3d | obstacle3d) ;;
esac
python3 - log.vof <<'PY' || status=1
import re, sys
lo, hi, vol = 1e300, -1e300, 0.0
for line in open(sys.argv[1]):
    m = re.search(r"Min\(alpha\.water\) = (\S+)  Max\(alpha\.water\) = (\S+)", line)
    if m:
        lo, hi = min(lo, float(m.group(1))), max(hi, float(m.group(2)))
    m = re.search(r"relative change since the start = (\S+)", line)
    if m:
        vol = max(vol, abs(float(m.group(1))))
print(f"alpha in [{lo:.3g}, {hi:.3g}] (bounds [-1e-6, 1 + 1e-6]); largest relative change of the water volume {vol:.3g} (tolerance 1e-6)")
sys.exit(0 if lo >= -1e-6 and hi <= 1 + 1e-6 and vol < 1e-6 else "FAIL")
PY
[ $status -eq 0 ] && echo PASS || echo FAIL
exit $status
