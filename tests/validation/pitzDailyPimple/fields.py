#!/usr/bin/env python3
"""Cell values of Ux, Uy, p, k and epsilon at t = 0.005 of a pitzDaily PIMPLE case:
    fields.py write <case> <out.dat.gz>            (the reference, from OpenFOAM's run)
    fields.py compare <case> <ref.dat.gz> <tol>    (max |a - b| / max |b| per field <= tol)"""
import gzip
import re
import sys

FIELDS = ("U", "p", "k", "epsilon")


def internal(path):
    s = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*\d+\s*\(", s)
    body = s[m.end():s.index("\n)", m.end())]
    if m.group(1) == "vector":
        return [tuple(map(float, t.split()))[:2] for t in re.findall(r"\(([^()]*)\)", body)]
    return [(float(x),) for x in body.split()]


def columns(case):
    cols, names = [], []
    for f in FIELDS:
        v = internal(f"{case}/0.005/{f}")
        for c in range(len(v[0])):
            cols.append([row[c] for row in v])
            names.append(f + ("xy"[c] if len(v[0]) > 1 else ""))
    return names, cols


def main():
    mode, case = sys.argv[1], sys.argv[2]
    names, cols = columns(case)
    if mode == "write":
        with gzip.open(sys.argv[3], "wt") as f:
            f.write("# " + " ".join(names) + "\n")
            for row in zip(*cols):
                f.write(" ".join(f"{v:.10g}" for v in row) + "\n")
        return
    tol = float(sys.argv[4])
    with gzip.open(sys.argv[3], "rt") as f:
        f.readline()
        ref = list(zip(*[tuple(map(float, line.split())) for line in f]))
    worst = 0.0
    for name, a, b in zip(names, cols, ref):
        if len(a) != len(b):
            sys.exit(f"FAIL: {len(a)} cells, the reference has {len(b)}")
        scale = max(abs(v) for v in b)
        d = max(abs(x - y) for x, y in zip(a, b)) / scale
        worst = max(worst, d)
        print(f"{name}: max difference {d:.3g} of max |{name}| ({scale:.4g})")
    if worst > tol:
        sys.exit(f"FAIL: {worst:.3g} > {tol:g}")
    print("PASS")


if __name__ == "__main__":
    main()
