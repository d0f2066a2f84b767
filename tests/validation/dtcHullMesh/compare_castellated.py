"""The castellated DTCHull mesh against OpenFOAM v1912's: cells, faces, internal faces, distinct
points (OpenFOAM duplicates one point at each of the 50 baffles it keeps; Froude does not), the hull
and midPlane patch sizes equal; worst non-orthogonality and skewness within 1e-3.
    compare_castellated.py measure <checkMesh log> <points file>        -> the CSV (reference rows)
    compare_castellated.py compare <checkMesh log> <points file> <csv>  -> PASS or FAIL"""
import csv
import re
import sys

import numpy as np

KEYS = ["cells", "faces", "internal_faces", "distinct_points", "hull_faces", "midPlane_faces", "max_non_orthogonality", "max_skewness"]


def distinct_points(path):
    t = open(path, "rb").read()
    head_end = t.index(b"}", t.index(b"FoamFile"))
    m = re.compile(rb"\n(\d+)\s*\n?\(").search(t, head_end)
    n, s = int(m.group(1)), m.end()
    if re.search(rb"format\s+binary", t[:head_end]):
        p = np.frombuffer(t[s:s + 24 * n], dtype="<f8").reshape(n, 3)
    else:
        p = np.array(re.findall(rb"\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\)", t[s:]), dtype=float).reshape(n, 3)
    return len(np.unique(np.round(p, 9), axis=0))


def measure(log_path, points_path):
    log = open(log_path).read()

    def grab(pattern):
        m = re.search(pattern, log, re.M)
        if not m:
            sys.exit(f"{log_path}: no match for {pattern}")
        return m.group(1)

    return {"cells": grab(r"^\s+cells:\s+(\d+)"), "faces": grab(r"^\s+faces:\s+(\d+)"), "internal_faces": grab(r"^\s+internal faces:\s+(\d+)"),
            "distinct_points": str(distinct_points(points_path)), "hull_faces": grab(r"^\s+hull\s+(\d+)"),
            "midPlane_faces": grab(r"^\s+midPlane\s+(\d+)"), "max_non_orthogonality": grab(r"non-orthogonality Max:\s+([-0-9.e+]+)"),
            "max_skewness": grab(r"Max skewness = ([-0-9.e+]+)")}


mode, log_path, points_path = sys.argv[1:4]
values = measure(log_path, points_path)
if mode == "measure":
    print(",".join(KEYS))
    print(",".join(values[k] for k in KEYS))
    sys.exit(0)
reference = next(csv.DictReader(open(sys.argv[4])))
failed = False
for key in KEYS:
    exact = not key.startswith("max_")
    ok = values[key] == reference[key] if exact else abs(float(values[key]) - float(reference[key])) <= 1e-3
    failed |= not ok
    print(f"castellated {key:22s} Froude {values[key]:>10s}  OpenFOAM {reference[key]:>10s}  {'ok' if ok else 'DIFFERENT'}")
if failed:
    sys.exit("FAIL: the castellated DTCHull mesh differs from OpenFOAM v1912's")
print("PASS: the castellated DTCHull mesh has OpenFOAM v1912's counts")
