#!/usr/bin/env python3
"""Mean drag coefficient of two force-coefficient histories over [t0, t1] (trapezoidal time average),
and the largest difference of their Cd at common times; exit 1 unless the means agree within
`tolerance` (a fraction of the first).

    compare.py fixed.dat moving.dat <t0> <t1> <tolerance>
"""
import sys

import numpy as np


def history(path):
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    a = np.array([[float(v) for v in r[:2]] for r in rows])
    return a[:, 0], a[:, 1]


def mean(t, y, t0, t1):
    m = (t >= t0) & (t <= t1)
    return np.trapz(y[m], t[m]) / (t[m][-1] - t[m][0])


def main():
    fixed, moving, t0, t1, tol = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
    tf, cf = history(fixed)
    tm, cm = history(moving)
    a, b = mean(tf, cf, t0, t1), mean(tm, cm, t0, t1)
    grid = np.linspace(t0, t1, 61)
    worst = np.max(np.abs(np.interp(grid, tm, cm) / np.interp(grid, tf, cf) - 1))
    ok = abs(b / a - 1) <= tol
    print(f"{'PASS' if ok else 'FAIL'}: mean Cd over [{t0:g}, {t1:g}] s: fixed {a:.4f}, moving {b:.4f} "
          f"({100 * (b / a - 1):+.2f}%, tolerance {100 * tol:g}%); largest instantaneous difference {100 * worst:.2f}%")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
