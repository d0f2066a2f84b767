#!/usr/bin/env python3
"""The overset cylinder's results: the force-coefficient history with the Strouhal number and mean
drag (forces.png, etc/plot/shedding.py), the cell types of the overset connectivity around the
cylinder (cellTypes.png) and the vorticity of the latest time in the near wake (vorticity.png)."""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "plot"))
import shedding  # noqa: E402


def foam_list(path):
    text = open(path).read()
    text = re.sub(r"//.*", "", text[text.index("}", text.index("FoamFile")) + 1:])
    m = re.search(r"(\d+)\s*\(", text)
    return text[m.end():]


def cell_centres():
    """The average of each cell's face centres (exact enough for a picture)."""
    mesh = "constant/polyMesh"
    pts = np.array([[float(v) for v in p.split()] for p in re.findall(r"\(([^()]*)\)", foam_list(os.path.join(mesh, "points")))])
    faces = [np.array(f.split(), dtype=int) for f in re.findall(r"\d+\(([^()]*)\)", foam_list(os.path.join(mesh, "faces")))]
    owner = np.array(foam_list(os.path.join(mesh, "owner")).replace(")", " ").split(), dtype=int)[: len(faces)]
    nei_text = foam_list(os.path.join(mesh, "neighbour")).replace(")", " ").split()
    nei = np.array(nei_text, dtype=int)
    fc = np.array([pts[f].mean(axis=0) for f in faces])
    n = owner.max() + 1
    acc, cnt = np.zeros((n, 3)), np.zeros(n)
    np.add.at(acc, owner, fc)
    np.add.at(cnt, owner, 1)
    np.add.at(acc, nei, fc[: len(nei)])
    np.add.at(cnt, nei, 1)
    return acc / cnt[:, None]


def internal(path, vector):
    text = open(path).read()
    kind = "vector" if vector else "scalar"
    m = re.search(r"internalField\s+nonuniform\s+List<%s>\s*(\d+)\s*\((.*?)\)\s*;" % kind, text, re.S)
    if vector:
        return np.array([[float(v) for v in q.split()] for q in re.findall(r"\(([^()]*)\)", m.group(2) + ")")])
    return np.array(m.group(2).split(), dtype=float)


def main():
    coeffs = "postProcessing/forceCoeffs/0/coefficient.dat"
    try:
        r = shedding.analyse(coeffs)
        shedding.plot(coeffs, "forces.png", r)
        print("Strouhal number St = %.4f, mean Cd = %.4f, Cl amplitude = %.4f (%d periods, t = %.2f to %.2f)"
              % (r["St"], r["Cd"], r["Cl_amplitude"], r["periods"], r["t0"], r["t1"]))
    except SystemExit as e:  # a short run (the regression test's first steps): no shedding yet
        print("no Strouhal number: %s" % e)
    times = [d for d in os.listdir(".") if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isdir(d) and d != "0"]
    if not times:
        return
    t = max(times, key=float)
    C = cell_centres()
    types = internal(os.path.join(t, "cellTypes"), False)
    U = internal(os.path.join(t, "U"), True)
    near = (np.abs(C[:, 0]) < 2.2) & (np.abs(C[:, 1]) < 2.2)
    fig, ax = plt.subplots(figsize=(6.5, 6))
    for k, (name, colour) in enumerate((("calculated", "0.75"), ("interpolated", "tab:orange"), ("hole", "tab:blue"))):
        m = near & (types == k)
        ax.scatter(C[m, 0], C[m, 1], s=3, c=colour, label=f"{name} ({int((types == k).sum())})")
    ax.add_patch(plt.Circle((0, 0), 0.5, fill=False, color="k"))
    ax.set_aspect("equal")
    ax.legend(loc="upper right", fontsize=8, markerscale=3)
    ax.set_title("cellTypes at t = %s (background and O-grid cell centres)" % t, fontsize=10)
    fig.tight_layout()
    fig.savefig("cellTypes.png", dpi=110)
    # Vorticity from the non-hole cells near the cylinder and wake.
    w = (types != 2) & (C[:, 0] > -2) & (C[:, 0] < 12) & (np.abs(C[:, 1]) < 3)
    tri = mtri.Triangulation(C[w, 0], C[w, 1])
    x, y = C[w, 0][tri.triangles], C[w, 1][tri.triangles]
    edge = np.max(np.hypot(x - np.roll(x, 1, axis=1), y - np.roll(y, 1, axis=1)), axis=1)
    inside = np.hypot(x.mean(axis=1), y.mean(axis=1)) < 0.5
    tri.set_mask((edge > 0.35) | inside)
    dudy = mtri.LinearTriInterpolator(tri, U[w, 0]).gradient(C[w, 0], C[w, 1])[1]
    dvdx = mtri.LinearTriInterpolator(tri, U[w, 1]).gradient(C[w, 0], C[w, 1])[0]
    omega = np.ma.filled(dvdx - dudy, 0.0)
    fig, ax = plt.subplots(figsize=(10, 3.4))
    c = ax.tricontourf(tri, np.clip(omega, -3, 3), levels=np.linspace(-3, 3, 25), cmap="RdBu_r")
    ax.add_patch(plt.Circle((0, 0), 0.5, color="k"))
    ax.set_aspect("equal")
    fig.colorbar(c, ax=ax, label="vorticity (1/s)")
    ax.set_title("vorticity at t = %s, Re = 100" % t, fontsize=10)
    fig.tight_layout()
    fig.savefig("vorticity.png", dpi=110)
    print("wrote cellTypes.png, vorticity.png" + (", forces.png" if os.path.exists("forces.png") else ""))


if __name__ == "__main__":
    main()
