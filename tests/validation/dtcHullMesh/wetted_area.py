"""Wetted area of a hull: the area of a polyMesh patch below a waterline z = zwl, against the area of
the STL surface below it (each face or triangle clipped by the plane); with ymax, both are clipped
at y = ymax too (a half-hull mesh against the whole hull's surface).
    wetted_area.py <polyMesh dir> <patch> <surface.stl[.gz]> <zwl> [ymax] [--max-percent P]
With --max-percent, the exit status is 1 when the difference exceeds P %."""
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


def clipped_area(tri, zwl):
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


args = sys.argv[1:]
limit = None
if "--max-percent" in args:
    i = args.index("--max-percent")
    limit = float(args[i + 1])
    del args[i:i + 2]
mesh_dir, patch, stl, zwl = args[0], args[1], args[2], float(args[3])
ymax = float(args[4]) if len(args) > 4 else None
P = read_points(f"{mesh_dir}/points")
F = read_faces(f"{mesh_dir}/faces")
start, size = read_patch(f"{mesh_dir}/boundary", patch)
mesh_area = 0.0
for f in F[start:start + size]:
    pts = P[f]
    c = pts.mean(axis=0)
    for i in range(len(pts)):
        mesh_area += clipped_area(np.array([c, pts[i], pts[(i + 1) % len(pts)]]), zwl)
surface_area = sum(clipped_area(t, zwl) for t in stl_triangles(stl))
difference = 100 * (mesh_area / surface_area - 1)
print(f"wetted area below z = {zwl}: patch {patch} {mesh_area:.6f} m^2, surface {surface_area:.6f} m^2, difference {difference:+.3f} %")
if limit is not None:
    if abs(difference) > limit:
        sys.exit(f"FAIL: the wetted area differs by more than {limit} %")
    print(f"PASS: within {limit} %")
