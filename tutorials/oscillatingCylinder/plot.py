#!/usr/bin/env python3
"""The oscillating cylinder's results: the drag and lift coefficients with the cylinder's
displacement (forces.png), the lift frequency against the forcing frequency (locked in when they
agree) and the mean drag over the second half of the run; the cell types around the cylinder at
the latest time (cellTypes.png) and the wake's vorticity (vorticity.png)."""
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
import shedding  # noqa: E402


def motion():
    """Amplitude (y) and omega of constant/dynamicMeshDict's oscillatingLinearMotion."""
    text = open("constant/dynamicMeshDict").read()
    amplitude = float(re.search(r"amplitude\s+\(\s*\S+\s+(\S+)", text).group(1))
    omega = float(re.search(r"omega\s+([^;\s]+)\s*;", text).group(1))
    return amplitude, omega


def main():
    A, omega = motion()
    f_forcing = omega / (2 * math.pi)
    coeffs = "postProcessing/forceCoeffs/0/coefficient.dat"
    t, cd, cl = shedding.load(coeffs)
    fig, ax = plt.subplots(3, 1, figsize=(9, 6.5), sharex=True)
    ax[0].plot(t, cd, lw=0.8)
    ax[0].set_ylabel("Cd")
    ax[1].plot(t, cl, lw=0.8)
    ax[1].set_ylabel("Cl")
    ax[2].plot(t, A * np.sin(omega * t), lw=0.8, color="k")
    ax[2].set_ylabel("y / D")
    ax[2].set_xlabel("t (s)")
    title = "A = %.2f D, forcing frequency %.4f" % (A, f_forcing)
    try:
        r = shedding.analyse(coeffs)
        title += "; lift frequency %.4f, mean Cd %.4f (shaded)" % (r["St"], r["Cd"])
        for a in ax[:2]:
            a.axvspan(r["t0"], r["t1"], color="0.9", zorder=0)
        w = t >= r["t0"]
        for a, v in zip(ax[:2], (cd, cl)):
            lo, hi = v[w].min(), v[w].max()
            a.set_ylim(lo - 0.5 * (hi - lo) - 1e-3, hi + 0.5 * (hi - lo) + 1e-3)
        print("forcing frequency %.4f, lift frequency %.4f (ratio %.3f), mean Cd = %.4f, Cl amplitude = %.4f (%d periods, t = %.2f to %.2f)"
              % (f_forcing, r["St"], r["St"] / f_forcing, r["Cd"], r["Cl_amplitude"], r["periods"], r["t0"], r["t1"]))
    except SystemExit as e:  # a short run (the regression test's first steps)
        print("no lift frequency: %s" % e)
    for a in ax:
        a.grid(True, alpha=0.3)
    ax[0].set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig("forces.png", dpi=110)
    time = of.latest_time()
    if not time:
        return
    y = A * math.sin(omega * float(time))
    C = of.cell_centres(time)
    types = of.internal(os.path.join(time, "cellTypes"))
    of.plot_cell_types(C, types, "cellTypes.png", (0, y), 2.2, "cellTypes at t = %s, cylinder at y = %.3f D" % (time, y),
                       outline=lambda a: a.add_patch(plt.Circle((0, y), 0.5, fill=False, color="k")))
    of.plot_vorticity(C, of.internal(os.path.join(time, "U"), vector=True), types, "vorticity.png", (-2, 12, -3, 3),
                      "vorticity at t = %s, Re = 100, cylinder at y = %.3f D" % (time, y),
                      inside=lambda px, py: np.hypot(px, py - y) < 0.5, outline=lambda a: a.add_patch(plt.Circle((0, y), 0.5, color="k")))
    print("wrote forces.png, cellTypes.png, vorticity.png")


if __name__ == "__main__":
    main()
