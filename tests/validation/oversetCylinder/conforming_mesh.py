#!/usr/bin/env python3
"""Writes system/blockMeshDict of a single conforming mesh of the overset cylinder's domain, for the
overset-against-conforming comparison (issue 8): the same domain [-15, 40] x [-15, 15] (D = 1, one cell deep),
an O-grid from the wall r = 0.5 to the square |x|, |y| <= 1.5 (4 blocks, `n_q` cells per quarter, graded
radially from a wall cell of h / 8), and 8 Cartesian blocks around it, uniform h in [-3, 12] x [-3, 3] and
graded to the far field as the overset background is (makeBlockMeshDict.py). One piece of mesh, no overset
patch; the block behind the cylinder, [1.5, 40] x [-1.5, 1.5], is cellZone `wake` (a symmetric mesh and start
shed late: run.sh pushes the wake sideways there for the first seconds).

    conforming_mesh.py <case dir> [h [n_q [n_r]]]     defaults 0.1, 30, 30
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tutorials", "oversetCylinder"))
sys.dont_write_bytecode = True
import makeBlockMeshDict  # noqa: E402  (the background's sectioning)


def sections(secs):
    """The background's sections, as one grading entry of a block direction."""
    cells, spec = makeBlockMeshDict.sections(secs)
    return cells, "(" + spec + ")"


def main():
    case = sys.argv[1]
    h = float(sys.argv[2]) if len(sys.argv) > 2 else 0.1
    n_q = int(sys.argv[3]) if len(sys.argv) > 3 else 30
    n_r = int(sys.argv[4]) if len(sys.argv) > 4 else 30
    far, s, r0 = 6 * h, 1.5, 0.5
    xs = [-15.0, -s, s, 40.0]
    ys = [-15.0, -s, s, 15.0]
    # Sections of the outer columns and rows; the middle ones are the O-grid's square sides (n_q cells of 3/n_q).
    col = [sections([(12.0, far, h), (3.0 - s, h, h)]), None, sections([(12.0 - s, h, h), (28.0, h, 8 * h)])]
    row = [sections([(12.0, far, h), (3.0 - s, h, h)]), None, sections([(3.0 - s, h, h), (12.0, h, far)])]
    verts = []
    index = {}

    def vert(x, y, z):
        key = (round(x, 9), round(y, 9), z)
        if key not in index:
            index[key] = len(verts)
            verts.append(f"({x:.12g} {y:.12g} {z})")
        return index[key]

    blocks, edges = [], []
    for j in range(3):
        for i in range(3):
            if i == 1 and j == 1:
                continue
            nx, gx = col[i] if col[i] else (n_q, "1")
            ny, gy = row[j] if row[j] else (n_q, "1")
            b = [vert(xs[i], ys[j], 0), vert(xs[i + 1], ys[j], 0), vert(xs[i + 1], ys[j + 1], 0), vert(xs[i], ys[j + 1], 0),
                 vert(xs[i], ys[j], 1), vert(xs[i + 1], ys[j], 1), vert(xs[i + 1], ys[j + 1], 1), vert(xs[i], ys[j + 1], 1)]
            zone = " wake" if (i, j) == (2, 1) else ""  # the block behind the cylinder: a cellZone for a start-up kick
            blocks.append(f"    hex ({' '.join(map(str, b))}){zone} ({nx} {ny} 1) simpleGrading ({gx} {gy} 1)")
    # O-grid: inner arc k from 45 + 90 k degrees, outer the square's side between its corners.
    corner = [(s, s), (-s, s), (-s, -s), (s, -s)]
    q = math.pi / 4
    wall = h / 8
    for k in range(4):
        a0, a1 = q + k * math.pi / 2, q + (k + 1) * math.pi / 2
        inner = [(r0 * math.cos(a0), r0 * math.sin(a0)), (r0 * math.cos(a1), r0 * math.sin(a1))]
        outer = [corner[k], corner[(k + 1) % 4]]
        ratio = (2 * s / n_q) / wall  # radial: the wall cell to about the square's spacing
        b = [vert(*inner[0], 0), vert(*outer[0], 0), vert(*outer[1], 0), vert(*inner[1], 0),
             vert(*inner[0], 1), vert(*outer[0], 1), vert(*outer[1], 1), vert(*inner[1], 1)]
        blocks.append(f"    hex ({' '.join(map(str, b))}) ({n_r} {n_q} 1) simpleGrading ({ratio:.6g} 1 1)")
        mid = 0.5 * (a0 + a1)
        for z in (0, 1):
            edges.append(f"    arc {vert(*inner[0], z)} {vert(*inner[1], z)} ({r0 * math.cos(mid):.12g} {r0 * math.sin(mid):.12g} {z})")
    cyl = []
    for k in range(4):
        a0, a1 = q + k * math.pi / 2, q + (k + 1) * math.pi / 2
        p0, p1 = (r0 * math.cos(a0), r0 * math.sin(a0)), (r0 * math.cos(a1), r0 * math.sin(a1))
        cyl.append(f"({vert(*p0, 0)} {vert(*p0, 1)} {vert(*p1, 1)} {vert(*p1, 0)})")
    inlet = [f"({vert(-15, ys[j], 0)} {vert(-15, ys[j], 1)} {vert(-15, ys[j + 1], 1)} {vert(-15, ys[j + 1], 0)})" for j in range(3)]
    outlet = [f"({vert(40, ys[j], 0)} {vert(40, ys[j + 1], 0)} {vert(40, ys[j + 1], 1)} {vert(40, ys[j], 1)})" for j in range(3)]
    sides = [f"({vert(xs[i], -15, 0)} {vert(xs[i + 1], -15, 0)} {vert(xs[i + 1], -15, 1)} {vert(xs[i], -15, 1)})" for i in range(3)]
    sides += [f"({vert(xs[i], 15, 0)} {vert(xs[i], 15, 1)} {vert(xs[i + 1], 15, 1)} {vert(xs[i + 1], 15, 0)})" for i in range(3)]
    text = """/*--------------------------------*- C++ -*----------------------------------*\\
  Froude: the overset cylinder's domain as one conforming mesh (tests/validation/oversetCylinder/conforming_mesh.py)
\\*---------------------------------------------------------------------------*/
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }

scale 1;

vertices
(
""" + "\n".join("    " + v for v in verts) + "\n);\n\nblocks\n(\n" + "\n".join(blocks) + "\n);\n\nedges\n(\n" + "\n".join(edges) + "\n);\n\n"
    text += "boundary\n(\n"
    text += f"    inlet        {{ type patch; faces ({' '.join(inlet)}); }}\n"
    text += f"    outlet       {{ type patch; faces ({' '.join(outlet)}); }}\n"
    text += f"    topAndBottom {{ type symmetry; faces ({' '.join(sides)}); }}\n"
    text += f"    cylinder     {{ type wall; faces ({' '.join(cyl)}); }}\n"
    text += ");\n\ndefaultPatch { name frontAndBack; type empty; }\n"
    open(os.path.join(case, "system", "blockMeshDict"), "w").write(text)


if __name__ == "__main__":
    main()
