#!/usr/bin/env python3
"""The issue's targets for a snappyHexMesh result of the DTCHull case, from checkMesh's log (and,
for layers, snappyHexMesh's: its last per-patch layer table).

    targets.py snapped <log.checkMesh>
    targets.py layers <log.checkMesh> <log.snappyHexMesh>
Prints each check; the exit status is 1 when one is not met."""
import re
import sys

stage, log = sys.argv[1], open(sys.argv[2]).read()
cells = int(re.search(r"^\s+cells:\s+(\d+)", log, re.M).group(1))
ortho = float(re.search(r"non-orthogonality Max:\s+([-0-9.e+]+)", log).group(1))
skew = float(re.search(r"Max skewness = ([-0-9.e+]+)", log).group(1))
if stage == "snapped":
    checks = [("cells (the castellated mesh's)", cells == 766876, cells)]
else:
    snappy = open(sys.argv[3]).read()
    layers, _, percent = (float(x) for x in re.findall(r"^hull\s+\d+\s+([0-9.]+)\s+([0-9.e+-]+)\s+([0-9.]+)\s*$", snappy, re.M)[-1])
    checks = [("cells within 10 % of 845,539", abs(cells / 845539 - 1) <= 0.10, cells), ("hull layers >= 2.87 of 3", layers >= 2.87, layers),
              ("hull layer thickness >= 95.6 %", percent >= 95.6, percent)]
checks += [("max non-orthogonality <= 69.96", ortho <= 69.96, ortho), ("max skewness <= 4", skew <= 4, skew)]
for what, ok, value in checks:
    print(f"{stage} {what:34s} {value:>10}  {'ok' if ok else 'NOT MET'}")
if not all(ok for _, ok, _ in checks):
    sys.exit(f"FAIL: the {stage} DTCHull mesh misses a target")
print(f"PASS: the {stage} DTCHull mesh meets the targets")
