#!/usr/bin/env python3
"""Plane Poiseuille flow check: every cell's velocity of the latest time against
    u(y) = G / (2 nu) y (H - y),  v = 0,   G = (p_in - p_out) / L,
at the cell centre (the average of the cell's points: exact for the hexahedra and triangular
prisms used here). On an overset mesh (a cellTypes field at that time) the holes, which hold no
solution, are left out. Exit 1 when the largest deviation exceeds `tolerance` (a fraction of the exact
centreline velocity G H^2 / (8 nu)).

    compare.py <case dir> <tolerance>
"""
import os
import re
import sys

L, H, NU, DP = 2.0, 1.0, 0.1, 0.16


def foam_list(path):
    text = open(path).read()
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*\(", text)
    return text[m.end():text.rindex(")")]


def main():
    case, tol = sys.argv[1], float(sys.argv[2])
    mesh = os.path.join(case, "constant", "polyMesh")
    pts = [tuple(map(float, p.split())) for p in re.findall(r"\(([^()]*)\)", foam_list(os.path.join(mesh, "points")))]
    faces = [list(map(int, f.split())) for f in re.findall(r"\d+\(([^()]*)\)", foam_list(os.path.join(mesh, "faces")))]
    owner = list(map(int, foam_list(os.path.join(mesh, "owner")).split()))
    neighbour = list(map(int, foam_list(os.path.join(mesh, "neighbour")).split()))
    n_cells = max(owner) + 1
    cell_points = [set() for _ in range(n_cells)]
    for f, o in enumerate(owner):
        cell_points[o].update(faces[f])
    for f, n in enumerate(neighbour):
        cell_points[n].update(faces[f])
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isdir(os.path.join(case, d))]
    t = max(times, key=float)
    text = open(os.path.join(case, t, "U")).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    U = [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", m.group(2) + ")")]
    skip = set()
    types_file = os.path.join(case, t, "cellTypes")
    if os.path.exists(types_file):
        text = open(types_file).read()
        m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
        types = [float(v) for v in m.group(2).split()] if m else [0.0] * n_cells
        skip = {c for c, v in enumerate(types) if v == 2}
    G = DP / L
    umax = G * H * H / (8 * NU)
    worst, where = 0.0, -1
    for c, ps in enumerate(cell_points):
        if c in skip:
            continue
        y = sum(pts[p][1] for p in ps) / len(ps)
        exact = G / (2 * NU) * y * (H - y)
        d = max(abs(U[c][0] - exact), abs(U[c][1]))
        if d > worst:
            worst, where = d, c
    ok = worst / umax <= tol
    holes = f" ({len(skip)} holes left out)" if skip else ""
    print(f"{'PASS' if ok else 'FAIL'}: {n_cells} cells{holes}, time {t}: max |U - U_exact| = {worst / umax:.3e} u_max "
          f"(cell {where}), tolerance {tol:g} u_max")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
