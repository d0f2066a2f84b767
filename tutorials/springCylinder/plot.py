#!/usr/bin/env python3
"""The springCylinder tutorial's free oscillation against the theory of a cylinder oscillating in a viscous
fluid (Stokes 1851; Stuart 1963 in closed form): per unit span the fluid force on a cylinder of radius a moving
with velocity U e^(-i w t) is
    F = -rho pi a^2 (-i w U) (1 + 4 K1(z) / (z K0(z))),   z = a sqrt(-i w / nu),
so the added-mass coefficient is Ca = Re(1 + 4 K1/(z K0)) (1 in potential flow) and the damping coefficient
c = rho pi a^2 w Im(...). The body (mass m, spring k) then swings with w^2 = k / (m + Ca m_a), m_a = rho pi a^2,
damping ratio zeta = c / (2 (m + Ca m_a) w). From postProcessing/rigidBodyMotion/<start>/cylinder.dat: the
period from the zero crossings of y - y_eq, Ca = (k (T / 2 pi)^2 - m) / m_a, and zeta from the decay of the
extremes. Writes displacement.png (the response against the theory's and the vacuum's).
    plot.py [case] [--png FILE]"""
import cmath
import math
import os
import re
import sys

# The case (constant/dynamicMeshDict, constant/transportProperties).
RHO, A, NU = 1000.0, 0.5, 1e-3
MASS, STIFFNESS = 3141.5927, 1550.0
Y_EQ = -0.05          # the spring's anchor: the equilibrium
AMPLITUDE = 0.05      # released at rest at y = 0


def bessel_k_ratio(z):
    """K1(z) / K0(z) for |z| >~ 8 from the asymptotic series of K_n (terms to 1/z^12: 1e-10 at |z| = 12)."""
    def series(n):
        s, term = 1.0 + 0j, 1.0 + 0j
        for k in range(1, 13):
            term *= (4 * n * n - (2 * k - 1) ** 2) / (k * 8 * z)
            s += term
        return s
    return series(1) / series(0)


def theory(omega):
    """(Ca, damping factor B) of the oscillating cylinder at frequency omega."""
    z = A * cmath.sqrt(-1j * omega / NU)
    r = 1 + 4 * bessel_k_ratio(z) / z
    return r.real, r.imag


def self_consistent():
    """Frequency, Ca, B and damping ratio where w^2 = k / (m + Ca(w) m_a)."""
    m_a = RHO * math.pi * A * A
    omega = math.sqrt(STIFFNESS / (MASS + m_a))
    for _ in range(50):
        ca, b = theory(omega)
        omega = math.sqrt(STIFFNESS / (MASS + ca * m_a))
    ca, b = theory(omega)
    zeta = m_a * b / (2 * (MASS + ca * m_a))
    return omega, ca, b, zeta


def history(case):
    base = os.path.join(case, "postProcessing", "rigidBodyMotion")
    t, y = [], []
    for start in sorted(os.listdir(base), key=float):
        for line in open(os.path.join(base, start, "cylinder.dat")):
            if line.startswith("#"):
                continue
            v = line.split()
            if t and float(v[0]) <= t[-1]:
                continue  # a restart's overlap
            t.append(float(v[0]))
            y.append(float(v[2]))
    return t, y


def measure(t, y):
    """Period (mean over the full periods between zero crossings of y - Y_EQ), Ca, and the damping ratio from
    the extremes after the first."""
    d = [v - Y_EQ for v in y]
    cross = []
    for i in range(1, len(d)):
        if (d[i - 1] > 0) != (d[i] > 0):
            f = d[i - 1] / (d[i - 1] - d[i])
            cross.append(t[i - 1] + f * (t[i] - t[i - 1]))
    periods = [cross[i + 2] - cross[i] for i in range(len(cross) - 2)]
    if not periods:
        return None  # shorter than a period
    period = sum(periods) / len(periods)
    m_a = RHO * math.pi * A * A
    ca = (STIFFNESS * (period / (2 * math.pi)) ** 2 - MASS) / m_a
    peaks = [abs(d[i]) for i in range(1, len(d) - 1) if abs(d[i]) >= abs(d[i - 1]) and abs(d[i]) > abs(d[i + 1])]
    decrement = math.log(peaks[1] / peaks[-1]) / ((len(peaks) - 2) / 2)  # per period, from the second extreme on
    zeta = decrement / math.sqrt(4 * math.pi ** 2 + decrement ** 2)
    return period, ca, zeta, len(periods)


def main():
    args = sys.argv[1:]
    png = "displacement.png"
    if "--png" in args:
        i = args.index("--png")
        png = args[i + 1]
        del args[i:i + 2]
    case = args[0] if args else "."
    t, y = history(case)
    omega, ca_th, b_th, zeta_th = self_consistent()
    measured = measure(t, y)
    if measured is None:
        print("the run (to t = %g s) is shorter than a period: nothing measured" % t[-1])
    else:
        report(measured, omega, ca_th, zeta_th)
    plot(t, y, omega, ca_th, zeta_th, png)


def report(measured, omega, ca_th, zeta_th):
    period, ca, zeta, n = measured
    print("period %.4f s over %d periods (theory %.4f s, in vacuum %.4f s)" % (period, n, 2 * math.pi / omega,
                                                                              2 * math.pi * math.sqrt(MASS / STIFFNESS)))
    print("added-mass coefficient Ca = %.4f (Stokes-Stuart %.4f: %+.2f %%; potential flow 1)" % (ca, ca_th, 100 * (ca / ca_th - 1)))
    print("damping ratio %.4f (Stokes-Stuart %.4f: %+.1f %%)" % (zeta, zeta_th, 100 * (zeta / zeta_th - 1)))


def plot(t, y, omega, ca_th, zeta_th, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    wd = omega * math.sqrt(1 - zeta_th ** 2)
    w0 = math.sqrt(STIFFNESS / MASS)
    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.plot(t, [v - Y_EQ for v in y], label="Froude flow + lib6dof")
    ax.plot(t, [AMPLITUDE * math.exp(-zeta_th * omega * s) * math.cos(wd * s) for s in t], "--",
            label="Stokes-Stuart: Ca %.3f, zeta %.4f" % (ca_th, zeta_th))
    ax.plot(t, [AMPLITUDE * math.cos(w0 * s) for s in t], ":", label="in vacuum")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("y - y_eq (m)")
    ax.set_title("Cylinder on a spring in still fluid (D = 1 m, m = 4 rho pi D^2/4, beta = %.0f)" % ((2 * A) ** 2 * omega / (2 * math.pi * NU)))
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote " + png)


if __name__ == "__main__":
    main()
