"""Compares the gauges of two height.dat files (Froude's interfaceHeight and interFoam's, integrated by
sets_to_height.py) over a time window: per gauge the zero up-crossing mean wave height, and the elevation
histories' difference (interpolated onto the reference's times; its RMS or its largest magnitude, `metric`),
both as fractions of the target height.
    compare.py <reference height.dat[.gz]> <height.dat> <H> <from> <gauges "0 1 2"> <height tol> <elevation tol>
               <metric: rms|max> [plot.png]
Exits non-zero when a tolerance is exceeded."""
import gzip
import sys

import numpy as np


def load(path):
    f = gzip.open(path, "rt") if path.endswith(".gz") else open(path)
    d = np.loadtxt(f, comments="#", ndmin=2)
    return d[:, 0], d[:, 2::2]


def mean_height(t, eta):
    """Zero up-crossing: the mean over whole waves of (crest - trough) between successive up-crossings."""
    s = eta - eta.mean()
    up = np.where((s[:-1] < 0) & (s[1:] >= 0))[0]
    h = [eta[a:b + 1].max() - eta[a:b + 1].min() for a, b in zip(up[:-1], up[1:])]
    return float(np.mean(h)) if h else float("nan"), len(h)


ref_path, ours_path, H, t0, gauges, tol_h, tol_e, metric = sys.argv[1:9]
plot = sys.argv[9] if len(sys.argv) > 9 else None
H, t0, tol_h, tol_e = float(H), float(t0), float(tol_h), float(tol_e)
if metric not in ("rms", "max"):
    sys.exit("metric: rms or max")
gauges = [int(g) for g in gauges.split()]
tr, er = load(ref_path)
to, eo = load(ours_path)
end = min(tr[-1], to[-1])
wr, wo = (tr >= t0) & (tr <= end), (to >= t0) & (to <= end)
ok = True
print(f"window [{t0}, {end:.4g}] s, target H = {H} m")
print("gauge   H interFoam   H Froude     dH/H       rms(d eta)/H   max|d eta|/H")
for g in gauges:
    hr, nr = mean_height(tr[wr], er[wr, g])
    ho, no = mean_height(to[wo], eo[wo, g])
    diff = np.interp(tr[wr], to, eo[:, g]) - er[wr, g]
    rms = float(np.sqrt(np.mean(diff ** 2)))
    largest = float(np.max(np.abs(diff)))
    # At least two whole waves in the window for a mean height.
    bad = not (abs(ho - hr) <= tol_h * H and (rms if metric == "rms" else largest) <= tol_e * H and nr >= 2 and no >= 2)
    ok &= not bad
    print(f"{g:5d}   {hr:10.5f}   {ho:10.5f}   {(ho - hr) / H:+8.2%}   {rms / H:8.2%}       {largest / H:8.2%}{'   FAIL' if bad else ''}")
if plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(gauges), 1, figsize=(9, 1.6 * len(gauges) + 0.6), sharex=True, squeeze=False)
    for a, g in zip(axes[:, 0], gauges):
        a.plot(tr, er[:, g], "k", lw=0.8, label="interFoam v1912")
        a.plot(to, eo[:, g], "r--", lw=0.8, label="Froude")
        a.set_ylabel(f"eta{g} (m)")
        a.grid(True, alpha=0.3)
    axes[0, 0].legend(loc="upper left", fontsize=8)
    axes[-1, 0].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(plot, dpi=110)
print(f"tolerances: |dH| <= {tol_h:.0%} of H, {metric} of the elevation difference <= {tol_e:.0%} of H")
if not ok:
    sys.exit("FAIL")
print("PASS")
