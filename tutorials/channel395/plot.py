#!/usr/bin/env python3
"""Mean velocity profile of the channel395 tutorial in wall units at the last written time: u+ = U / u_tau
against y+ = y u_tau / nu over the lower half, with u_tau = sqrt(G h) from the driving gradient G of the
meanVelocityForce source (uniform/momentumSourceProperties; in the periodic channel the wall shear balances
it exactly), against the viscous sublayer u+ = y+ and the log law u+ = ln(y+) / 0.41 + 5.2.
With --reference DIR (a directory holding U.gz of another run on the same mesh, e.g. OpenFOAM's in
tests/validation/turbulentChannel/reference) its profile is drawn too. Writes uplus.png.
    plot.py [case] [--reference DIR] [--png FILE]"""
import gzip
import math
import os
import re
import sys

H = 1.0      # half-height (system/blockMeshDict)
NU = 2e-5    # constant/transportProperties
KAPPA, B = 0.41, 5.2


def _list_body(text):
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*\(", text)
    return text[m.end():text.rindex(")")]


def cell_centre_heights(case):
    """y of every cell centre (the mean of its points: exact for the mesh's hexahedra)."""
    mesh = os.path.join(case, "constant", "polyMesh")
    read = lambda name: _list_body(open(os.path.join(mesh, name)).read())
    pts = [tuple(map(float, p.split())) for p in re.findall(r"\(([^()]*)\)", read("points"))]
    faces = [list(map(int, f.split())) for f in re.findall(r"\d+\(([^()]*)\)", read("faces"))]
    owner = list(map(int, read("owner").split()))
    neighbour = list(map(int, read("neighbour").split()))
    cells = [set() for _ in range(max(owner) + 1)]
    for f, c in list(enumerate(owner)) + list(enumerate(neighbour)):
        cells[c].update(faces[f])
    return [sum(pts[p][1] for p in ps) / len(ps) for ps in cells]


def latest_time(case):
    return max((d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and float(d) > 0), key=float)


def streamwise_velocity(text):
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    return [float(v.split()[0]) for v in re.findall(r"\(([^()]*)\)", m.group(2) + ")")]


def driving_gradient(case, time):
    text = open(os.path.join(case, time, "uniform", "momentumSourceProperties")).read()
    return float(re.search(r"gradient\s+([-0-9.eE+]+)\s*;", text).group(1))


def wall_profile(y, u, u_tau):
    """(y+, u+) of the lower half's cells, one per height, from the wall out."""
    rows = {round(yc, 12): uc for yc, uc in zip(y, u) if yc < H}
    return [(yc * u_tau / NU, uc / u_tau) for yc, uc in sorted(rows.items())]


def log_law(y_plus):
    return math.log(y_plus) / KAPPA + B


def main():
    args = sys.argv[1:]
    png, reference = "uplus.png", None
    if "--png" in args:
        i = args.index("--png")
        png = args[i + 1]
        del args[i:i + 2]
    if "--reference" in args:
        i = args.index("--reference")
        reference = args[i + 1]
        del args[i:i + 2]
    case = args[0] if args else "."
    t = latest_time(case)
    u_tau = math.sqrt(driving_gradient(case, t) * H)
    y = cell_centre_heights(case)
    ours = wall_profile(y, streamwise_velocity(open(os.path.join(case, t, "U")).read()), u_tau)
    print("time %s: u_tau = %.6g m/s, Re_tau = %.1f, centreline u+ = %.2f" % (t, u_tau, u_tau * H / NU, ours[-1][1]))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    yp = [10 ** (k / 20) for k in range(-20, 61)]
    ax.semilogx([v for v in yp if v <= 12], [v for v in yp if v <= 12], "k:", label="u+ = y+")
    ax.semilogx([v for v in yp if v >= 5], [log_law(v) for v in yp if v >= 5], "k--", label="log law, ln(y+)/0.41 + 5.2")
    ax.semilogx([r[0] for r in ours], [r[1] for r in ours], "o-", ms=3, label="Froude flow, kOmegaSST")
    if reference:
        theirs = wall_profile(y, streamwise_velocity(gzip.open(os.path.join(reference, "U.gz"), "rt").read()), u_tau)
        ax.semilogx([r[0] for r in theirs], [r[1] for r in theirs], "x", ms=4, label="OpenFOAM v1912 simpleFoam")
    re_tau = u_tau * H / NU
    ax.axvspan(30, 0.3 * re_tau, color="0.9", label="check range, y+ in [30, 0.3 Re_tau]")
    ax.set_xlabel("y+")
    ax.set_ylabel("u+")
    ax.set_xlim(0.1, 1000)
    ax.set_title("Turbulent channel, Re_tau = %.0f (bulk 0.1335 m/s), 2-D RANS" % re_tau)
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote " + png)


if __name__ == "__main__":
    main()
