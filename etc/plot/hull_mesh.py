#!/usr/bin/env python3
"""A hull's surface mesh for the meshing tutorials and tests: polyMesh files (ASCII or binary:
points, faces or faceCompactList, boundary), STL surfaces (ASCII or binary, maybe gzipped), the
wetted area of a patch or a surface below a waterline (faces clipped by the plane z = zwl, and at
y = ymax for a half hull), and a picture of a patch's faces seen from the side and from below.

    import hull_mesh as hm
    P, F = hm.read_points(d + "/points"), hm.read_faces(d + "/faces")
    start, size = hm.read_patch(d + "/boundary", "hull")
    hm.patch_area(P, F[start:start + size], zwl=0, ymax=0); hm.surface_area(hm.stl_triangles(f), 0, 0)
    hm.plot_patch(P, F[start:start + size], "hull.png", title=...)
"""
import gzip
import re
import struct
import sys

import numpy as np


def foam_body(path):
    t = open(path, "rb").read()
    head_end = t.index(b"}", t.index(b"FoamFile"))
    return t, head_end, re.search(rb"format\s+binary", t[:head_end]) is not None


def read_points(path):
    t, h, binary = foam_body(path)
    m = re.compile(rb"\n(\d+)\s*\n?\(").search(t, h)
    n, s = int(m.group(1)), m.end()
    if binary:
        return np.frombuffer(t[s:s + 24 * n], dtype="<f8").reshape(n, 3)
    return np.array(re.findall(rb"\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\)", t[s:]), dtype=float).reshape(n, 3)


def read_faces(path):
    t, h, binary = foam_body(path)
    count = re.compile(rb"\n(\d+)\s*\n?\(")
    if binary:  # faceCompactList: offsets, then labels
        m = count.search(t, h)
        n, s = int(m.group(1)), m.end()
        offsets = np.frombuffer(t[s:s + 4 * n], dtype="<i4")
        m = count.search(t, s + 4 * n)
        k, s = int(m.group(1)), m.end()
        labels = np.frombuffer(t[s:s + 4 * k], dtype="<i4")
        return [labels[offsets[i]:offsets[i + 1]] for i in range(n - 1)]
    m = count.search(t, h)
    return [np.array(x.split(), dtype=int) for x in re.findall(rb"\d+\(([\d ]+)\)", t[m.end():])]


def read_patch(path, name):
    text = open(path).read()
    m = re.search(name + r"\s*\{[^}]*?nFaces\s+(\d+);[^}]*?startFace\s+(\d+);", text)
    if not m:
        sys.exit(f"{path}: no patch {name}")
    return int(m.group(2)), int(m.group(1))


def clip(poly, axis, limit):
    """The part of polygon poly (a list of points) with x[axis] <= limit."""
    out = []
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        if a[axis] <= limit:
            out.append(a)
        if (a[axis] - limit) * (b[axis] - limit) < 0:
            out.append(a + (limit - a[axis]) / (b[axis] - a[axis]) * (b - a))
    return out


def clipped_area(tri, zwl, ymax=None):
    """Area of the part of triangle tri (3 x 3) below z = zwl (and at y <= ymax)."""
    poly = clip(list(tri), 2, zwl)
    if ymax is not None and len(poly) >= 3:
        poly = clip(poly, 1, ymax)
    if len(poly) < 3:
        return 0.0
    area = np.zeros(3)
    for i in range(1, len(poly) - 1):
        area += np.cross(poly[i] - poly[0], poly[i + 1] - poly[0])
    return 0.5 * np.linalg.norm(area)


def stl_triangles(path):
    data = gzip.open(path).read() if path.endswith(".gz") else open(path, "rb").read()
    n = struct.unpack("<I", data[80:84])[0]
    if len(data) == 84 + 50 * n:
        rec = np.frombuffer(data[84:], dtype=np.dtype([("n", "<3f4"), ("v", "<9f4"), ("a", "<u2")]), count=n)
        return rec["v"].reshape(n, 3, 3).astype(float)
    v = np.array(re.findall(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)", data), dtype=float)
    return v.reshape(-1, 3, 3)


def patch_area(P, faces, zwl, ymax=None):
    """Area of the faces (point-label arrays into P) below z = zwl (and at y <= ymax)."""
    area = 0.0
    for f in faces:
        pts = P[f]
        c = pts.mean(axis=0)
        for i in range(len(pts)):
            area += clipped_area(np.array([c, pts[i], pts[(i + 1) % len(pts)]]), zwl, ymax)
    return area


def surface_area(triangles, zwl, ymax=None):
    return sum(clipped_area(t, zwl, ymax) for t in triangles)


def plot_patch(P, faces, png, title="", zwl=None):
    """The faces' edges seen from the side (x-z) and from below (x-y)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection

    fig, axes = plt.subplots(2, 1, figsize=(12, 4.6))
    for ax, (i, j, name) in zip(axes, [(0, 2, "z (m)"), (0, 1, "y (m)")]):
        polys = [P[f][:, [i, j]] for f in faces]
        ax.add_collection(PolyCollection(polys, facecolors="#d9e6f2", edgecolors="#1f4e79", linewidths=0.15))
        if zwl is not None and j == 2:
            ax.axhline(zwl, color="#c0392b", lw=0.8, label="design waterline")
            ax.legend(loc="upper left", fontsize=8)
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel(name)
    axes[0].set_title(title)
    fig.tight_layout()
    fig.savefig(png, dpi=150)
