"""Froude's feature edges against OpenFOAM's: the counts of reference/openfoam-v1912-counts.csv equal,
and the same edges (each edge of one file has an edge of the other with both ends within 1e-6 of
the surface's size)."""
import csv
import re
import subprocess
import sys

import numpy as np


def read_emesh(path):
    """Points and edges of a featureEdgeMesh file, ASCII or binary (OpenFOAM writes either)."""
    t = open(path, "rb").read()
    head_end = t.index(b"}", t.index(b"FoamFile"))
    binary = re.search(rb"format\s+binary", t[:head_end]) is not None
    count = re.compile(rb"\n(\d+)\s*\n?\(")
    m = count.search(t, head_end)
    n, s = int(m.group(1)), m.end()
    if binary:
        points = np.frombuffer(t[s:s + 24 * n], dtype="<f8").reshape(n, 3)
        m = count.search(t, s + 24 * n)
        k, s = int(m.group(1)), m.end()
        edges = np.frombuffer(t[s:s + 8 * k], dtype="<i4").reshape(k, 2)
    else:
        end = t.index(b"\n)", s)
        points = np.array(re.findall(rb"\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\)", t[s:end]), dtype=float).reshape(n, 3)
        m = count.search(t, end)
        k = int(m.group(1))
        edges = np.array(re.findall(rb"\((\d+) (\d+)\)", t[m.end():]), dtype=int).reshape(k, 2)
    return points, edges


def edge_keys(points, edges, h):
    """Edges as pairs of grid cells of size h (ends sorted); a point near a cell boundary gets both."""
    keys = set()
    for a, b in edges:
        keys.add(tuple(sorted([tuple(np.floor(points[a] / h).astype(int)), tuple(np.floor(points[b] / h).astype(int))])))
    return keys


def unmatched(pa, ea, pb, eb, tol):
    """Edges of (pa, ea) without an edge of (pb, eb) within tol at both ends."""
    index = {}
    for j, (a, b) in enumerate(eb):
        for p in (a, b):
            index.setdefault(tuple(np.floor(pb[p] / tol).astype(int)), set()).add(j)
    def near(x):
        c = np.floor(x / tol).astype(int)
        found = set()
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    found |= index.get((c[0] + dx, c[1] + dy, c[2] + dz), set())
        return found
    missing = 0
    for a, b in ea:
        ok = any(min(np.abs(pa[a] - pb[eb[j][0]]).max() + np.abs(pa[b] - pb[eb[j][1]]).max(),
                     np.abs(pa[a] - pb[eb[j][1]]).max() + np.abs(pa[b] - pb[eb[j][0]]).max()) <= 2 * tol
                 for j in near(pa[a]) & near(pa[b]))
        missing += 0 if ok else 1
    return missing


name, froude_log, froude_emesh, openfoam_emesh = sys.argv[1:5]
reference = {r["surface"]: r for r in csv.DictReader(open(sys.argv[5]))}[name]
here = sys.path[0]
row = subprocess.run([sys.executable, f"{here}/counts.py", name, froude_log], capture_output=True, text=True, check=True).stdout.strip().split(",")
keys = ["surface", "triangles", "vertices", "points", "edges", "external", "internal", "open", "multiple"]
failed = False
for key, value in zip(keys[1:], row[1:]):
    ok = value == reference[key]
    failed |= not ok
    print(f"{name}: {key:10s} Froude {value:>7s}  OpenFOAM {reference[key]:>7s}  {'ok' if ok else 'DIFFERENT'}")
pf, ef = read_emesh(froude_emesh)
po, eo = read_emesh(openfoam_emesh)
tol = 1e-6 * np.abs(po).max()
a, b = unmatched(pf, ef, po, eo, tol), unmatched(po, eo, pf, ef, tol)
print(f"{name}: edges of Froude without an OpenFOAM edge: {a}; of OpenFOAM without a Froude edge: {b} (tolerance {tol:.2g})")
if failed or a or b:
    sys.exit(f"FAIL: {name}'s feature edges differ from OpenFOAM v1912's")
print(f"PASS: {name}'s feature edges are OpenFOAM v1912's")
