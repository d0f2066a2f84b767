#!/usr/bin/env python3
"""Compares Froude's front and height curves (front_height.py output) with interFoam's.

    compare.py <reference .dat> <result .dat> <tolerance m> [<plot.png>]

Froude's curves are interpolated linearly in time onto the reference's times in [0, 0.4] s; the
largest difference of each curve must not exceed the tolerance (3 % of the tank width in CI).
"""
import sys


def load(path):
    rows = [tuple(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith("#")]
    return rows


def interp(rows, t, k):
    if t <= rows[0][0]:
        return rows[0][k]
    for a, b in zip(rows, rows[1:]):
        if a[0] <= t <= b[0]:
            w = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
            return (1 - w) * a[k] + w * b[k]
    return rows[-1][k]


def main():
    ref, res, tol = load(sys.argv[1]), load(sys.argv[2]), float(sys.argv[3])
    ref = [r for r in ref if r[0] <= 0.4 + 1e-9]
    if res[-1][0] < ref[-1][0] - 1e-6:
        sys.exit(f"FAIL: the result ends at t = {res[-1][0]}, before the reference's {ref[-1][0]}")
    worst = {}
    for k, name in ((1, "front"), (2, "height")):
        d = max((abs(interp(res, r[0], k) - r[k]), r[0]) for r in ref)
        worst[name] = d
        print(f"{name}: max |Froude - interFoam| = {d[0]*1000:.2f} mm at t = {d[1]:.4f} s (tolerance {tol*1000:.2f} mm)")
    if len(sys.argv) > 4:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        for k, name, c in ((1, "front on the floor", "C0"), (2, "height on the left wall", "C1")):
            ax.plot([r[0] for r in ref], [r[k] for r in ref], c, lw=2, alpha=0.5, label=f"{name}, interFoam v1912")
            ax.plot([r[0] for r in res if r[0] <= 0.4], [r[k] for r in res if r[0] <= 0.4], c + "--", label=f"{name}, Froude vof")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("position (m)")
        ax.set_title("damBreak (OpenFOAM tutorial, 2268 cells)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(sys.argv[4], dpi=120)
    if any(v[0] > tol for v in worst.values()):
        sys.exit("FAIL: a curve differs from interFoam's by more than the tolerance")
    print("PASS")


if __name__ == "__main__":
    main()
