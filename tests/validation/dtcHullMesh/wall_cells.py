#!/usr/bin/env python3
"""How the cells at a patch sit on it: for each face of the patch, the angle between its normal and
the line from its cell's centre (the mean of the cell's face centres) to the face centre, the
non-orthogonality a prism layer on that face inherits. Prints the mean and the counts above 40, 50,
60 and 70 degrees. A diagnostic for the snapped DTCHull mesh (docs/VALIDATION.md).

    wall_cells.py <polyMesh dir> [patch]"""
import sys, re, numpy as np
sys.path.insert(0, "/work/main/etc/plot")
import hull_mesh as hm
d = sys.argv[1]
P = hm.read_points(d + "/points")
t, h, binary = hm.foam_body(d + "/faces")
count = re.compile(rb"\n(\d+)\s*\n?\(")
if binary:
    m = count.search(t, h); n, s = int(m.group(1)), m.end()
    offs = np.frombuffer(t[s:s + 4 * n], dtype="<i4").astype(np.int64)
    m = count.search(t, s + 4 * n); k, s = int(m.group(1)), m.end()
    lab = np.frombuffer(t[s:s + 4 * k], dtype="<i4")
else:
    F = hm.read_faces(d + "/faces")
    offs = np.concatenate([[0], np.cumsum([len(f) for f in F])]).astype(np.int64)
    lab = np.concatenate(F)
def labels(path):
    t, h, b = hm.foam_body(path); m = count.search(t, h); n, s = int(m.group(1)), m.end()
    return np.frombuffer(t[s:s + 4 * n], dtype="<i4") if b else np.array(t[s:].split(b")")[0].split()[:n], dtype=int)
own = labels(d + "/owner"); nei = labels(d + "/neighbour")
nf = len(offs) - 1
sizes = np.diff(offs)
fc = np.add.reduceat(P[lab], offs[:-1]) / sizes[:, None]
ncell = own.max() + 1
cc = np.zeros((ncell, 3)); cnt = np.zeros(ncell)
np.add.at(cc, own, fc); np.add.at(cnt, own, 1)
np.add.at(cc, nei, fc[:len(nei)]); np.add.at(cnt, nei, 1)
cc /= cnt[:, None]
start, size = hm.read_patch(d + "/boundary", sys.argv[2] if len(sys.argv) > 2 else "hull")
fs = np.arange(start, start + size)
# face normal via first triangle fan about the centre
normals = np.zeros((size, 3))
for i, f in enumerate(fs):
    pts = P[lab[offs[f]:offs[f + 1]]]
    c = pts.mean(axis=0)
    a = np.zeros(3)
    for j in range(len(pts)):
        a += np.cross(pts[j] - c, pts[(j + 1) % len(pts)] - c)
    normals[i] = a / np.linalg.norm(a)
v = fc[fs] - cc[own[fs]]
cosang = np.einsum("ij,ij->i", v, normals) / np.linalg.norm(v, axis=1)
ang = np.degrees(np.arccos(np.clip(cosang, -1, 1)))
print(d, "faces", size, "angle of the cell centre off the normal: mean %.1f" % ang.mean(), " >40: %d  >50: %d  >60: %d  >70: %d" % ((ang > 40).sum(), (ang > 50).sum(), (ang > 60).sum(), (ang > 70).sum()))
