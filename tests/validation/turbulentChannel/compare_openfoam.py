#!/usr/bin/env python3
"""The turbulent channel against OpenFOAM v1912 simpleFoam on the same case (reference/, written by
generate-reference.sh): every cell's U, k, omega and nut after the same 3000 SIMPLE iterations, and
the driving gradient.

    compare_openfoam.py <case dir> <reference dir> <tolerance>

Differences are relative to each field's largest magnitude (the gradient's to itself); exit 1 when
any exceeds the tolerance.
"""
import gzip
import os
import re
import sys


def internal_field(text):
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if m.group(1) == "vector":
        return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", m.group(3) + ")")]
    return [(float(v),) for v in m.group(3).split()]


def gradient(text):
    return float(re.search(r"gradient\s+([-0-9.eE+]+)\s*;", text).group(1))


def main():
    case, ref, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    t = max((d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and float(d) > 0), key=float)
    ok = True
    for name in ("U", "k", "omega", "nut"):
        ours = internal_field(open(os.path.join(case, t, name)).read())
        theirs = internal_field(gzip.open(os.path.join(ref, name + ".gz"), "rt").read())
        if len(ours) != len(theirs):
            print("FAIL: %s has %d cells, the reference %d" % (name, len(ours), len(theirs)))
            return 1
        scale = max(abs(c) for v in theirs for c in v)
        diff = max(abs(a - b) for u, v in zip(ours, theirs) for a, b in zip(u, v)) / scale
        ok &= diff <= tol
        print("%s: %s largest difference %.2e of its maximum %.4g (tolerance %.0e)" % ("PASS" if diff <= tol else "FAIL", name, diff, scale, tol))
    g_ours = gradient(open(os.path.join(case, t, "uniform", "momentumSourceProperties")).read())
    g_ref = gradient(open(os.path.join(ref, "momentumSourceProperties")).read())
    d = abs(g_ours - g_ref) / abs(g_ref)
    ok &= d <= tol
    print("%s: pressure gradient %.10g against simpleFoam's %.10g: %.2e (tolerance %.0e)" % ("PASS" if d <= tol else "FAIL", g_ours, g_ref, d, tol))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
