#!/usr/bin/env python3
"""St and mean Cd of a cylinder force history against the literature at Re = 100: St = 0.165
(Williamson 1996: 0.164; Park, Kwon and Choi 1998: 0.165) and Cd = 1.33 to 1.35 (Park et al.
1998: 1.33; larger domains 1.35), each within `tolerance` (a fraction of the value, of the band's
ends for Cd). Exit 1 otherwise.

    check.py coefficient.dat <from time> <tolerance>
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc", "plot"))
import shedding  # noqa: E402

ST, CD_LO, CD_HI = 0.165, 1.33, 1.35


def main():
    path, t_from, tol = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    r = shedding.analyse(path, t_from)
    st_ok = abs(r["St"] - ST) <= tol * ST
    cd_ok = CD_LO * (1 - tol) <= r["Cd"] <= CD_HI * (1 + tol)
    print(f"{'PASS' if st_ok else 'FAIL'}: St = {r['St']:.4f} (literature {ST}, {100 * (r['St'] / ST - 1):+.1f}%, tolerance {100 * tol:g}%)")
    print(f"{'PASS' if cd_ok else 'FAIL'}: mean Cd = {r['Cd']:.4f} (literature {CD_LO} to {CD_HI}, tolerance {100 * tol:g}%); "
          f"Cl amplitude {r['Cl_amplitude']:.4f}; {r['periods']} periods from t = {r['t0']:.1f} to {r['t1']:.1f}")
    return 0 if st_ok and cd_ok else 1


if __name__ == "__main__":
    sys.exit(main())
