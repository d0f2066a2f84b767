#!/usr/bin/env bash
# Validation: still water in a closed tank (tutorials/hydrostaticTank), 10 s of `vof`:
#   - the water volume set by setFields' volume fractions is exactly the box's (level 0.4125 m
#     cutting a row of cells): 0.4125 x 1 x 0.05 m^3 to the log's 8 digits;
#   - after 10 s, max |U| < 1e-6 m/s in the water and < 1e-4 m/s in the air (well-balanced p_rgh).
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
cp -r "$here/../../../tutorials/hydrostaticTank" "$work"
cd "$work"
"$froude" blockMesh > log.blockMesh
cp 0/alpha.water.orig 0/alpha.water
"$froude" setFields -strict > log.setFields
"$froude" vof -strict > log.vof
python3 - log.vof <<'PY'
import re, sys
first = next(l for l in open(sys.argv[1]) if l.startswith("Phase-1 volume = "))
v = float(re.search(r"= (\S+) m\^3", first).group(1))
exact = 0.4125 * 1 * 0.05
print(f"initial water volume {v:.10g} m^3, exact {exact:.10g} (relative {abs(v - exact) / exact:.2g}, tolerance 1e-6 at the log's 8 digits)")
sys.exit(0 if abs(v - exact) / exact < 1e-6 else "FAIL")
PY
python3 check.py 10 1e-6 1e-4
echo PASS
