#!/usr/bin/env python3
"""Compares a Froude pitzDaily result with OpenFOAM v1912's (reference/simpleFoam.dat.gz, same
mesh, same cell order): the largest cell difference of U and of k, and the reattachment length.
Pass: max |U - U_ref| <= tol * U_inlet, max |k - k_ref| <= tol * max(k_ref), and the reattachment
length within tol of the reference's.
    compare.py <case dir> <reference.dat.gz> <tol> [plot.png]"""
import gzip
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tutorials", "pitzDaily"))
import plot  # noqa: E402

U_INLET = 10.0  # 0/U, inlet


def read_reference(path):
    with gzip.open(path, "rt") as f:
        head = f.readline()
        xr = float(re.search(r"reattachment x = (\S+) m", head).group(1))
        rows = [tuple(map(float, line.split())) for line in f if not line.startswith("#")]
    return xr, rows


def main():
    case, ref_path, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    png = sys.argv[4] if len(sys.argv) > 4 else None
    xr_ref, ref = read_reference(ref_path)
    t = plot.latest_time(case)
    mesh = plot.Mesh(case)
    U = plot.read_vectors(os.path.join(case, t, "U"))
    k = plot.read_scalars(os.path.join(case, t, "k"))
    if len(U) != len(ref):
        sys.exit(f"FAIL: {len(U)} cells, the reference has {len(ref)}")
    dU = max(((u[0] - r[0]) ** 2 + (u[1] - r[1]) ** 2) ** 0.5 for u, r in zip(U, ref))
    k_max = max(r[2] for r in ref)
    dk = max(abs(kk - r[2]) for kk, r in zip(k, ref))
    xr = plot.reattachment(mesh, U)
    print(f"iteration {t}: max |U - U_OpenFOAM| = {dU:.4g} m/s = {100 * dU / U_INLET:.3f} % of U_inlet")
    print(f"max |k - k_OpenFOAM| = {dk:.4g} m2/s2 = {100 * dk / k_max:.3f} % of max k ({k_max:.4g})")
    print(f"reattachment x = {xr * 1000:.3f} mm (x/h {xr / plot.STEP:.3f}); OpenFOAM {xr_ref * 1000:.3f} mm: "
          f"{100 * (xr - xr_ref) / xr_ref:+.3f} %")
    if png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        C = mesh.cell_centres()
        fig, axes = plt.subplots(1, 5, figsize=(13, 4), sharey=True)
        for ax, xh in zip(axes, [1, 3, 5, 7, 9]):
            xs = xh * plot.STEP
            dx = min(abs(c[0] - xs) for c in C)
            col = sorted((c[1], i) for i, c in enumerate(C) if abs(abs(c[0] - xs) - dx) < 1e-6)
            ys = [1000 * y for y, _ in col]
            ax.plot([ref[i][0] for _, i in col], ys, "k-", lw=2, label="OpenFOAM v1912 simpleFoam")
            ax.plot([U[i][0] for _, i in col], ys, "r--", lw=1.5, label="Froude flow")
            ax.set_title(f"x = {xh} h")
            ax.set_xlabel("Ux (m/s)")
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("y (mm)")
        axes[0].legend(fontsize=8, loc="upper left")
        fig.suptitle(f"pitzDaily (kEpsilon, SIMPLE): reattachment Froude {xr / plot.STEP:.3f} h, OpenFOAM {xr_ref / plot.STEP:.3f} h")
        fig.tight_layout()
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    ok = dU <= tol * U_INLET and dk <= tol * k_max and abs(xr - xr_ref) <= tol * xr_ref
    print("PASS" if ok else f"FAIL: a difference above {100 * tol:g} %")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
