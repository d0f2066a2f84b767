#!/usr/bin/env python3
"""The hydrostatic tank tutorial (a closed 1 m x 1 m 2-D tank, still water to 0.4125 m) made an
overset case: in the middle of the tank a component grid (a block of mx x my cells, 0.5 x 0.4 m,
rotated by `angle` degrees about (0.5, cy)) whose sides are an overset patch, so that the free
surface crosses its fringes and the hole it cuts in the background.

    make_case.py <tutorial dir> <case dir> [nx ny mx my angle cy]
"""
import math
import os
import re
import shutil
import sys


def main():
    src, case = sys.argv[1:3]
    nx, ny, mx, my = (int(v) for v in (sys.argv[3:7] if len(sys.argv) > 6 else (40, 40, 30, 24)))
    angle = math.radians(float(sys.argv[7]) if len(sys.argv) > 7 else 20.0)
    cx, cy = 0.5, float(sys.argv[8]) if len(sys.argv) > 8 else 0.42
    a, b = 0.25, 0.2
    shutil.copytree(src, case)

    def rot(x, y):
        dx, dy = x - cx, y - cy
        return cx + math.cos(angle) * dx - math.sin(angle) * dy, cy + math.sin(angle) * dx + math.cos(angle) * dy

    corners = [rot(cx - a, cy - b), rot(cx + a, cy - b), rot(cx + a, cy + b), rot(cx - a, cy + b)]
    comp = " ".join(f"({x:.12g} {y:.12g} {z})" for z in (0, 0.05) for x, y in corners)
    path = os.path.join(case, "system", "blockMeshDict")
    text = open(path).read()
    text = text.replace("(0 0 0.05) (1 0 0.05) (1 1 0.05) (0 1 0.05)\n", "(0 0 0.05) (1 0 0.05) (1 1 0.05) (0 1 0.05)\n    " + comp + "\n")
    text = re.sub(r"hex \(0 1 2 3 4 5 6 7\) \(\d+ \d+ 1\) simpleGrading \(1 1 1\)",
                  f"hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1)\n    hex (8 9 10 11 12 13 14 15) component ({mx} {my} 1) simpleGrading (1 1 1)", text)
    text = text.replace("    frontAndBack\n    {\n        type empty;\n        faces ((0 3 2 1) (4 5 6 7));",
                        "    overset\n    {\n        type overset;\n        faces ((8 12 15 11) (9 10 14 13) (8 9 13 12) (11 15 14 10));\n    }\n"
                        "    frontAndBack\n    {\n        type empty;\n        faces ((0 3 2 1) (4 5 6 7) (8 11 10 9) (12 13 14 15));")
    assert "component" in text and "type overset" in text, "blockMeshDict of the tutorial changed"
    open(path, "w").write(text)
    for field in ("U", "p_rgh", "alpha.water", "alpha.water.orig"):
        path = os.path.join(case, "0", field)
        text = open(path).read()
        text = text.replace("    frontAndBack\n", "    overset\n    {\n        type overset;\n    }\n    frontAndBack\n", 1)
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
