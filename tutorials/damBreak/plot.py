#!/usr/bin/env python3
"""Plots of the damBreak tutorial from its time directories: the surge front on the floor and the
water height on the left wall against time (front.png), and the water at four times (alpha.png).
Reads the ASCII mesh in constant/polyMesh and each time's alpha.water. The front is the largest x
of the floor cells (the bottom row) with alpha >= 0.5, the height the top of the water touching the
left wall (the first column of cells, from the floor up while alpha >= 0.5)."""
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def foam_list(path):
    """The entries of an ASCII OpenFOAM list file (points, faces, owner, neighbour)."""
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", re.sub(r"//[^\n]*", "", text), flags=re.S)
    body = text[text.index("}", text.index("FoamFile")) + 1 :]
    start = body.index("(")
    inner = body[start + 1 : body.rindex(")")]
    return inner


def cell_centres():
    pts = [tuple(map(float, p.split())) for p in re.findall(r"\(([^()]*)\)", foam_list("constant/polyMesh/points"))]
    faces = [list(map(int, f.split())) for f in re.findall(r"\d+\(([^()]*)\)", foam_list("constant/polyMesh/faces"))]
    owner = list(map(int, foam_list("constant/polyMesh/owner").split()))
    neighbour = list(map(int, foam_list("constant/polyMesh/neighbour").split()))
    n = max(owner) + 1
    acc = [[0.0, 0.0, 0] for _ in range(n)]
    for f, face in enumerate(faces):
        for c in [owner[f]] + ([neighbour[f]] if f < len(neighbour) else []):
            for p in face:
                acc[c][0] += pts[p][0]
                acc[c][1] += pts[p][1]
                acc[c][2] += 1
    return [(x / k, y / k) for x, y, k in acc]


def alpha(time):
    text = open(os.path.join(time, "alpha.water")).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\((.*?)\)\s*;", text, re.S)
    if m:
        return [float(v) for v in m.group(1).split()]
    return None


def main():
    centres = cell_centres()
    times = sorted((d for d in os.listdir(".") if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isdir(d)), key=float)
    ys = sorted({round(y, 9) for _, y in centres})
    xs = sorted({round(x, 9) for x, _ in centres})
    floor = [i for i, (x, y) in enumerate(centres) if round(y, 9) == ys[0]]
    wall = sorted((i for i, (x, y) in enumerate(centres) if round(x, 9) == xs[0]), key=lambda i: centres[i][1])
    curve = []
    fields = {}
    for t in times:
        a = alpha(t)
        if a is None:
            continue
        fields[t] = a
        front = max((centres[i][0] for i in floor if a[i] >= 0.5), default=0.0)
        height = 0.0
        for i in wall:
            if a[i] < 0.5:
                break
            height = centres[i][1]
        curve.append((float(t), front, height))
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot([c[0] for c in curve], [c[1] for c in curve], "o-", label="front on the floor")
    ax.plot([c[0] for c in curve], [c[2] for c in curve], "s-", label="height on the left wall")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("m")
    ax.legend()
    fig.tight_layout()
    fig.savefig("front.png", dpi=120)
    shown = [t for t in fields if float(t) > 0][:: max(1, len(fields) // 4)][:4]
    fig, axes = plt.subplots(1, len(shown), figsize=(3 * len(shown), 3), squeeze=False)
    x, y = [c[0] for c in centres], [c[1] for c in centres]
    for axis, t in zip(axes[0], shown):
        axis.tricontourf(x, y, fields[t], levels=[0, 0.5, 1.0001], colors=["#e8f0ff", "#1f5fbf"])
        axis.add_patch(plt.Rectangle((0.292, 0), 0.024, 0.048, color="0.3"))
        axis.set_aspect("equal")
        axis.set_title(f"t = {t} s")
        axis.set_xticks([])
        axis.set_yticks([])
    fig.tight_layout()
    fig.savefig("alpha.png", dpi=120)
    print("wrote front.png and alpha.png")


if __name__ == "__main__":
    main()
