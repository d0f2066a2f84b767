#!/usr/bin/env python3
"""Writes the cell values of U (x, y components) and k of a pitzDaily result, and the
reattachment length, as a gzipped text table (one row per cell, in the mesh's cell order):
    extract.py <case dir> <out.dat.gz>"""
import gzip
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tutorials", "pitzDaily"))
import plot  # noqa: E402  (the tutorial's reader and reattachment point)


def main():
    case, out = sys.argv[1], sys.argv[2]
    t = plot.latest_time(case)
    mesh = plot.Mesh(case)
    U = plot.read_vectors(os.path.join(case, t, "U"))
    k = plot.read_scalars(os.path.join(case, t, "k"))
    xr = plot.reattachment(mesh, U)
    with gzip.open(out, "wt") as f:
        f.write(f"# pitzDaily at iteration {t}; reattachment x = {xr!r} m\n# Ux Uy k\n")
        for u, kk in zip(U, k):
            f.write(f"{u[0]:.8g} {u[1]:.8g} {kk:.8g}\n")
    print(f"wrote {out}: {len(k)} cells, iteration {t}, reattachment {xr * 1000:.3f} mm")


if __name__ == "__main__":
    main()
