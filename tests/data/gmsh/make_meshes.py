"""Writes the gmsh test meshes of test_gmsh_mesh.cpp (MSH 2.2 and 4.1, ASCII), by hand, no gmsh:
mixed.msh{22,41}: three unit cubes along x, a hexahedron, two prisms (split on a diagonal plane
across x-y) and six pyramids (apex at the cube's centre); boundary quads and triangles in the
physical surfaces "inlet" (x = 0), "walls" (y = 0, y = 1, z = 0, z = 1); the faces at x = 3 are in
no group (defaultFaces); the volume physical "fluid" holds the hexahedron and the prisms.
tets.msh22: the unit cube as six tetrahedra (Kuhn), all boundary triangles in "box"."""
import itertools

nodes = {}


def node(x, y, z):
    return nodes.setdefault((x, y, z), len(nodes) + 1)


def cube(x0):
    """Node tags of the cube [x0, x0+1] x [0,1] x [0,1] in gmsh's hexahedron order."""
    return [node(x0 + dx, dy, dz) for dz in (0, 1) for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1))]


cells = []  # (gmsh type, physical, nodes)
h = cube(0)
cells.append((5, 10, h))
p = cube(1)
cells.append((6, 10, [p[0], p[1], p[2], p[4], p[5], p[6]]))
cells.append((6, 10, [p[0], p[2], p[3], p[4], p[6], p[7]]))
q = cube(2)
c = node(2.5, 0.5, 0.5)
# gmsh's pyramid: the base seen from the apex counter-clockwise (each cube face listed inward).
for f in ((0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0)):
    cells.append((7, 11, [q[k] for k in f] + [c]))

faces = []  # boundary elements (type, physical, nodes)
faces.append((3, 1, [h[0], h[3], h[7], h[4]]))  # x = 0: inlet
for x0, cb in ((0, h), (1, p), (2, q)):
    for f in ((0, 1, 5, 4), (3, 2, 6, 7), (0, 1, 2, 3), (4, 5, 6, 7)):  # y = 0, y = 1, z = 0, z = 1
        quad = [cb[k] for k in f]
        if x0 == 1 and f in ((0, 1, 2, 3), (4, 5, 6, 7)):  # the prisms' ends are triangles
            a, b, cc, d = quad
            faces.append((2, 2, [a, b, cc]))
            faces.append((2, 2, [a, cc, d]))
        else:
            faces.append((3, 2, quad))
names = [(2, 1, "inlet"), (2, 2, "walls"), (3, 10, "fluid"), (3, 11, "pyramids")]


def write22(path, nodes, elements, names):
    with open(path, "w") as out:
        out.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n%d\n" % len(names))
        for d, t, n in names:
            out.write(f'{d} {t} "{n}"\n')
        out.write("$EndPhysicalNames\n$Nodes\n%d\n" % len(nodes))
        for xyz, tag in sorted(nodes.items(), key=lambda kv: kv[1]):
            out.write("%d %g %g %g\n" % ((tag,) + xyz))
        out.write("$EndNodes\n$Elements\n%d\n" % len(elements))
        for i, (t, phys, ns) in enumerate(elements, 1):
            out.write(f"{i} {t} 2 {phys} {phys} " + " ".join(map(str, ns)) + "\n")
        out.write("$EndElements\n")


def write41(path, nodes, elements, names):
    # One entity per physical group (its tag = the group's), plus surface 99 for the unnamed faces.
    groups = sorted({(2 if t in (2, 3) else 3, phys) for t, phys, _ in elements})
    with open(path, "w") as out:
        out.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n%d\n" % len(names))
        for d, t, n in names:
            out.write(f'{d} {t} "{n}"\n')
        surfaces = [g for g in groups if g[0] == 2]
        volumes = [g for g in groups if g[0] == 3]
        out.write("$EndPhysicalNames\n$Entities\n0 0 %d %d\n" % (len(surfaces), len(volumes)))
        for d, t in surfaces + volumes:
            n_phys = 0 if t == 99 else 1
            out.write(f"{t} 0 0 0 3 1 1 {n_phys}" + (f" {t}" if n_phys else "") + " 0\n")
        out.write("$EndEntities\n$Nodes\n1 %d 1 %d\n3 %d 0 %d\n" % (len(nodes), len(nodes), volumes[0][1], len(nodes)))
        ordered = sorted(nodes.items(), key=lambda kv: kv[1])
        for xyz, tag in ordered:
            out.write(f"{tag}\n")
        for xyz, tag in ordered:
            out.write("%g %g %g\n" % xyz)
        blocks = {}
        for t, phys, ns in elements:
            blocks.setdefault((2 if t in (2, 3) else 3, phys, t), []).append(ns)
        out.write("$EndNodes\n$Elements\n%d %d 1 %d\n" % (len(blocks), len(elements), len(elements)))
        i = 1
        for (d, phys, t), lst in blocks.items():
            out.write(f"{d} {phys} {t} {len(lst)}\n")
            for ns in lst:
                out.write(f"{i} " + " ".join(map(str, ns)) + "\n")
                i += 1
        out.write("$EndElements\n")


unnamed = []
q_end = [q[1], q[2], q[6], q[5]]  # x = 3
elements = cells + faces + [(3, 99, q_end)]
write22("mixed.msh22", nodes, cells + faces, names)
write41("mixed.msh41", nodes, elements, names)

# The unit cube as six Kuhn tetrahedra (every one holds the diagonal (0 0 0)-(1 1 1)).
nodes = {}
corner = {k: node(*k) for k in itertools.product((0, 1), repeat=3)}
tets = []
for perm in itertools.permutations(range(3)):
    pts = [(0, 0, 0)]
    x = [0, 0, 0]
    for axis in perm:
        x[axis] = 1
        pts.append(tuple(x))
    # gmsh's tetrahedron has a positive volume: swap two nodes of the left-handed half.
    a, b, c3, d = (np_ := [tuple(map(float, p)) for p in pts])
    det = sum(((b[i] - a[i]) * ((c3[(i + 1) % 3] - a[(i + 1) % 3]) * (d[(i + 2) % 3] - a[(i + 2) % 3]) -
                                (c3[(i + 2) % 3] - a[(i + 2) % 3]) * (d[(i + 1) % 3] - a[(i + 1) % 3]))) for i in range(3))
    if det < 0:
        pts[2], pts[3] = pts[3], pts[2]
    tets.append((4, 1, [corner[p] for p in pts]))
tris = []
for t in tets:
    for f in itertools.combinations(t[2], 3):
        coords = [next(k for k, v in corner.items() if v == n) for n in f]
        for axis in range(3):
            if all(c[axis] == coords[0][axis] for c in coords):
                tris.append((2, 2, list(f)))
write22("tets.msh22", nodes, tets + tris, [(3, 1, "cube"), (2, 2, "box")])
