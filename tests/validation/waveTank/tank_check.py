"""Checks a wave tank's gauges (Froude's height.dat) against the theory of the inlet's StokesI wave over a time
window: per gauge the zero up-crossing mean height against H, and the phase of the first harmonic (a least-squares
fit of a + b cos(wt) + c sin(wt)) against the theory's, eta = H/2 cos(k x - w t + psi); and the reflection
coefficient log.waveGauges reports.
    tank_check.py <height.dat> <log.waveGauges> <H> <T> <depth> <psi> <from> <gauges "0 1 2"> <height tol> <phase tol>
                  <reflection tol>
Tolerances are fractions (of H, of a period, of 1); "none" reports without checking. Exits non-zero when one is exceeded."""
import math
import re
import sys

import numpy as np

path, log, H, T, h, psi, t0, gauges, tol_h, tol_p, tol_r = sys.argv[1:12]
# "none" reports a quantity without checking it.
check_h, check_p = tol_h != "none", tol_p != "none"
tol_h, tol_p = (float(x) if x != "none" else math.inf for x in (tol_h, tol_p))
H, T, h, psi, t0, tol_r = map(float, (H, T, h, psi, t0, tol_r))
gauges = [int(g) for g in gauges.split()]
xs = [float(l.split("(")[1].split()[0]) for l in open(path) if l.startswith("# Location")]
d = np.loadtxt(path, comments="#", ndmin=2)
t, eta = d[:, 0], d[:, 2::2]
w = t >= t0
omega, g = 2 * math.pi / T, 9.81
k = omega * omega / g
for _ in range(50):  # Newton on omega^2 = g k tanh(k h)
    f = g * k * math.tanh(k * h) - omega * omega
    k -= f / (g * math.tanh(k * h) + g * k * h / math.cosh(k * h) ** 2)
ok = True
print(f"window [{t0}, {t[-1]:.4g}] s; H = {H} m, T = {T} s, L = {2 * math.pi / k:.5f} m")
print("gauge   x (m)     mean H      dH/H      phase error (periods)")
for i in gauges:
    s = eta[w, i]
    up = np.where((s[:-1] - s.mean() < 0) & (s[1:] - s.mean() >= 0))[0]
    heights = [s[a:b + 1].max() - s[a:b + 1].min() for a, b in zip(up[:-1], up[1:])]
    Hm = float(np.mean(heights))
    A = np.column_stack([np.ones(w.sum()), np.cos(omega * t[w]), np.sin(omega * t[w])])
    _, c, sn = np.linalg.lstsq(A, s, rcond=None)[0]
    measured = math.atan2(sn, c)                       # eta ~ cos(w t - measured)
    theory = k * xs[i] + psi                           # eta = cos(w t - (k x + psi))
    err = (measured - theory + math.pi) % (2 * math.pi) - math.pi
    bad = abs(Hm - H) > tol_h * H or abs(err) / (2 * math.pi) > tol_p
    ok &= not bad
    print(f"{i:5d}   {xs[i]:7.3f}   {Hm:.5f}   {(Hm - H) / H:+7.2%}   {err / (2 * math.pi):+.4f}{'   FAIL' if bad else ''}")
m = re.search(r"reflection coefficient (\S+)", open(log).read())
r = float(m.group(1)) if m else float("nan")
print(f"reflection coefficient {r:.4f} (tolerance {tol_r})")
ok &= r <= tol_r
print("tolerances: " + (f"|dH| <= {tol_h:.0%} of H" if check_h else "height not checked") + ", " +
      (f"|phase error| <= {tol_p:.0%} of a period" if check_p else "phase not checked"))
if not ok:
    sys.exit("FAIL")
print("PASS")
