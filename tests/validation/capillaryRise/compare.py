#!/usr/bin/env python3
"""Compares Froude's mean column height h(t) with interFoam's on the capillaryRise case.

    compare.py <reference .dat> <result .dat> <tolerance m> [<plot.png>]

Froude's curve is interpolated linearly in time onto the reference's times up to the result's
last time; the largest difference must not exceed the tolerance (3 % of the wall distance). With
the whole run (t >= 0.25 s) also reports the mean height over the last 0.25 s (about one
oscillation period) of both against Jurin's.
"""
import math
import sys


def load(path):
    return [tuple(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith("#")]


def interp(rows, t):
    if t <= rows[0][0]:
        return rows[0][1]
    lo, hi = 0, len(rows) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if rows[mid][0] <= t:
            lo = mid
        else:
            hi = mid
    a, b = rows[lo], rows[hi]
    w = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
    return (1 - w) * a[1] + w * b[1]


def window_mean(rows, t0, t1):
    """Time average of h over [t0, t1] (trapezoidal on the rows' times)."""
    pts = [r for r in rows if t0 <= r[0] <= t1]
    area = sum(0.5 * (a[1] + b[1]) * (b[0] - a[0]) for a, b in zip(pts, pts[1:]))
    return area / (pts[-1][0] - pts[0][0])


def main():
    ref, res, tol = load(sys.argv[1]), load(sys.argv[2]), float(sys.argv[3])
    t_end = res[-1][0]
    ref = [r for r in ref if r[0] <= t_end + 1e-12]
    d, t_worst = max((abs(interp(res, r[0]) - r[1]), r[0]) for r in ref)
    print(f"mean height: max |Froude - interFoam| = {d * 1e6:.1f} um at t = {t_worst:.4f} s over [0, {t_end:.4g}] s "
          f"(tolerance {tol * 1e6:.1f} um); at the end {res[-1][1] * 1000:.4f} mm against {interp(ref, t_end) * 1000:.4f} mm")
    if t_end >= 0.25:
        c = math.cos(math.radians(45))
        w, h = 1e-3, 2 * 0.0707106 * c / (999 * 10 * 1e-3)
        r, a = w / (2 * c), w / 2
        jurin_mean = h + (r * w - (a * math.sqrt(r * r - a * a) + r * r * math.asin(a / r))) / w
        for name, rows in (("Froude", res), ("interFoam", ref)):
            m = window_mean(rows, t_end - 0.25, t_end)
            print(f"{name}: mean height over the last 0.25 s {m * 1000:.3f} mm, Jurin {jurin_mean * 1000:.3f} mm "
                  f"({100 * (m - jurin_mean) / jurin_mean:+.1f} %)")
    if len(sys.argv) > 4:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot([r[0] for r in ref], [1000 * r[1] for r in ref], "k-", label="interFoam v1912")
        ax.plot([r[0] for r in res], [1000 * r[1] for r in res], "r--", label="Froude vof")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("mean water height (mm)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(sys.argv[4], dpi=120)
    if d > tol:
        sys.exit("FAIL: the column height departs from interFoam's by more than the tolerance")
    print("PASS")


if __name__ == "__main__":
    main()
