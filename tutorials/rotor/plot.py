#!/usr/bin/env python3
"""The rotor's results: the torque of the fluid on the blades about the axis, pressure and viscous
parts, per metre of span (torque.png: the blades are one cell, 0.02 m, deep), the cell types of the
connectivity at the last time (cellTypes.png) and the vorticity there (vorticity.png)."""
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "plot"))
import overset_fields as of  # noqa: E402

DEPTH = 0.02  # m, the mesh's one cell
OMEGA = 2.0   # rad/s, constant/dynamicMeshDict
HALF_LENGTH, HALF_THICKNESS = 0.3, 0.05


def moments(path):
    """Time and the z moments (total, pressure, viscous) of forces' moment.dat."""
    rows = []
    for line in open(path):
        if line.startswith("#"):
            continue
        v = [float(x) for x in re.sub(r"[()]", " ", line).split()]
        rows.append((v[0], v[3], v[6], v[9]))
    return np.array(rows)


def blade(angle):
    """The blade pair's outline (a rectangle) turned by `angle` about the axis."""
    c, s = math.cos(angle), math.sin(angle)
    corners = [(-HALF_LENGTH, -HALF_THICKNESS), (HALF_LENGTH, -HALF_THICKNESS), (HALF_LENGTH, HALF_THICKNESS), (-HALF_LENGTH, HALF_THICKNESS)]
    return [(c * x - s * y, s * x + c * y) for x, y in corners]


def main():
    m = moments("postProcessing/forces/0/moment.dat")
    t = m[:, 0]
    fig, ax = plt.subplots(figsize=(9, 4))
    for k, name in ((1, "total"), (2, "pressure"), (3, "viscous")):
        ax.plot(t * OMEGA / (2 * math.pi), m[:, k] / DEPTH, lw=0.8, label=name)
    after = t * OMEGA / (2 * math.pi) > 0.1  # the impulsive start would flatten the rest: scale to what follows
    if after.sum() > 1:
        lo, hi = (m[after, 1:] / DEPTH).min(), (m[after, 1:] / DEPTH).max()
        ax.set_ylim(lo - 0.2 * (hi - lo), hi + 0.2 * (hi - lo))
    ax.set_xlabel("revolutions")
    ax.set_ylabel("torque about z (N m / m, rho = 1)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    late = t >= 0.5 * t[-1]
    mean = np.trapz(m[late, 1], t[late]) / (t[late][-1] - t[late][0]) / DEPTH
    ax.set_title("torque of the fluid on the blades; mean over the second half %.4g N m / m" % mean, fontsize=10)
    fig.tight_layout()
    fig.savefig("torque.png", dpi=110)
    print("mean torque on the blades over the second half: %.4g N m per metre of span (power %.4g W/m)" % (mean, -mean * OMEGA))
    time = of.latest_time()
    if not time:
        return
    angle = OMEGA * float(time)
    C = of.cell_centres(time)
    types = of.internal(os.path.join(time, "cellTypes"))
    outline = lambda a, fill=False: a.add_patch(plt.Polygon(blade(angle), fill=fill, color="k"))  # noqa: E731
    of.plot_cell_types(C, types, "cellTypes.png", (0, 0), 0.6, "cellTypes at t = %s (%.2f revolutions)" % (time, angle / (2 * math.pi)),
                       outline=outline)

    def inside(x, y):
        c, s = math.cos(-angle), math.sin(-angle)
        return (np.abs(c * x - s * y) < HALF_LENGTH) & (np.abs(s * x + c * y) < HALF_THICKNESS)

    of.plot_vorticity(C, of.internal(os.path.join(time, "U"), vector=True), types, "vorticity.png", (-1, 1, -1, 1),
                      "vorticity at t = %s" % time, inside=inside, outline=lambda a: outline(a, True), max_edge=0.06, limit=10.0,
                      figsize=(6.5, 5.5))
    print("wrote torque.png, cellTypes.png, vorticity.png")


if __name__ == "__main__":
    main()
