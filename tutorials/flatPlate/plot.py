#!/usr/bin/env python3
"""Local skin friction of the flat-plate tutorial at the last written time against the turbulent
flat-plate correlations: cf = 2 tau_w / U^2 from the wallShearStress field on the plate, against
Re_x = U x / nu. The check is against the local form of Schoenherr's line: Schoenherr's mean
friction 0.242 / sqrt(CF) = log10(Re CF) differentiated (cf = d(Re CF)/dRe), which gives
    cf = CF / (1 + 2 sqrt(CF) / 0.558),  CF the Schoenherr value at Re = Re_x
(within 0.5 % of Wieghardt's cf = 0.288 (log10 Re_x)^-2.45, the curve OpenFOAM's own
turbulentFlatPlate verification uses). Also drawn and printed: White's cf = 0.455 / ln^2(0.06 Re_x),
5.5 % above them at Re_x = 1e6 and 4.6 % at 1e7 (../shared/reference/friction_lines.md).
Writes cf.png, prints the largest deviation for Re_x in [1e6, 1e7], and with --check TOL fails
when it exceeds TOL.
    plot.py [case] [--check TOL] [--png FILE]"""
import math
import os
import re
import sys

U_INF = 5.0  # 0/U, inlet (m/s)
NU = 1e-6  # constant/transportProperties (m^2/s)


def white(re_x):
    return 0.455 / math.log(0.06 * re_x) ** 2


def schoenherr_mean(re):
    """Schoenherr's CF: 0.242 / sqrt(CF) = log10(Re CF), by fixed-point iteration."""
    cf = 0.003
    for _ in range(200):
        cf = (0.242 / math.log10(re * cf)) ** 2
    return cf


def schoenherr_local(re_x):
    cf = schoenherr_mean(re_x)
    return cf / (1 + 2 * math.sqrt(cf) / 0.558)


def wieghardt(re_x):
    return 0.288 * math.log10(re_x) ** -2.45


def seventh_power(re_x):
    return 0.0592 * re_x ** -0.2


def _body(path):
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def patch_range(case, name):
    body = _body(os.path.join(case, "constant", "polyMesh", "boundary"))
    m = re.search(name + r"\s*\{([^}]*)\}", body)
    d = dict(re.findall(r"(\w+)\s+([^;]+);", m.group(1)))
    return int(d["startFace"]), int(d["nFaces"])


def face_x(case, start, n):
    """x of the centres of faces start .. start + n - 1 (mean of their points)."""
    pm = os.path.join(case, "constant", "polyMesh")
    pts_body = _body(os.path.join(pm, "points"))
    pts = [tuple(map(float, m.split())) for m in re.findall(r"\(([-+0-9.eE\s]+)\)", pts_body[pts_body.index("(") + 1:])]
    faces_body = _body(os.path.join(pm, "faces"))
    faces_body = faces_body[faces_body.index("(") + 1:]
    faces = [list(map(int, m.group(2).split())) for m in re.finditer(r"(\d+)\(([\d\s]+)\)", faces_body)]
    return [sum(pts[p][0] for p in faces[f]) / len(faces[f]) for f in range(start, start + n)]


def wall_shear(case, time, patch):
    text = open(os.path.join(case, time, "wallShearStress")).read()
    m = re.search(patch + r"\s*\{[^}]*?value\s+nonuniform\s+List<vector>\s*\d+\s*\((.*?)\)\s*;", text, re.S)
    return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", m.group(1))]


def latest_time(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0"
             and os.path.isfile(os.path.join(case, d, "wallShearStress"))]
    return max(times, key=float)


def main():
    args = sys.argv[1:]
    tol = png = None
    if "--check" in args:
        i = args.index("--check")
        tol = float(args[i + 1])
        del args[i:i + 2]
    if "--png" in args:
        i = args.index("--png")
        png = args[i + 1]
        del args[i:i + 2]
    case = args[0] if args else "."
    t = latest_time(case)
    start, n = patch_range(case, "plate")
    xs = face_x(case, start, n)
    tau = wall_shear(case, t, "plate")
    rows = sorted((x * U_INF / NU, 2 * abs(tw[0]) / U_INF ** 2) for x, tw in zip(xs, tau))
    inside = [(r, cf) for r, cf in rows if 1e6 <= r <= 1e7]
    worst = max(inside, key=lambda rc: abs(rc[1] / schoenherr_local(rc[0]) - 1))
    dev = worst[1] / schoenherr_local(worst[0]) - 1
    white_dev = max(abs(cf / white(r) - 1) for r, cf in inside)
    print(f"time {t}: cf within {100 * abs(dev):.2f} % of Schoenherr's local line for Re_x in [1e6, 1e7] "
          f"(largest at Re_x = {worst[0]:.3g}: cf = {worst[1]:.5g}, Schoenherr {schoenherr_local(worst[0]):.5g}); "
          f"within {100 * white_dev:.2f} % of White's")
    for r in (1e6, 2e6, 5e6, 1e7):
        cf = min(rows, key=lambda rc: abs(math.log(rc[0] / r)))
        print(f"    Re_x = {cf[0]:.3g}: cf = {cf[1]:.5g}  Schoenherr {schoenherr_local(cf[0]):.5g} "
              f"({100 * (cf[1] / schoenherr_local(cf[0]) - 1):+.2f} %)  White {white(cf[0]):.5g} "
              f"({100 * (cf[1] / white(cf[0]) - 1):+.2f} %)  Wieghardt {wieghardt(cf[0]):.5g}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.semilogx([r for r, _ in rows], [1000 * cf for _, cf in rows], "r-", lw=1.8, label="Froude flow")
        rr = [10 ** (4 + 0.02 * i) for i in range(176)]
        ax.semilogx(rr, [1000 * schoenherr_local(r) for r in rr], "k-", lw=1.2, label="Schoenherr (local form)")
        ax.semilogx(rr, [1000 * white(r) for r in rr], "k--", lw=1.2, label="White: 0.455 / ln$^2$(0.06 Re$_x$)")
        ax.semilogx(rr, [1000 * seventh_power(r) for r in rr], "k:", lw=1.2, label="Prandtl 1/7 power: 0.0592 Re$_x^{-0.2}$")
        ax.semilogx(rr, [1000 * 0.664 / math.sqrt(r) for r in rr], color="0.5", lw=1, label="Blasius (laminar)")
        ax.axvspan(1e6, 1e7, color="0.9", zorder=0, label="checked range")
        ax.set_xlim(1e4, 1e7)
        ax.set_ylim(0, 8)
        ax.set_xlabel("Re$_x$ = U x / nu")
        ax.set_ylabel("c$_f$ x 1000")
        ax.set_title(f"Flat plate, Re$_L$ = 1e7, kOmegaSST: local skin friction (iteration {t})")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        fig.tight_layout()
        out = png or os.path.join(case, "cf.png")
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")
    except ImportError:
        print("matplotlib missing: no plot")
    if tol is not None:
        if abs(dev) > tol:
            sys.exit(f"FAIL: {100 * abs(dev):.2f} % > {100 * tol:g} %")
        print("PASS")


if __name__ == "__main__":
    main()
