#!/usr/bin/env python3
"""Surge front of a collapsing column (make_case.sh) against the experiment's, non-dimensional.

    compare.py <probes file> <a (m)> <experiment .csv> <tolerance> [<plot.png>] [<result .dat>]

The front is where alpha falls through 0.5 along the floor cells' centres (the probes), linearly
interpolated between the last cell at or above 0.5 and the next; Z = front/a, T = t sqrt(2g/a).
At every experimental point with T >= 1 (earlier, the experiments' gate opening dominates), the
computed Z at that T must lie within `tolerance` (relative) of the measured Z.
"""
import math
import sys


def front_curve(path, a):
    xs, rows = [], []
    for line in open(path):
        if line.startswith("# Probe"):
            xs.append(float(line[line.index("(") + 1 :].split()[0]))
        elif line.strip() and not line.startswith("#"):
            v = [float(s) for s in line.split()]
            rows.append((v[0], v[1:]))
    curve = []
    for t, alpha in rows:
        i = 0
        while i + 1 < len(alpha) and alpha[i + 1] >= 0.5:
            i += 1
        x = xs[i]
        if i + 1 < len(alpha) and alpha[i] > alpha[i + 1]:
            x += (xs[i + 1] - xs[i]) * (alpha[i] - 0.5) / (alpha[i] - alpha[i + 1])
        curve.append((t * math.sqrt(2 * 9.81 / a), x / a))
    return curve


def at(curve, T):
    for (t0, z0), (t1, z1) in zip(curve, curve[1:]):
        if t0 <= T <= t1:
            return z0 + (z1 - z0) * (T - t0) / (t1 - t0)
    return None


def main():
    probes, a, exp_path, tol = sys.argv[1], float(sys.argv[2]), sys.argv[3], float(sys.argv[4])
    curve = front_curve(probes, a)
    exp = [tuple(map(float, l.split(","))) for l in open(exp_path) if l[0].isdigit()]
    worst, failed = 0.0, False
    for T, Z in exp:
        if T < 1.0:
            continue
        z = at(curve, T)
        if z is None:
            print(f"T = {T}: beyond the computed time ({curve[-1][0]:.3f})")
            failed = True
            continue
        rel = (z - Z) / Z
        worst = max(worst, abs(rel))
        print(f"T = {T:5.3f}  Z measured {Z:6.3f}  computed {z:6.3f}  ({100 * rel:+5.1f} %)")
    print(f"largest deviation {100 * worst:.1f} % (tolerance {100 * tol:.0f} %)")
    if len(sys.argv) > 6:
        open(sys.argv[6], "w").write("# T Z\n" + "".join(f"{T:.6g} {Z:.6g}\n" for T, Z in curve))
    if len(sys.argv) > 5 and sys.argv[5]:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 4))
        ax.plot([c[0] for c in curve], [c[1] for c in curve], label="Froude vof")
        ax.plot([e[0] for e in exp], [e[1] for e in exp], "ko", label="experiment")
        ax.set_xlabel("T = t sqrt(2g/a)")
        ax.set_ylabel("Z = front / a")
        ax.legend()
        fig.tight_layout()
        fig.savefig(sys.argv[5], dpi=120)
    if failed or worst > tol:
        sys.exit("FAIL")
    print("PASS")


if __name__ == "__main__":
    main()
