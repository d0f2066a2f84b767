#!/usr/bin/env bash
# Validation: bodies moving overset grids in `vof` (lib6dof's rigidBodyMotion, forces with the mixture's
# density and the total pressure): tutorials/springCylinder in a tank full of water under gravity, the spring
# anchored at the start so that weight less buoyancy holds the equilibrium 0.05 m down (make_case.py):
#   - the equilibrium (the mean of successive extremes) at -0.05 m within 1 % of the 0.05 m amplitude
#     (1 % of the amplitude is 3 % of the buoyancy, rho pi a^2 g = 25.8 N per metre of span);
#   - the added-mass coefficient from the period within 2 % of Stokes's oscillating cylinder (Stuart's
#     closed form), as validation_spring_cylinder holds `flow`.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
tutorial=$here/../../../tutorials/springCylinder
rm -rf "$work"
mkdir -p "$(dirname "$work")"
python3 "$here/make_case.py" "$tutorial" "$work"
cd "$work"
cp 0/U.orig 0/U
cp 0/zoneID.orig 0/zoneID
"$froude" blockMesh -strict > log.blockMesh
"$froude" setFields -strict > log.setFields
"$froude" vof -strict > log.vof
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" -B "$tutorial/plot.py" . | tee log.plot
"$py" -B - "$tutorial" <<'PY'
import re, sys
sys.path.insert(0, sys.argv[1])
import plot
t, y = plot.history(".")
extremes = [y[i] for i in range(1, len(y) - 1) if (y[i] - y[i - 1]) * (y[i + 1] - y[i]) < 0]
mids = [(a + b) / 2 for a, b in zip(extremes, extremes[1:])]
y_eq = sum(mids) / len(mids)
eq_err = abs(y_eq - plot.Y_EQ) / plot.AMPLITUDE
text = open("log.plot").read()
ca, theory = map(float, re.search(r"Ca = ([0-9.]+) \(Stokes-Stuart ([0-9.]+)", text).groups())
ca_err = abs(ca / theory - 1)
ok = eq_err <= 0.01 and ca_err <= 0.02
print("%s: equilibrium %.6f m against %.2f (%.2f %% of the amplitude, tolerance 1 %%); added-mass coefficient %.4f against %.4f: %.2f %% (tolerance 2 %%)"
      % ("PASS" if ok else "FAIL", y_eq, plot.Y_EQ, 100 * eq_err, ca, theory, 100 * ca_err))
sys.exit(0 if ok else 1)
PY
