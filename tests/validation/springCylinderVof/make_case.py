#!/usr/bin/env python3
"""tutorials/springCylinder (a cylinder on a spring in still fluid, lib6dof moving its overset O-grid) as a
`vof` case: the tank full of water (alpha.water 1), gravity g, the spring anchored at the body's start
(y = 0) instead of 0.05 m below it. The weight less the buoyancy, (m - rho pi a^2) g, is what holds the
equilibrium 0.05 m down now, where the flow tutorial's anchor put it, so the motion is the same; g is
chosen for that: g = 0.05 k / (m - rho pi a^2).

    make_case.py <tutorial dir> <case dir>
"""
import math
import os
import re
import shutil
import sys

RHO, A, MASS, STIFFNESS, Y_EQ = 1000.0, 0.5, 3141.5927, 1550.0, -0.05


def sub(path, old, new):
    text = open(path).read()
    assert old in text, f"{path}: '{old}' not found (the tutorial changed)"
    open(path, "w").write(text.replace(old, new))


def main():
    src, case = sys.argv[1:3]
    shutil.copytree(src, case)
    g = -Y_EQ * STIFFNESS / (MASS - RHO * math.pi * A * A)
    header = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
    open(os.path.join(case, "constant", "g"), "w").write(
        header % ("uniformDimensionedVectorField", "g") + f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 {-g:.15g} 0);\n")
    open(os.path.join(case, "constant", "transportProperties"), "w").write(
        header % ("dictionary", "transportProperties") + "phases (water air);\n"
        "water { transportModel Newtonian; nu 0.001; rho 1000; }\n"
        "air { transportModel Newtonian; nu 1.48e-05; rho 1; }\nsigma 0;\n")
    p = os.path.join(case, "0", "p")
    text = open(p).read().replace("object p;", "object p_rgh;").replace("[0 2 -2 0 0 0 0]", "[1 -1 -2 0 0 0 0]")
    text = re.sub(r"cylinder\s*\{ type zeroGradient; \}", "cylinder        { type fixedFluxPressure; value uniform 0; }", text)
    assert "fixedFluxPressure" in text and "p_rgh" in text, "0/p of the tutorial changed"
    open(os.path.join(case, "0", "p_rgh"), "w").write(text)
    os.remove(p)
    alpha = re.sub(r"internalField.*", "internalField   uniform 1;", text.replace("object p_rgh;", "object alpha.water;"))
    alpha = alpha.replace("[1 -1 -2 0 0 0 0]", "[0 0 0 0 0 0 0]").replace("type fixedFluxPressure; value uniform 0;", "type zeroGradient;")
    open(os.path.join(case, "0", "alpha.water"), "w").write(alpha)
    dm = os.path.join(case, "constant", "dynamicMeshDict")
    sub(dm, "rho             rhoInf;\n    rhoInf          1000;", "rho             rho;")
    sub(dm, "anchor          (0 -0.05 0.5);", "anchor          (0 0 0.5);")
    fs = os.path.join(case, "system", "fvSchemes")
    sub(fs, "ddtSchemes      { default backward; }", "ddtSchemes      { default backward; ddt(alpha) Euler; }")
    sub(fs, "div(phi,U)      Gauss linearUpwind grad(U);\n    div((nuEff*dev2(T(grad(U))))) Gauss linear;",
        "div(rhoPhi,U)   Gauss linearUpwind grad(U);\n    div(phi,alpha)  Gauss vanLeer;\n    div(phirb,alpha) Gauss linear;\n"
        "    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;")
    sub(fs, "fluxRequired    { default no; p; }", "fluxRequired    { default no; p_rgh; }")
    fv = os.path.join(case, "system", "fvSolution")
    sub(fv, "    p\n    {", "    \"alpha.water.*\"\n    {\n        nAlphaCorr 1; nAlphaSubCycles 1; cAlpha 1; MULESCorr no; nLimiterIter 3;\n    }\n    p_rgh\n    {")
    sub(fv, "    pFinal\n    {\n        $p;", "    p_rghFinal\n    {\n        $p_rgh;")
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read()
    text = re.sub(r"application\s+\w+;", "application     interFoam;", text)
    text = text.replace("stopAt          endTime;", "stopAt          endTime;\nadjustTimeStep  no;\nmaxCo           1;\nmaxAlphaCo      1;\nmaxDeltaT       1;")
    text = text.replace("rho             rhoInf;\n        rhoInf          1000;", "rho             rho;")
    assert "maxAlphaCo" in text and "rhoInf" not in text, "controlDict of the tutorial changed"
    open(cd, "w").write(text)


if __name__ == "__main__":
    main()
