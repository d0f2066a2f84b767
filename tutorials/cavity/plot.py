#!/usr/bin/env python3
"""Plots of the cavity tutorial: velocity profiles through the cavity centre at the last time
(u along the vertical centreline, v along the horizontal one), and the residual history from
log.flow. Writes centreline.png and residuals.png. The mesh is the tutorial's uniform n x n block,
cells numbered x fastest, so cell (i, j) is i + n j."""
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def latest_time():
    times = [d for d in os.listdir(".") if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isdir(d)]
    return max(times, key=float)


def velocities(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", m.group(2) + ")")]


def residuals(log):
    hist = {}
    step = 0
    seen = set()
    for line in open(log):
        if line.startswith("Time = "):
            step += 1
            seen = set()
        m = re.search(r"Solving for (\w+), Initial residual = ([0-9.eE+-]+)", line)
        if m and m.group(1) not in seen:  # the first solve of each field per step
            seen.add(m.group(1))
            hist.setdefault(m.group(1), []).append((step, float(m.group(2))))
    return hist


def main():
    t = latest_time()
    U = velocities(os.path.join(t, "U"))
    n = int(round(math.sqrt(len(U))))
    h = 0.1 / n
    mid = [n // 2 - 1, n // 2] if n % 2 == 0 else [n // 2]
    y = [(j + 0.5) * h for j in range(n)]
    u = [sum(U[i + n * j][0] for i in mid) / len(mid) for j in range(n)]
    v = [sum(U[i + n * j][1] for j in mid) / len(mid) for i in range(n)]
    fig, ax = plt.subplots(1, 2, figsize=(9, 4))
    ax[0].plot(u, y, "o-")
    ax[0].set_xlabel("u (m/s) at x = 0.05 m")
    ax[0].set_ylabel("y (m)")
    ax[1].plot(y, v, "o-")
    ax[1].set_xlabel("x (m)")
    ax[1].set_ylabel("v (m/s) at y = 0.05 m")
    fig.suptitle(f"cavity, Re = 10, t = {t} s")
    fig.tight_layout()
    fig.savefig("centreline.png", dpi=120)

    hist = residuals("log.flow")
    fig, ax = plt.subplots(figsize=(6, 4))
    for field, pts in sorted(hist.items()):
        pts = [(s, r) for s, r in pts if r > 0]
        ax.semilogy([s for s, _ in pts], [r for _, r in pts], label=field)
    ax.set_xlabel("time step")
    ax.set_ylabel("initial residual")
    ax.legend()
    fig.tight_layout()
    fig.savefig("residuals.png", dpi=120)
    print("wrote centreline.png, residuals.png")


if __name__ == "__main__":
    sys.exit(main())
