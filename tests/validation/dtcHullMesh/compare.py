"""Froude's counts against OpenFOAM's: every count equal, quality within 1e-3 (degrees, skewness)."""
import csv
import sys

froude = list(csv.DictReader(open(sys.argv[1])))
openfoam = list(csv.DictReader(open(sys.argv[2])))
failed = False
for f, o in zip(froude, openfoam, strict=True):
    for key in o:
        if key == "pass":
            continue
        a, b = float(f[key]), float(o[key])
        exact = key not in ("max_non_orthogonality", "max_skewness")
        ok = a == b if exact else abs(a - b) <= 1e-3
        if not ok:
            failed = True
        print(f"pass {o['pass']}  {key:22s} Froude {f[key]:>10s}  OpenFOAM {o[key]:>10s}  {'ok' if ok else 'DIFFERENT'}")
if failed:
    sys.exit("FAIL: the refined DTCHull mesh differs from OpenFOAM v1912's")
print("PASS: counts equal to OpenFOAM v1912's after every pass, quality within 1e-3")
