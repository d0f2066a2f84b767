#!/usr/bin/env python3
"""Writes a triangular-prism polyMesh of the channel tutorial's domain (0 < x < L, 0 < y < H, one
cell deep): every cell of an nx x ny grid split along its diagonal into two prisms (all diagonals the same way, or
alternating between neighbouring cells). The faces
between prisms of neighbouring cells are not orthogonal to the line joining the cell centres, so
the mesh exercises the non-orthogonal correction. Patches as the tutorial: inlet, outlet, walls,
frontAndBack (empty). Faces are numbered as OpenFOAM requires: internal faces in upper-triangular
order (by owner, then neighbour), then each patch's faces.

    prism_mesh.py <case dir> [nx ny [same|alternate]]
"""
import os
import sys

L, H, DZ = 2.0, 1.0, 0.1


def main():
    case = sys.argv[1]
    nx, ny = (int(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) > 3 else (10, 40)
    alternate = len(sys.argv) > 4 and sys.argv[4] == "alternate"
    npl = (nx + 1) * (ny + 1)

    def pid(i, j, k=0):
        return k * npl + j * (nx + 1) + i

    points = [(L * i / nx, H * j / ny, DZ * k) for k in (0, 1) for j in range(ny + 1) for i in range(nx + 1)]
    cells = []  # triangles as three 2-D point ids, counter-clockwise
    for j in range(ny):
        for i in range(nx):
            a, b, c, d = pid(i, j), pid(i + 1, j), pid(i + 1, j + 1), pid(i, j + 1)
            if not alternate or (i + j) % 2 == 0:
                cells += [(a, b, c), (a, c, d)]
            else:
                cells += [(a, b, d), (b, c, d)]
    centre = [tuple(sum(points[p][x] for p in t) / 3 for x in range(2)) for t in cells]
    edges = {}
    for c, t in enumerate(cells):
        for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            edges.setdefault(tuple(sorted(e)), []).append(c)

    def quad(edge, owner):
        a, b = edge
        f = [a, b, b + npl, a + npl]
        # normal (b - a) x z must point away from the owner's centre
        ax, ay = points[a][:2]
        bx, by = points[b][:2]
        nx_, ny_ = by - ay, -(bx - ax)
        mx, my = (ax + bx) / 2 - centre[owner][0], (ay + by) / 2 - centre[owner][1]
        return f if nx_ * mx + ny_ * my > 0 else f[::-1]

    internal, patches = [], {"inlet": [], "outlet": [], "walls": [], "frontAndBack": []}
    for edge, cs in edges.items():
        if len(cs) == 2:
            o, n = sorted(cs)
            internal.append((o, n, quad(edge, o)))
        else:
            (a, b), o = edge, cs[0]
            xa, ya = points[a][:2]
            xb, yb = points[b][:2]
            name = "inlet" if xa == xb == 0 else "outlet" if xa == xb == L else "walls"
            patches[name].append((o, quad(edge, o)))
    for c, t in enumerate(cells):
        patches["frontAndBack"].append((c, [t[2], t[1], t[0]]))            # z = 0, normal -z
        patches["frontAndBack"].append((c, [p + npl for p in t]))          # z = DZ, normal +z
    internal.sort(key=lambda x: (x[0], x[1]))
    faces, owner, neighbour = [], [], []
    for o, n, f in internal:
        faces.append(f)
        owner.append(o)
        neighbour.append(n)
    order = ["inlet", "outlet", "walls", "frontAndBack"]
    starts = {}
    for name in order:
        starts[name] = len(faces)
        for o, f in sorted(patches[name], key=lambda x: x[0]):
            faces.append(f)
            owner.append(o)

    d = os.path.join(case, "constant", "polyMesh")
    os.makedirs(d, exist_ok=True)

    def write(name, cls, body):
        with open(os.path.join(d, name), "w") as out:
            out.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n"
                      "    location \"constant/polyMesh\";\n    object %s;\n}\n\n%s\n" % (cls, name, body))

    write("points", "vectorField", "%d\n(\n%s\n)\n" % (len(points), "\n".join("(%.17g %.17g %.17g)" % p for p in points)))
    write("faces", "faceList", "%d\n(\n%s\n)\n" % (len(faces), "\n".join("%d(%s)" % (len(f), " ".join(map(str, f))) for f in faces)))
    write("owner", "labelList", "%d\n(\n%s\n)\n" % (len(owner), "\n".join(map(str, owner))))
    write("neighbour", "labelList", "%d\n(\n%s\n)\n" % (len(neighbour), "\n".join(map(str, neighbour))))
    types = {"inlet": "patch", "outlet": "patch", "walls": "wall", "frontAndBack": "empty"}
    entries = "".join("    %s\n    {\n        type %s;\n        nFaces %d;\n        startFace %d;\n    }\n"
                      % (n, types[n], len(patches[n]), starts[n]) for n in order)
    write("boundary", "polyBoundaryMesh", "%d\n(\n%s)\n" % (len(order), entries))
    print("wrote %s: %d prisms, %d faces" % (d, len(cells), len(faces)))


if __name__ == "__main__":
    main()
