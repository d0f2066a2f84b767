#!/usr/bin/env python3
"""Velocity profile of the channel tutorial against plane Poiseuille flow,
    u(y) = G / (2 nu) y (H - y),   G = (p_in - p_out) / L,
in the column of cells at mid-length (x = L/2) of the last time. Writes profile.png and prints the
largest deviation as a fraction of the exact centreline velocity G H^2 / (8 nu). The mesh is the
tutorial's nx x ny block (cells numbered x fastest)."""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

L, H, NU, DP = 2.0, 1.0, 0.1, 0.16


def latest_time():
    times = [d for d in os.listdir(".") if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isdir(d)]
    return max(times, key=float)


def velocities(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", m.group(2) + ")")]


def main():
    t = latest_time()
    U = velocities(os.path.join(t, "U"))
    nx, ny = map(int, re.search(r"hex \([^)]*\) \((\d+) (\d+) 1\)", open("system/blockMeshDict").read()).groups())
    G = DP / L
    umax = G * H * H / (8 * NU)
    i = nx // 2
    y = [(j + 0.5) * H / ny for j in range(ny)]
    u = [U[i + nx * j][0] for j in range(ny)]
    exact = [G / (2 * NU) * yy * (H - yy) for yy in y]
    err = max(abs(a - b) for a, b in zip(u, exact)) / umax
    fine = [k * H / 200 for k in range(201)]
    plt.plot([G / (2 * NU) * yy * (H - yy) for yy in fine], fine, "-", label="exact (Poiseuille)")
    plt.plot(u, y, "o", ms=3, label=f"Froude flow, {nx}x{ny} cells")
    plt.xlabel("u (m/s)")
    plt.ylabel("y (m)")
    plt.title(f"plane Poiseuille flow: max |u - u_exact| = {100 * err:.3g}% of u_max")
    plt.legend()
    plt.tight_layout()
    plt.savefig("profile.png", dpi=120)
    print(f"max |u - u_exact| / u_max = {err:.3e} at x = L/2 (time {t}); wrote profile.png")


if __name__ == "__main__":
    sys.exit(main())
