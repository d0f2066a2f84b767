#!/usr/bin/env bash
# A wave-tank case from tutorials/waveTank2D (StokesI, lambda = 3.147 m, H/lambda = 0.02, 20 periods):
#   make_case.sh <case dir> <resolution> <outlet> <gauges>
#     resolution  full   (80 cells per wavelength, 16 per height: the tutorial's mesh)
#                 coarse (40 and 8: every block halved in x and z)
#     outlet      sponge (the tutorial: 7 wavelengths, a 1.5-wavelength spongeLayer before the end wall)
#                 relaxation (the same with a relaxationZone towards calm water in place of the sponge)
#                 shallow (6 wavelengths, the waveVelocity/waveAlpha outlet with shallowWaterAbsorption and
#                          no sources: the configuration OpenFOAM v1912's interFoam runs too)
#     gauges      froude   (interfaceHeight, as the tutorial)
#                 openfoam (sets of alpha.water on vertical lines through the same gauges, z in [-0.1, 0.1],
#                          every second step, for interFoam; sets_to_height.py integrates them)
set -euo pipefail
dir=$1 resolution=$2 outlet=$3 gauges=$4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir"
cp -r "$here/../../../tutorials/waveTank2D" "$dir"
rm -f "$dir"/log.* "$dir"/*.png "$dir"/*.xdmf && rm -rf "$dir"/0.[0-9]* "$dir"/[1-9]* "$dir/constant/polyMesh" "$dir/froude" "$dir/postProcessing"
cp "$dir/0/alpha.water.orig" "$dir/0/alpha.water"
python3 - "$dir" "$resolution" "$outlet" "$gauges" <<'PY'
import os, re, sys
d, resolution, outlet, gauges = sys.argv[1:]
def edit(rel, f):
    p = os.path.join(d, rel)
    text = open(p).read()
    new = f(text)
    assert new != text or rel == "system/controlDict", rel
    open(p, "w").write(new)
if outlet == "shallow":
    edit("system/blockMeshDict", lambda t: t.replace("22.029", "18.882").replace("(560 1", "(480 1").replace("7 wavelengths", "6 wavelengths"))
    edit("0/U", lambda t: re.sub(r"outlet\s*\{[^}]*\}", "outlet\n    {\n        type            waveVelocity;\n        value           uniform (0 0 0);\n    }", t))
    edit("constant/waveProperties", lambda t: t.replace("// ****", "outlet\n{\n    alpha           alpha.water;\n    waveModel       shallowWaterAbsorption;\n    nPaddle         1;\n}\n\n// ****", 1))
    os.remove(os.path.join(d, "constant/fvOptions"))
elif outlet == "relaxation":
    def relaxation(t):
        i, j = t.index("spongeOutlet"), t.index("// ****")
        return t[:i] + """outletRelaxation
{
    type            relaxationZone;
    origin          (17.3085 0 0);
    direction       (1 0 0);
    length          4.7205;
    waterDepth      1.6;
    seaLevel        0;
}

""" + t[j:]
    edit("constant/fvOptions", relaxation)
elif outlet != "sponge":
    sys.exit("outlet: sponge, relaxation or shallow")
if resolution == "coarse":
    def halve(t):
        return re.sub(r"\((\d+) 1 (\d+)\) simpleGrading", lambda m: f"({int(m.group(1)) // 2} 1 {int(m.group(2)) // 2}) simpleGrading", t)
    edit("system/blockMeshDict", halve)
elif resolution != "full":
    sys.exit("resolution: full or coarse")
if gauges == "openfoam":
    def sets(t):
        xs = re.search(r"locations\s*\((.*?)\);", t, re.S).group(1)
        pts = [p.split()[0] for p in re.findall(r"\(([^()]*)\)", xs)]
        lines = "".join(f"""            g{i}
            {{
                type    uniform;
                axis    z;
                start   ( {x} 0.05 -0.1 );
                end     ( {x} 0.05 0.1 );
                nPoints 401;
            }}
""" for i, x in enumerate(pts))
        t = re.sub(r"\nfunctions\s*\{.*\}\s*\n", f"""
functions
{{
    gauges
    {{
        type            sets;
        libs            (sampling);
        writeControl    timeStep;
        writeInterval   2;
        interpolationScheme cellPoint;
        setFormat       raw;
        fields          (alpha.water);
        sets
        (
{lines}        );
    }}
}}
""", t, flags=re.S)
        return t.replace("application     vof;", "application     interFoam;")
    edit("system/controlDict", sets)
elif gauges != "froude":
    sys.exit("gauges: froude or openfoam")
PY
