#!/usr/bin/env python3
"""Fully developed turbulent channel (tutorials/channel395): the converged state against the log law and
Dean's friction correlation.

    compare.py <case dir> [<profile.csv>]

From the latest time, as the tutorial's plot.py reads it: the friction velocity u_tau = sqrt(G h) from the
driving gradient G of the meanVelocityForce source (in the periodic channel the wall shear balances the
gradient exactly, u_tau^2 = G h) and u+ = U / u_tau of every lower-half cell at y+ = y u_tau / nu.
Checks (issue 5), 5 % each:
  - u+ against the log law u+ = ln(y+) / 0.41 + 5.2 for y+ in [30, 0.3 Re_tau], Re_tau = u_tau h / nu;
  - u_tau against Dean's correlation for the bulk Reynolds number Re_m = 2 h U_bulk / nu,
    C_f = 0.073 Re_m^(-1/4) = 2 (u_tau / U_bulk)^2 (R. B. Dean, "Reynolds number dependence of skin
    friction and other bulk flow variables in two-dimensional rectangular duct flow", J. Fluids Eng.
    100, 1978).
Writes the profile (y+, u+, log law) to <profile.csv> when given. Exit 1 when a check fails.
"""
import math
import os
import re
import sys

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tutorials", "channel395"))
import plot as channel  # noqa: E402  (the tutorial's reader: one definition of u+ and y+)

TOL = 0.05


def main():
    case = sys.argv[1]
    t = channel.latest_time(case)
    u_tau = math.sqrt(channel.driving_gradient(case, t) * channel.H)
    re_tau = u_tau * channel.H / channel.NU
    u = channel.streamwise_velocity(open(os.path.join(case, t, "U")).read())
    rows = [(yp, up, channel.log_law(yp)) for yp, up in channel.wall_profile(channel.cell_centre_heights(case), u, u_tau)]
    in_range = [r for r in rows if 30 <= r[0] <= 0.3 * re_tau]
    if not in_range:
        print("FAIL: no cell with y+ in [30, %.1f]" % (0.3 * re_tau))
        return 1
    worst = max(in_range, key=lambda r: abs(r[1] - r[2]) / r[2])
    d_law = abs(worst[1] - worst[2]) / worst[2]
    print("%s: log law, %d cells with y+ in [30, %.1f]: largest |u+ - law| / law = %.2f %% (u+ %.3f against %.3f at y+ = %.1f), "
          "tolerance %.0f %%" % ("PASS" if d_law <= TOL else "FAIL", len(in_range), 0.3 * re_tau, 100 * d_law, worst[1], worst[2], worst[0], 100 * TOL))
    # Dean's correlation at the bulk velocity the source kept.
    ubulk = float(re.search(r"Ubar\s*\(\s*([-0-9.eE+]+)", open(os.path.join(case, "constant", "fvOptions")).read()).group(1))
    re_m = 2 * channel.H * ubulk / channel.NU
    u_tau_dean = ubulk * math.sqrt(0.073 * re_m ** -0.25 / 2)
    d_dean = (u_tau - u_tau_dean) / u_tau_dean
    print("%s: u_tau = %.6g m/s (Re_tau = %.1f) against Dean's %.6g (Re_m = %.0f): %+.2f %%, tolerance %.0f %%"
          % ("PASS" if abs(d_dean) <= TOL else "FAIL", u_tau, re_tau, u_tau_dean, re_m, 100 * d_dean, 100 * TOL))
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as out:
            out.write("y_plus,u_plus,log_law\n")
            for yp, up, law in rows:
                out.write("%.6g,%.6g,%.6g\n" % (yp, up, law))
    return 0 if d_law <= TOL and abs(d_dean) <= TOL else 1


if __name__ == "__main__":
    sys.exit(main())
