#!/usr/bin/env python3
"""Pictures of an overset case's written fields (OpenFOAM ASCII time directories), for the tutorials'
plot scripts: cell centres at a time (the moved points in <time>/polyMesh/points when the grids
move, else constant/polyMesh), internal fields, the cellTypes scatter and a vorticity map (2-D, x-y).

    import overset_fields as of
    t = of.latest_time(); C = of.cell_centres(t)
    of.plot_cell_types(C, of.internal(t + "/cellTypes"), "cellTypes.png", centre=(0, 0), half_width=2.2, title=...)
    of.plot_vorticity(C, of.internal(t + "/U", vector=True), types, "vorticity.png", box=(-2, 12, -3, 3), bodies=[...])
"""
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402


def _foam_list(path):
    text = open(path).read()
    text = re.sub(r"//.*", "", text[text.index("}", text.index("FoamFile")) + 1:])
    m = re.search(r"(\d+)\s*\(", text)
    return text[m.end():]


def latest_time():
    """The latest written time directory other than 0, or None."""
    times = [d for d in os.listdir(".") if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isdir(d) and d != "0"]
    return max(times, key=float) if times else None


def cell_centres(time=None):
    """The average of each cell's face centres (exact enough for a picture), at `time`'s points."""
    mesh = "constant/polyMesh"
    moved = os.path.join(time, "polyMesh", "points") if time else None
    points = moved if moved and os.path.exists(moved) else os.path.join(mesh, "points")
    pts = np.array([[float(v) for v in p.split()] for p in re.findall(r"\(([^()]*)\)", _foam_list(points))])
    faces = [np.array(f.split(), dtype=int) for f in re.findall(r"\d+\(([^()]*)\)", _foam_list(os.path.join(mesh, "faces")))]
    owner = np.array(_foam_list(os.path.join(mesh, "owner")).replace(")", " ").split(), dtype=int)[: len(faces)]
    nei = np.array(_foam_list(os.path.join(mesh, "neighbour")).replace(")", " ").split(), dtype=int)
    fc = np.array([pts[f].mean(axis=0) for f in faces])
    n = owner.max() + 1
    acc, cnt = np.zeros((n, 3)), np.zeros(n)
    np.add.at(acc, owner, fc)
    np.add.at(cnt, owner, 1)
    np.add.at(acc, nei, fc[: len(nei)])
    np.add.at(cnt, nei, 1)
    return acc / cnt[:, None]


def internal(path, vector=False):
    """The internalField of a volScalarField or volVectorField file (nonuniform, ASCII)."""
    text = open(path).read()
    kind = "vector" if vector else "scalar"
    m = re.search(r"internalField\s+nonuniform\s+List<%s>\s*(\d+)\s*\((.*?)\)\s*;" % kind, text, re.S)
    if vector:
        return np.array([[float(v) for v in q.split()] for q in re.findall(r"\(([^()]*)\)", m.group(2) + ")")])
    return np.array(m.group(2).split(), dtype=float)


def plot_cell_types(C, types, png, centre, half_width, title, outline=None):
    """Cell centres near `centre` coloured by cellTypes (0 calculated, 1 interpolated, 2 hole);
    `outline(ax)` draws the bodies."""
    near = (np.abs(C[:, 0] - centre[0]) < half_width) & (np.abs(C[:, 1] - centre[1]) < half_width)
    fig, ax = plt.subplots(figsize=(6.5, 6))
    for k, (name, colour) in enumerate((("calculated", "0.75"), ("interpolated", "tab:orange"), ("hole", "tab:blue"))):
        m = near & (types == k)
        ax.scatter(C[m, 0], C[m, 1], s=3, c=colour, label=f"{name} ({int((types == k).sum())})")
    if outline:
        outline(ax)
    ax.set_aspect("equal")
    ax.legend(loc="upper right", fontsize=8, markerscale=3)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def plot_vorticity(C, U, types, png, box, title, inside=None, outline=None, max_edge=0.35, limit=3.0, figsize=(10, 3.4)):
    """dv/dx - du/dy from the non-hole cells in `box` (x0, x1, y0, y1), linear on their Delaunay
    triangulation; triangles longer than `max_edge` or with `inside(x, y)` true (a body) are left out."""
    w = (types != 2) & (C[:, 0] > box[0]) & (C[:, 0] < box[1]) & (C[:, 1] > box[2]) & (C[:, 1] < box[3])
    tri = mtri.Triangulation(C[w, 0], C[w, 1])
    x, y = C[w, 0][tri.triangles], C[w, 1][tri.triangles]
    edge = np.max(np.hypot(x - np.roll(x, 1, axis=1), y - np.roll(y, 1, axis=1)), axis=1)
    mask = edge > max_edge
    if inside:
        mask |= inside(x.mean(axis=1), y.mean(axis=1))
    # Slivers (nearly collinear centres of a polar grid) would give meaningless gradients.
    mask |= mtri.TriAnalyzer(tri).circle_ratios(rescale=False) < 0.01
    tri.set_mask(mask)
    dudy = mtri.LinearTriInterpolator(tri, U[w, 0]).gradient(C[w, 0], C[w, 1])[1]
    dvdx = mtri.LinearTriInterpolator(tri, U[w, 1]).gradient(C[w, 0], C[w, 1])[0]
    omega = np.nan_to_num(np.ma.filled(dvdx - dudy, np.nan), nan=0.0)
    fig, ax = plt.subplots(figsize=figsize)
    c = ax.tricontourf(tri, omega, levels=np.linspace(-limit, limit, 25), cmap="RdBu_r", extend="both")
    if outline:
        outline(ax)
    ax.set_aspect("equal")
    fig.colorbar(c, ax=ax, label="vorticity (1/s)")
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
