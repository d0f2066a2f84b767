#!/usr/bin/env bash
# Validation (issue 8, mass conservation): tutorials/rotor, a blade pair turning in a closed box,
# the first 0.5 s. A closed box leaves the overset coupling's fringe imbalance nowhere to go, so the
# global continuity error shows it directly. With the fringe mass correction (oversetAdjustPhi, on
# by default) the background's net flux into its hole fringe must be below 1e-12 of the fringe's
# |phi| after every corrector and the cumulative continuity error below 1e-6; without it
# (oversetAdjustPhi no) the same run is reported for comparison.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
for kind in on off; do
    c=$work/$kind
    cp -r "$root/tutorials/rotor" "$c"
    rm -rf "$c"/constant/polyMesh "$c"/froude "$c"/postProcessing "$c"/log.* "$c"/*.png "$c"/*.xdmf
    cp "$c/0/U.orig" "$c/0/U"
    cp "$c/0/zoneID.orig" "$c/0/zoneID"
    sed -i -E "s/^endTime[[:space:]]+[^;]+;/endTime         0.5;/; s/^writeInterval[[:space:]]+[^;]+;/writeInterval   0.5;/" "$c/system/controlDict"
    [ "$kind" = off ] && sed -i "s/^    pRefValue .*/&\n    oversetAdjustPhi    no;/" "$c/system/fvSolution"
    "$froude" blockMesh -case "$c" > "$c/log.blockMesh"
    "$froude" setFields -case "$c" > "$c/log.setFields"
    "$froude" flow -case "$c" -strict > "$c/log.flow"
done
grep -q "fringe mass correction off" "$work/off/log.flow"
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" - "$work/on/log.flow" "$work/off/log.flow" <<'PY'
import re
import sys


def figures(path):
    text = open(path).read()
    worst = max(abs(float(m)) for m in re.findall(r"interface flux imbalance : zone 0 = \S+ \((\S+) of its", text))
    cumulative = float(re.findall(r"cumulative = (\S+)", text)[-1])
    steps = len(re.findall(r"^Time = ", text, re.M))
    return worst, cumulative, steps


on, off = figures(sys.argv[1]), figures(sys.argv[2])
ok = on[0] < 1e-12 and abs(on[1]) < 1e-6
print(f"{'PASS' if ok else 'FAIL'}: with the correction, largest fringe imbalance {on[0]:.2e} of its |phi| (tolerance 1e-12), "
      f"cumulative continuity error {on[1]:.3e} (tolerance 1e-6) over {on[2]} steps")
print(f"without it (oversetAdjustPhi no): largest fringe imbalance {off[0]:.2e} of its |phi|, cumulative continuity error {off[1]:.3e}")
sys.exit(0 if ok else 1)
PY
