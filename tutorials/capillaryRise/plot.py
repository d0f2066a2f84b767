#!/usr/bin/env python3
"""Plots of the capillaryRise tutorial: the mean height of the water column against time with
Jurin's equilibrium height (height.png), and the water near the meniscus at the last written time
(meniscus.png).

The mean height is the water volume over the channel's cross-section: the phase-1 volume fraction
the solver logs at the end of every step times the channel height (20 mm). Jurin's height for two
parallel walls a distance w apart is where the hydrostatic pressure difference of the two fluids
balances the meniscus' capillary pressure, (rho1 - rho2) g h = 2 sigma cos(theta) / w; the mean
height adds the water above the bottom of a circular meniscus (radius w / (2 cos theta))."""
import math
import os
import re

HEIGHT = 0.02  # channel height (m): blockMeshDict, scale 0.001
WIDTH = 1e-3  # wall distance (m)


def log_heights(path):
    """(t, mean water height) after every step of a solver log."""
    rows, t, fraction = [], None, None
    for line in open(path):
        if line.startswith("Time = "):
            if t is not None and fraction is not None:
                rows.append((t, fraction * HEIGHT))
            t, fraction = float(line.split()[2]), None
        m = re.match(r"Phase-1 volume fraction = (\S+)", line)
        if m:
            fraction = float(m.group(1))
    if t is not None and fraction is not None:
        rows.append((t, fraction * HEIGHT))
    return rows


def jurin(sigma=0.0707106, theta_deg=45.0, rho1=1000.0, rho2=1.0, g=10.0):
    """Jurin's height of the meniscus bottom and the mean height with a circular meniscus (m)."""
    c = math.cos(math.radians(theta_deg))
    h = 2 * sigma * c / ((rho1 - rho2) * g * WIDTH)
    r, a = WIDTH / (2 * c), WIDTH / 2
    above = r * WIDTH - (a * math.sqrt(r * r - a * a) + r * r * math.asin(a / r))  # water above the bottom, per depth
    return h, h + above / WIDTH


def alpha(time):
    text = open(os.path.join(time, "alpha.water")).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\((.*?)\)\s*;", text, re.S)
    return [float(v) for v in m.group(1).split()] if m else None


def main():
    import matplotlib  # here, so that log_heights() serves scripts without matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = log_heights("log.vof")
    h_bottom, h_mean = jurin()
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot([r[0] for r in rows], [1000 * r[1] for r in rows], "-", label="Froude vof: mean height")
    ax.axhline(1000 * h_mean, color="k", ls="--", label=f"Jurin, mean ({1000 * h_mean:.2f} mm)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("water column (mm)")
    ax.legend()
    fig.tight_layout()
    fig.savefig("height.png", dpi=120)
    # The meniscus: alpha on the 20 x 400 cells, the 4 mm around the mean height, last written time.
    times = sorted((d for d in os.listdir(".") if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isdir(d) and d != "0"), key=float)
    if times:
        a = alpha(times[-1])
        if a is not None and len(a) == 20 * 400:
            rows_lo, rows_hi = int(rows[-1][1] / 5e-5) - 40, int(rows[-1][1] / 5e-5) + 40
            rows_lo, rows_hi = max(rows_lo, 0), min(rows_hi, 400)
            grid = [a[j * 20:(j + 1) * 20] for j in range(rows_lo, rows_hi)]
            fig, axis = plt.subplots(figsize=(2.5, 5))
            axis.imshow(grid, origin="lower", cmap="Blues", vmin=0, vmax=1, extent=(0, 1, rows_lo * 0.05, rows_hi * 0.05), aspect="auto")
            axis.set_xlabel("x (mm)")
            axis.set_ylabel("y (mm)")
            axis.set_title(f"alpha.water, t = {times[-1]} s")
            fig.tight_layout()
            fig.savefig("meniscus.png", dpi=120)
    print(f"mean height at t = {rows[-1][0]:.4g} s: {1000 * rows[-1][1]:.3f} mm; Jurin: {1000 * h_mean:.3f} mm (meniscus bottom {1000 * h_bottom:.3f} mm)")
    print("wrote height.png and meniscus.png")


if __name__ == "__main__":
    main()
