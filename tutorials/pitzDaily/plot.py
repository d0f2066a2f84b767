#!/usr/bin/env python3
"""Plots of the pitzDaily tutorial at the last written time: the velocity magnitude over the
domain with the recirculation behind the step outlined (U.png), and the reattachment length,
printed and marked. The reattachment point is where the near-wall velocity on the lower wall
behind the step (y = -25.4 mm, 0 < x < 206 mm) turns from backward to forward: the last sign
change of the wall cells' Ux from negative to positive, linearly interpolated between face
centres. Also used by tests/validation/pitzDaily to compare Froude with OpenFOAM."""
import os
import re
import sys

STEP = 0.0254  # step height h (m): blockMeshDict, scale 0.001
WALL_Y = -0.0254  # lower wall behind the step
CONTRACTION_X = 0.206  # where the lower wall starts to rise


def _body(path):
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    return text[text.index("}", text.index("FoamFile")) + 1:] if "FoamFile" in text else text


def read_points(path):
    body = _body(path)
    return [tuple(map(float, m.split())) for m in re.findall(r"\(([-+0-9.eE\s]+)\)", body[body.index("(") + 1:])]


def read_faces(path):
    body = _body(path)
    body = body[body.index("(") + 1:]
    return [list(map(int, m.group(2).split())) for m in re.finditer(r"(\d+)\(([\d\s]+)\)", body)]


def read_labels(path):
    body = _body(path)
    m = re.search(r"(\d+)\s*\(([\d\s]*)\)", body)
    return [int(v) for v in m.group(2).split()]


def read_patches(path):
    body = _body(path)
    out = {}
    for m in re.finditer(r"(\w+)\s*\{([^}]*)\}", body):
        d = dict(re.findall(r"(\w+)\s+([^;]+);", m.group(2)))
        out[m.group(1)] = (int(d["startFace"]), int(d["nFaces"]))
    return out


def read_vectors(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*\d+\s*\((.*?)\n\)\s*;", text, re.S)
    return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", m.group(1))]


def read_scalars(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\((.*?)\)\s*;", text, re.S)
    return [float(v) for v in m.group(1).split()]


class Mesh:
    def __init__(self, case):
        pm = os.path.join(case, "constant", "polyMesh")
        self.points = read_points(os.path.join(pm, "points"))
        self.faces = read_faces(os.path.join(pm, "faces"))
        self.owner = read_labels(os.path.join(pm, "owner"))
        self.patches = read_patches(os.path.join(pm, "boundary"))

    def face_centre(self, f):
        pts = [self.points[p] for p in self.faces[f]]
        return tuple(sum(c) / len(pts) for c in zip(*pts))

    def cell_centres(self):
        """Mean of each cell's points (good enough to plot)."""
        n = max(self.owner) + 1
        pts = [set() for _ in range(n)]
        for f, c in enumerate(self.owner):
            pts[c].update(self.faces[f])
        return [tuple(sum(self.points[p][k] for p in s) / len(s) for k in range(3)) for s in pts]


def reattachment(mesh, U):
    """x (m) where the flow reattaches on the lower wall behind the step."""
    start, n = mesh.patches["lowerWall"]
    rows = []
    for f in range(start, start + n):
        x, y, _ = mesh.face_centre(f)
        if 0 < x < CONTRACTION_X and abs(y - WALL_Y) < 1e-9:
            rows.append((x, U[mesh.owner[f]][0]))
    rows.sort()
    xr = None
    for (x0, u0), (x1, u1) in zip(rows, rows[1:]):
        if u0 < 0 <= u1:
            xr = x0 + (x1 - x0) * (-u0) / (u1 - u0)
    return xr


def latest_time(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0" and os.path.isfile(os.path.join(case, d, "U"))]
    return max(times, key=float)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    t = latest_time(case)
    mesh = Mesh(case)
    U = read_vectors(os.path.join(case, t, "U"))
    xr = reattachment(mesh, U)
    print(f"time {t}: reattachment at x = {xr * 1000:.2f} mm, x/h = {xr / STEP:.3f}")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    C = mesh.cell_centres()
    x = [c[0] * 1000 for c in C]
    y = [c[1] * 1000 for c in C]
    mag = [(u[0] ** 2 + u[1] ** 2) ** 0.5 for u in U]
    import matplotlib.tri as mtri
    tri = mtri.Triangulation(x, y)
    # No triangles across the step (x < 0, y < 0) or outside the tapered outlet section.
    xm = [sum(x[i] for i in t) / 3 for t in tri.triangles]
    ym = [sum(y[i] for i in t) / 3 for t in tri.triangles]
    taper = lambda xx: max(0.0, (xx - CONTRACTION_X * 1000) / (290 - CONTRACTION_X * 1000))
    tri.set_mask([(a < 0 and b < 0) or abs(b) > 25.4 - 8.8 * taper(a) + 0.3 for a, b in zip(xm, ym)])
    fig, ax = plt.subplots(figsize=(11, 3.2))
    tc = ax.tricontourf(tri, mag, levels=40, cmap="viridis")
    ax.tricontour(tri, [u[0] for u in U], levels=[0.0], colors="w", linewidths=0.8)
    ax.axvline(xr * 1000, color="r", lw=1, ls="--")
    ax.set_title(f"pitzDaily, kEpsilon, time {t}: |U| (m/s); white Ux = 0; reattachment x = {xr * 1000:.1f} mm = {xr / STEP:.2f} h")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_aspect("equal")
    fig.colorbar(tc, ax=ax, fraction=0.02)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "U.png"), dpi=130)
    print(f"wrote {os.path.join(case, 'U.png')}")


if __name__ == "__main__":
    main()
