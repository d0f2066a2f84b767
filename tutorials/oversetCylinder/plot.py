#!/usr/bin/env python3
"""The overset cylinder's results: the force-coefficient history with the Strouhal number and mean
drag (forces.png, etc/plot/shedding.py), the cell types of the overset connectivity around the
cylinder (cellTypes.png) and the vorticity of the latest time in the near wake (vorticity.png)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "plot"))
import overset_fields as of  # noqa: E402
import shedding  # noqa: E402


def main():
    coeffs = "postProcessing/forceCoeffs/0/coefficient.dat"
    try:
        r = shedding.analyse(coeffs)
        shedding.plot(coeffs, "forces.png", r)
        print("Strouhal number St = %.4f, mean Cd = %.4f, Cl amplitude = %.4f (%d periods, t = %.2f to %.2f)"
              % (r["St"], r["Cd"], r["Cl_amplitude"], r["periods"], r["t0"], r["t1"]))
    except SystemExit as e:  # a short run (the regression test's first steps): no shedding yet
        print("no Strouhal number: %s" % e)
    t = of.latest_time()
    if not t:
        return
    C = of.cell_centres(t)
    types = of.internal(os.path.join(t, "cellTypes"))
    of.plot_cell_types(C, types, "cellTypes.png", (0, 0), 2.2, "cellTypes at t = %s (background and O-grid cell centres)" % t,
                       outline=lambda ax: ax.add_patch(plt.Circle((0, 0), 0.5, fill=False, color="k")))
    of.plot_vorticity(C, of.internal(os.path.join(t, "U"), vector=True), types, "vorticity.png", (-2, 12, -3, 3),
                      "vorticity at t = %s, Re = 100" % t, inside=lambda x, y: np.hypot(x, y) < 0.5,
                      outline=lambda ax: ax.add_patch(plt.Circle((0, 0), 0.5, color="k")))
    print("wrote cellTypes.png, vorticity.png" + (", forces.png" if os.path.exists("forces.png") else ""))


if __name__ == "__main__":
    main()
