#!/usr/bin/env bash
# Validation: the fluid-body coupling (lib6dof's rigidBodyMotion moving an overset grid in `flow`) on
# tutorials/springCylinder, a cylinder on a spring in still fluid released from rest: the added-mass
# coefficient from the measured period within 2 % of Stokes's oscillating-cylinder value (Stuart's closed
# form, 1.2284 at beta = 98), over the tutorial's three periods (plot.py measures; the damping ratio is
# printed, not checked).
#   run.sh <froude command> <scratch dir> [displacement.png]
set -euo pipefail
froude=$1 work=$2 png=${3:-}
[ -z "$png" ] || png=$(realpath -m "$png")
here=$(cd "$(dirname "$0")" && pwd)
tutorial=$here/../../../tutorials/springCylinder
rm -rf "$work"
mkdir -p "$work"
cp -r "$tutorial/"{0,constant,system} "$work/"
cd "$work"
cp 0/U.orig 0/U
cp 0/zoneID.orig 0/zoneID
"$froude" blockMesh -strict > log.blockMesh
"$froude" setFields -strict > log.setFields
"$froude" flow -strict > log.flow
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" -B "$tutorial/plot.py" . ${png:+--png "$png"} | tee log.plot
"$py" -B - <<'PY'
import re, sys
text = open("log.plot").read()
ca, theory = map(float, re.search(r"Ca = ([0-9.]+) \(Stokes-Stuart ([0-9.]+)", text).groups())
err = abs(ca / theory - 1)
print("%s: added-mass coefficient %.4f against %.4f: %.2f %% (tolerance 2 %%)" % ("PASS" if err <= 0.02 else "FAIL", ca, theory, 100 * err))
sys.exit(0 if err <= 0.02 else 1)
PY
