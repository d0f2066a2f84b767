#!/usr/bin/env python3
"""Vortex shedding from a force-coefficient history (forceCoeffs' coefficient.dat): the Strouhal
number St = f D / U from the upward crossings of the lift coefficient through its mean, and the
mean drag and the lift amplitude over the whole periods between the first and last crossing
(time-weighted: the steps may vary). Only the record from `--from` on (default: its second half)
is used, so that the start-up is left out.

    shedding.py coefficient.dat [--from T] [--D 1] [--U 1] [--png forces.png]

As a module: analyse(path, t_from=None, D=1, U=1) -> dict(St, Cd, Cl_amplitude, periods, t0, t1).
"""
import argparse

import numpy as np


def load(path):
    d = np.loadtxt(path, comments="#", ndmin=2)
    return d[:, 0], d[:, 1], d[:, 3]  # Time, Cd, Cl (OpenFOAM's column order)


def analyse(path, t_from=None, D=1.0, U=1.0):
    t, cd, cl = load(path)
    if t_from is None:
        t_from = 0.5 * (t[0] + t[-1])
    keep = t >= t_from
    t, cd, cl = t[keep], cd[keep], cl[keep]
    s = cl - cl.mean()
    up = [t[i] - s[i] * (t[i + 1] - t[i]) / (s[i + 1] - s[i]) for i in range(len(s) - 1) if s[i] < 0 <= s[i + 1]]
    if len(up) < 4:
        raise SystemExit(f"{path}: {max(len(up) - 1, 0)} shedding periods after t = {t_from:g}; at least 3 are needed")
    t0, t1 = up[0], up[-1]
    periods = len(up) - 1
    f = periods / (t1 - t0)
    w = (t >= t0) & (t <= t1)
    mean_cd = np.trapz(cd[w], t[w]) / (t[w][-1] - t[w][0])
    amp = 0.5 * (cl[w].max() - cl[w].min())
    return {"St": f * D / U, "Cd": mean_cd, "Cl_amplitude": amp, "periods": periods, "t0": t0, "t1": t1}


def plot(path, png, result):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, cd, cl = load(path)
    fig, ax = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
    ax[0].plot(t, cd, lw=0.8)
    ax[0].axhline(result["Cd"], color="k", ls="--", lw=0.6, label="mean %.4f" % result["Cd"])
    ax[0].set_ylabel("Cd")
    ax[0].legend(loc="upper right", fontsize=8)
    ax[1].plot(t, cl, lw=0.8)
    ax[1].set_ylabel("Cl")
    ax[1].set_xlabel("t (s)")
    w = t >= result["t0"]  # the start-up's impulse would flatten the rest: scale to the analysed part
    for a, v in zip(ax, (cd, cl)):
        a.axvspan(result["t0"], result["t1"], color="0.9", zorder=0)
        a.grid(True, alpha=0.3)
        lo, hi = v[w].min(), v[w].max()
        pad = 0.5 * (hi - lo) + 1e-3
        a.set_ylim(lo - pad, hi + pad)
    ax[0].set_title("St = %.4f, mean Cd = %.4f over %d periods (shaded)" % (result["St"], result["Cd"], result["periods"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("file")
    p.add_argument("--from", dest="t_from", type=float)
    p.add_argument("--D", type=float, default=1.0)
    p.add_argument("--U", type=float, default=1.0)
    p.add_argument("--png")
    a = p.parse_args()
    r = analyse(a.file, a.t_from, a.D, a.U)
    print("Strouhal number St = %.4f, mean Cd = %.4f, Cl amplitude = %.4f (%d periods, t = %.2f to %.2f)"
          % (r["St"], r["Cd"], r["Cl_amplitude"], r["periods"], r["t0"], r["t1"]))
    if a.png:
        plot(a.file, a.png, r)


if __name__ == "__main__":
    main()
