#!/usr/bin/env python3
"""Compares Froude's forces/forceCoeffs files with OpenFOAM's, number by number: every value within
`tolerance` of the reference, relative to the largest magnitude in its column (the same SIMPLE
iterations on the same mesh: only the linear solvers' round-off differs). Exit 1 otherwise.

    compare.py <froude postProcessing dir> <reference dir> <tolerance>
"""
import os
import re
import sys


def rows(path):
    out = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        out.append([float(v) for v in re.sub(r"[()]", " ", line).split()])
    return out


def main():
    post, ref, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    files = {"force.dat": "forces1", "moment.dat": "forces1", "coefficient.dat": "forceCoeffs1"}
    ok = True
    for name, obj in files.items():
        mine, theirs = rows(os.path.join(post, obj, "0", name)), rows(os.path.join(ref, name))
        if len(mine) != len(theirs):
            print(f"FAIL: {name}: {len(mine)} rows, reference {len(theirs)}")
            ok = False
            continue
        worst = 0.0
        for col in range(1, len(theirs[0])):
            scale = max(abs(r[col]) for r in theirs) or 1.0
            worst = max(worst, max(abs(a[col] - b[col]) for a, b in zip(mine, theirs)) / scale)
        good = worst <= tol
        ok = ok and good
        print(f"{'PASS' if good else 'FAIL'}: {name}: {len(mine)} rows, largest difference {worst:.2e} of the column's magnitude (tolerance {tol:g})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
