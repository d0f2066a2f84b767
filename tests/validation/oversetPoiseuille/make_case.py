#!/usr/bin/env python3
"""The channel tutorial (plane Poiseuille flow, L = 2, H = 1) made an overset case: its background
of nx x ny cells and, in the middle of the channel, a component grid (a block of mx x my cells,
0.8 x 0.5, rotated by `angle` degrees about (1, 0.5)) whose sides are an overset patch. The
component's cells cover part of the background, which the connectivity cuts out (holes) and
couples through two fringe layers each side.

    make_case.py <tutorial dir> <case dir> <method> [nx ny mx my angle]
"""
import math
import os
import re
import shutil
import sys


def main():
    src, case, method = sys.argv[1:4]
    nx, ny, mx, my = (int(v) for v in (sys.argv[4:8] if len(sys.argv) > 7 else (40, 40, 24, 16)))
    angle = math.radians(float(sys.argv[8]) if len(sys.argv) > 8 else 20.0)
    shutil.copytree(src, case)
    cx, cy, a, b = 1.0, 0.5, 0.4, 0.25

    def rot(x, y):
        dx, dy = x - cx, y - cy
        return cx + math.cos(angle) * dx - math.sin(angle) * dy, cy + math.sin(angle) * dx + math.cos(angle) * dy

    corners = [rot(cx - a, cy - b), rot(cx + a, cy - b), rot(cx + a, cy + b), rot(cx - a, cy + b)]
    comp = " ".join(f"({x:.12g} {y:.12g} {z})" for z in (0, 0.1) for x, y in corners)
    path = os.path.join(case, "system", "blockMeshDict")
    text = open(path).read()
    text = text.replace("(0 0 0.1) (2 0 0.1) (2 1 0.1) (0 1 0.1)\n", "(0 0 0.1) (2 0 0.1) (2 1 0.1) (0 1 0.1)\n    " + comp + "\n")
    text = re.sub(r"hex \(0 1 2 3 4 5 6 7\) \(\d+ \d+ 1\)", f"hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1)", text)
    text = text.replace("simpleGrading (1 1 1)\n);", f"simpleGrading (1 1 1)\n    hex (8 9 10 11 12 13 14 15) component ({mx} {my} 1) simpleGrading (1 1 1)\n);", 1)
    text = text.replace("    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }",
                        "    overset { type overset; faces ((8 12 15 11) (9 10 14 13) (8 9 13 12) (11 15 14 10)); }\n"
                        "    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7) (8 11 10 9) (12 13 14 15)); }")
    open(path, "w").write(text)
    for field in ("U", "p"):
        path = os.path.join(case, "0", field)
        text = open(path).read()
        text = text.replace("    frontAndBack {", "    overset     { type overset; }\n    frontAndBack {")
        open(path, "w").write(text)
    header = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
    open(os.path.join(case, "0", "zoneID"), "w").write(
        header % ("volScalarField", "zoneID") + "dimensions [0 0 0 0 0 0 0];\ninternalField uniform 0;\n"
        "boundaryField\n{\n    overset { type overset; }\n    frontAndBack { type empty; }\n    \".*\" { type zeroGradient; }\n}\n")
    open(os.path.join(case, "system", "setFieldsDict"), "w").write(
        header % ("dictionary", "setFieldsDict") + "defaultFieldValues ( volScalarFieldValue zoneID 0 );\n"
        "regions ( zoneToCell { zone component; fieldValues ( volScalarFieldValue zoneID 1 ); } );\n")
    open(os.path.join(case, "constant", "dynamicMeshDict"), "w").write(
        header % ("dictionary", "dynamicMeshDict") + "dynamicFvMesh dynamicOversetFvMesh;\n")
    path = os.path.join(case, "system", "fvSchemes")
    open(path, "a").write(f"\noversetInterpolation\n{{\n    method          {method};\n}}\n")
    # The receptor rows make the pressure matrix non-symmetric: PBiCGStab, as OpenFOAM's overset tutorials.
    path = os.path.join(case, "system", "fvSolution")
    text = open(path).read()
    text = text.replace("solver          PCG;\n        preconditioner  DIC;", "solver          PBiCGStab;\n        preconditioner  DILU;", 1)
    open(path, "w").write(text)


if __name__ == "__main__":
    main()
