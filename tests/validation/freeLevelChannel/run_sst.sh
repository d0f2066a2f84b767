#!/usr/bin/env bash
# Validation: the open channel with a free level (make_case.sh) with a no-slip bottom and kOmegaSST
# in `vof` (wall functions, y+ about 50): a turbulent current under air runs to a steady state
# with bounded k and omega. After 10 s (two flow-throughs):
#   - no bounding of k or omega in the last 2 s, every k and omega positive and finite;
#   - steady: between 9 s and 10 s the water's velocity changes by less than 0.5 % of 0.2 m/s in
#     every cell, k by less than 2 % of its maximum;
#   - the water level, per column, within 1 mm of 0.1 m and the water volume within 1e-3;
#   - a boundary layer on the bottom: the wall cells' velocity below 0.95 of the water's mean, y+
#     on the bottom (yPlus function object) between 30 and 300.
#   run_sst.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
"$here/make_case.sh" "$work" 10 50 15 kOmegaSST
cd "$work"
sed -i -E 's/^writeInterval .*/writeInterval 1;/' system/controlDict
cat >> system/controlDict <<'DICT'
functions
{
    yPlus { type yPlus; libs ("libfieldFunctionObjects.so"); writeControl writeTime; }
}
DICT
"$froude" blockMesh > log.blockMesh
"$froude" setFields > log.setFields
"$froude" vof -strict > log.vof
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" - . <<'PY'
import math, re, sys
d = sys.argv[1]
def internal(path, vec=False):
    s = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*\d+\s*\(", s)
    body = s[m.end():s.index("\n)", m.end())]
    if vec:
        return [tuple(map(float, t.split())) for t in re.findall(r"\(([^()]*)\)", body)]
    return [float(x) for x in body.split()]
nx, ny, dy, U0, h = 50, 15, 0.02, 0.2, 0.1
a, U9, U10 = internal(f"{d}/10/alpha.water"), internal(f"{d}/9/U", True), internal(f"{d}/10/U", True)
k9, k10, w10 = internal(f"{d}/9/k"), internal(f"{d}/10/k"), internal(f"{d}/10/omega")
fails = []
# bounding in the last 2 s
t, late = 0.0, 0
for line in open(f"{d}/log.vof"):
    if line.startswith("Time = "):
        t = float(line.split()[2])
    if line.startswith("bounding ") and t > 8:
        late += 1
print(f"bounding messages after 8 s: {late}")
if late:
    fails.append("k or omega bounded in the last 2 s")
if not all(math.isfinite(v) and v > 0 for v in k10 + w10):
    fails.append("k or omega not positive and finite")
print(f"k in [{min(k10):.3g}, {max(k10):.3g}], omega in [{min(w10):.3g}, {max(w10):.3g}]")
water = [c for c in range(len(a)) if a[c] > 0.99]
dU = max(math.dist(U9[c], U10[c]) for c in water)
dk = max(abs(k9[c] - k10[c]) for c in range(len(k10)))
print(f"9 s -> 10 s: max |dU| in the water {dU:.3g} m/s ({100 * dU / U0:.3f} % of U), max |dk| {dk:.3g} ({100 * dk / max(k10):.3f} % of max k)")
if dU > 0.005 * U0:
    fails.append("U not steady")
if dk > 0.02 * max(k10):
    fails.append("k not steady")
levels = [sum(a[j * nx + i] for j in range(ny)) * dy for i in range(nx)]
dl = max(abs(v - h) for v in levels)
print(f"water level within {1000 * dl:.3f} mm of {h} m")
if dl > 1e-3:
    fails.append("level off by more than 1 mm")
vol = None
for line in open(f"{d}/log.vof"):
    m = re.search(r"relative change since the start = (\S+)", line)
    if m:
        vol = float(m.group(1))
print(f"water volume change {vol:.3g}")
if vol is None or abs(vol) > 1e-3:
    fails.append("volume not kept")
mean = sum(U10[c][0] for c in water) / len(water)
wall = sum(U10[i][0] for i in range(nx)) / nx
print(f"wall cells' mean Ux {wall:.4f} m/s, water mean {mean:.4f} m/s (ratio {wall / mean:.3f})")
if wall > 0.95 * mean:
    fails.append("no boundary layer on the bottom")
yp = [l.split() for l in open(f"{d}/postProcessing/yPlus/0/yPlus.dat") if not l.startswith("#")]
last = [r for r in yp if r[1] == "bottom"][-1]
print(f"y+ on the bottom at {last[0]} s: min {last[2]}, max {last[3]}, average {last[4]}")
if not 30 <= float(last[4]) <= 300:
    fails.append("y+ outside the wall-function range")
if fails:
    sys.exit("FAIL: " + "; ".join(fails))
print("PASS")
PY
