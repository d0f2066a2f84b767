#!/usr/bin/env python3
"""The hydrostatic tank tutorial (a closed 1 m x 1 m 2-D tank, still water to 0.4125 m) made an
overset case: in the middle of the tank a component grid (a block of mx x my cells, 0.5 x 0.4 m,
rotated by `angle` degrees about (0.5, cy)) whose sides are an overset patch, so that the free
surface crosses its fringes and the hole it cuts in the background. With `box`, the component is
instead a ring of four blocks (n cells along each side, m across) round a fixed 0.2 x 0.2 m box (wall
patch `box`) that pierces the free surface, the outer square 0.5 x 0.5 m: a hull's grid in miniature.

    make_case.py <tutorial dir> <case dir> [nx ny mx my angle cy]
    make_case.py <tutorial dir> <case dir> box [n m]
"""
import math
import os
import re
import shutil
import sys


def rotated_block(argv):
    """The rotated component block: (points, blocks, overset faces, front/back faces, other patches)."""
    nx, ny, mx, my = (int(v) for v in (argv[0:4] if len(argv) > 3 else (40, 40, 30, 24)))
    angle = math.radians(float(argv[4]) if len(argv) > 4 else 20.0)
    cx, cy = 0.5, float(argv[5]) if len(argv) > 5 else 0.42
    a, b = 0.25, 0.2

    def rot(x, y):
        dx, dy = x - cx, y - cy
        return cx + math.cos(angle) * dx - math.sin(angle) * dy, cy + math.sin(angle) * dx + math.cos(angle) * dy

    corners = [rot(cx - a, cy - b), rot(cx + a, cy - b), rot(cx + a, cy + b), rot(cx - a, cy + b)]
    points = [(x, y, z) for z in (0, 0.05) for x, y in corners]
    blocks = [f"hex (8 9 10 11 12 13 14 15) component ({mx} {my} 1) simpleGrading (1 1 1)"]
    return nx, ny, points, blocks, "(8 12 15 11) (9 10 14 13) (8 9 13 12) (11 15 14 10)", "(8 11 10 9) (12 13 14 15)", ""


def box_ring(argv):
    """Four blocks round the box (vertices 8-11 the outer square, 12-15 the box, +8 at z = 0.05)."""
    n, m = (int(v) for v in (argv[0:2] if len(argv) > 1 else (32, 12)))
    outer = [(0.25, 0.17), (0.75, 0.17), (0.75, 0.67), (0.25, 0.67)]
    inner = [(0.4, 0.32), (0.6, 0.32), (0.6, 0.52), (0.4, 0.52)]
    points = [(x, y, z) for z in (0, 0.05) for x, y in outer + inner]
    o = [8 + k for k in range(4)]
    i = [12 + k for k in range(4)]
    blocks, walls, oversets, sides = [], [], [], []
    for k in range(4):
        q = [o[k], o[(k + 1) % 4], i[(k + 1) % 4], i[k]]
        blocks.append("hex (" + " ".join(str(v) for v in q + [v + 8 for v in q]) + f") component ({n} {m} 1) simpleGrading (1 1 1)")
        oversets.append(f"({o[k]} {o[(k + 1) % 4]} {o[(k + 1) % 4] + 8} {o[k] + 8})")
        walls.append(f"({i[k]} {i[k] + 8} {i[(k + 1) % 4] + 8} {i[(k + 1) % 4]})")
        sides.append("(" + " ".join(str(v) for v in reversed(q)) + ") (" + " ".join(str(v + 8) for v in q) + ")")
    box = "    box\n    {\n        type wall;\n        faces (" + " ".join(walls) + ");\n    }\n"
    return 40, 40, points, blocks, " ".join(oversets), " ".join(sides), box


def main():
    src, case = sys.argv[1:3]
    with_box = len(sys.argv) > 3 and sys.argv[3] == "box"
    nx, ny, points, blocks, overset_faces, side_faces, other_patches = box_ring(sys.argv[4:]) if with_box else rotated_block(sys.argv[3:])
    shutil.copytree(src, case)
    comp = " ".join(f"({x:.12g} {y:.12g} {z})" for x, y, z in points)
    path = os.path.join(case, "system", "blockMeshDict")
    text = open(path).read()
    text = text.replace("(0 0 0.05) (1 0 0.05) (1 1 0.05) (0 1 0.05)\n", "(0 0 0.05) (1 0 0.05) (1 1 0.05) (0 1 0.05)\n    " + comp + "\n")
    text = re.sub(r"hex \(0 1 2 3 4 5 6 7\) \(\d+ \d+ 1\) simpleGrading \(1 1 1\)",
                  f"hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1)\n    " + "\n    ".join(blocks), text)
    text = text.replace("    frontAndBack\n    {\n        type empty;\n        faces ((0 3 2 1) (4 5 6 7));",
                        "    overset\n    {\n        type overset;\n        faces (" + overset_faces + ");\n    }\n" + other_patches +
                        "    frontAndBack\n    {\n        type empty;\n        faces ((0 3 2 1) (4 5 6 7) " + side_faces + ");")
    assert "component" in text and "type overset" in text, "blockMeshDict of the tutorial changed"
    open(path, "w").write(text)
    walls = {"U": "noSlip;", "p_rgh": "fixedFluxPressure; value uniform 0;", "alpha.water": "zeroGradient;", "alpha.water.orig": "zeroGradient;"}
    for field in ("U", "p_rgh", "alpha.water", "alpha.water.orig"):
        path = os.path.join(case, "0", field)
        text = open(path).read()
        box = f"    box\n    {{\n        type {walls[field]}\n    }}\n" if with_box else ""
        text = text.replace("    frontAndBack\n", "    overset\n    {\n        type overset;\n    }\n" + box + "    frontAndBack\n", 1)
        open(path, "w").write(text)
    header = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
    open(os.path.join(case, "0", "zoneID"), "w").write(
        header % ("volScalarField", "zoneID") + "dimensions [0 0 0 0 0 0 0];\ninternalField uniform 0;\n"
        "boundaryField\n{\n    overset { type overset; }\n    frontAndBack { type empty; }\n    \".*\" { type zeroGradient; }\n}\n")
    path = os.path.join(case, "system", "setFieldsDict")
    text = open(path).read()
    text = text.replace("defaultFieldValues ( volScalarFieldValue alpha.water 0 );",
                        "defaultFieldValues ( volScalarFieldValue alpha.water 0 volScalarFieldValue zoneID 0 );")
    text = text.replace("regions\n(\n", "regions\n(\n    zoneToCell { zone component; fieldValues ( volScalarFieldValue zoneID 1 ); }\n", 1)
    assert "zoneToCell" in text and "zoneID 0" in text, "setFieldsDict of the tutorial changed"
    open(path, "w").write(text)
    open(os.path.join(case, "constant", "dynamicMeshDict"), "w").write(
        header % ("dictionary", "dynamicMeshDict") + "dynamicFvMesh dynamicOversetFvMesh;\n")
    # p_rgh's reference height at the still-water level (as OpenFOAM's DTCHull): p_rgh is then
    # continuous across the free surface, which the fringes interpolate.
    open(os.path.join(case, "constant", "hRef"), "w").write(
        header % ("uniformDimensionedScalarField", "hRef") + "dimensions [0 1 0 0 0 0 0];\nvalue 0.4125;\n")
    open(os.path.join(case, "system", "fvSchemes"), "a").write("\noversetInterpolation\n{\n    method          inverseDistance;\n}\n")
    # The receptor rows make the pressure matrix non-symmetric: PBiCGStab, as OpenFOAM's overset tutorials.
    path = os.path.join(case, "system", "fvSolution")
    text = open(path).read()
    text = text.replace("    p_rgh\n    {\n        solver          PCG;\n        preconditioner  DIC;",
                        "    p_rgh\n    {\n        solver          PBiCGStab;\n        preconditioner  DILU;", 1)
    text = text.replace("    \"pcorr.*\"\n    {\n        solver          PCG;\n        preconditioner  DIC;",
                        "    \"pcorr.*\"\n    {\n        solver          PBiCGStab;\n        preconditioner  DILU;", 1)
    assert text.count("PBiCGStab") == 2, "fvSolution of the tutorial changed"
    open(path, "w").write(text)


if __name__ == "__main__":
    main()
