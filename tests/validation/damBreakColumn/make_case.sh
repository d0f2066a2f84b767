#!/usr/bin/env bash
# A collapsing water column in a closed 2-D tank (walls all round, so the water volume must stay
# constant), in the classical experiments' non-dimensional set-up:
#   mm2     Martin & Moyce (1952): column a wide and 2a high (n^2 = 2), a = 2.25 in = 0.05715 m,
#           tank 9a long and 2.5a high (the front reaches 7a, the last measured point, at T = 5.1);
#   square  Koshizuka & Oka (1996): square column, a = L = 0.146 m, tank 4.5a long and 1.5a high;
#   box3d   a 3-D case: the square column, half the tank's depth (a) deep, in a tank 3a x 1.5a x a
#           (walls all round): the water spreads in three directions (checked for bounds and volume);
#   obstacle3d  box3d with an obstacle on the floor in the middle of the tank (OpenFOAM's
#           damBreakWithObstacle in spirit): a block 0.25a long, 0.25a high and 0.5a deep at
#           x = 1.5a, the mesh 17 blocks around it, its faces walls (blockMesh's defaultPatch).
# Schemes and solver settings are the damBreak tutorial's, but p_rgh is solved to 1e-9 (not 1e-7):
# the flux's divergence error feeds the phase fraction (an incompressible flux that is not quite
# divergence-free compresses it), and at 1e-7 alpha reaches 1.0003 here (interFoam: 1.00056).
# `cells` is the number of cells per a.
# Probes of alpha.water at the centres of the floor cells, every step, give the surge front.
#   make_case.sh <case dir> <mm2|square> <cells per a>
set -euo pipefail
dir=$1 kind=$2 n=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
case $kind in
    mm2) a=0.05715 height=2 length=9 top=2.5 tend=0.28 depth=0 ;;
    square) a=0.146 height=1 length=4.5 top=1.5 tend=0.28 depth=0 ;;
    box3d) a=0.146 height=1 length=3 top=1.5 tend=0.3 depth=1 ;;
    obstacle3d) a=0.146 height=1 length=3 top=1.5 tend=0.4 depth=1 ;;
    *) echo "make_case.sh: unknown column '$kind' (mm2, square, box3d or obstacle3d)" >&2; exit 1 ;;
esac
rm -rf "$dir"
mkdir -p "$dir/0" "$dir/constant" "$dir/system"
src=$root/tutorials/damBreak
cp "$src/constant/transportProperties" "$src/constant/g" "$src/constant/turbulenceProperties" "$dir/constant/"
cp "$src/system/fvSchemes" "$src/system/fvSolution" "$dir/system/"
python3 - "$dir" "$a" "$height" "$length" "$top" "$n" "$tend" "$depth" "$kind" <<'PY'
import sys
d, a, height, length, top, n, tend = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6]), sys.argv[7]
depth = float(sys.argv[8])  # in a; 0: one cell deep, 2-D
obstacle = sys.argv[9] == "obstacle3d"
header = lambda cls, obj, loc: f"""FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
"""
L, H = length * a, top * a
dz, nz = (depth * a, round(depth * n)) if depth > 0 else (a / n, 1)
nx, ny = round(length * n), round(top * n)
side = "wall" if depth > 0 else "empty"
if obstacle:
    # A grid of blocks with breaks at the obstacle's faces, its own block left out; every boundary
    # face (tank and obstacle) goes to the default patch, here the walls.
    xs, ys, zs = [0, 1.5 * a, 1.75 * a, L], [0, 0.25 * a, H], [0, 0.25 * a, 0.75 * a, dz]
    index = lambda i, j, k: (k * len(ys) + j) * len(xs) + i
    verts = " ".join(f"({x:.10g} {y:.10g} {z:.10g})" for z in zs for y in ys for x in xs)
    cells = lambda lo, hi: round((hi - lo) / a * n)
    blocks = []
    for k in range(len(zs) - 1):
        for j in range(len(ys) - 1):
            for i in range(len(xs) - 1):
                if (i, j, k) == (1, 0, 1):
                    continue
                corners = [index(i, j, k), index(i + 1, j, k), index(i + 1, j + 1, k), index(i, j + 1, k),
                           index(i, j, k + 1), index(i + 1, j, k + 1), index(i + 1, j + 1, k + 1), index(i, j + 1, k + 1)]
                blocks.append(f"    hex ({' '.join(map(str, corners))}) ({cells(xs[i], xs[i + 1])} {cells(ys[j], ys[j + 1])} {cells(zs[k], zs[k + 1])}) simpleGrading (1 1 1)")
    open(f"{d}/system/blockMeshDict", "w").write(header("dictionary", "blockMeshDict", "system") + f"""
vertices ({verts});
blocks
(
{chr(10).join(blocks)}
);
boundary ();
defaultPatch {{ name walls; type wall; }}
""")
else:
    open(f"{d}/system/blockMeshDict", "w").write(header("dictionary", "blockMeshDict", "system") + f"""
vertices ((0 0 0) ({L} 0 0) ({L} {H} 0) (0 {H} 0) (0 0 {dz}) ({L} 0 {dz}) ({L} {H} {dz}) (0 {H} {dz}));
blocks (hex (0 1 2 3 4 5 6 7) ({nx} {ny} {nz}) simpleGrading (1 1 1));
boundary
(
    walls {{ type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }}
    frontAndBack {{ type {side}; faces ((0 3 2 1) (4 5 6 7)); }}
);
""")
dx = a / n
zp = dz / 2 if depth == 0 else dx / 2
probes = "".join(f"            ({(i + 0.5) * dx:.8g} {dx / 2:.8g} {zp:.8g})\n" for i in range(nx))
open(f"{d}/system/controlDict", "w").write(header("dictionary", "controlDict", "system") + f"""
application     interFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {tend};
deltaT          0.0001;
writeControl    adjustable;
writeInterval   {tend};
purgeWrite      0;
writeFormat     ascii;
writePrecision  6;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable yes;
adjustTimeStep  yes;
maxCo           0.5;
maxAlphaCo      0.5;
maxDeltaT       1;

functions
{{
    floor
    {{
        type            probes;
        libs            (sampling);
        writeControl    timeStep;
        writeInterval   1;
        fields          (alpha.water);
        probeLocations
        (
{probes}        );
    }}
}}
""")
open(f"{d}/system/setFieldsDict", "w").write(header("dictionary", "setFieldsDict", "system") + f"""
defaultFieldValues (volScalarFieldValue alpha.water 0);
regions
(
    boxToCell
    {{
        box (-1 -1 -1) ({a * (1 + 1e-9)} {height * a * (1 + 1e-9)} {dz / 2 * (1 + 1e-9) if depth > 0 else 1});
        fieldValues (volScalarFieldValue alpha.water 1);
    }}
);
""")
fields = {
    "U": ("volVectorField", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)", "type noSlip;"),
    "p_rgh": ("volScalarField", "[1 -1 -2 0 0 0 0]", "uniform 0", "type fixedFluxPressure; value uniform 0;"),
    "alpha.water": ("volScalarField", "[0 0 0 0 0 0 0]", "uniform 0", "type zeroGradient;"),
}
for name, (cls, dims, value, bc) in fields.items():
    open(f"{d}/0/{name}", "w").write(header(cls, name, "0") + f"""
dimensions      {dims};
internalField   {value};
boundaryField
{{
    walls {{ {bc} }}
    {"" if obstacle else "frontAndBack { " + (bc if depth > 0 else "type empty;") + " }"}
}}
""")
PY
sed -i 's/tolerance       1e-07;/tolerance       1e-9;/' "$dir/system/fvSolution"
# A closed tank leaves the pressure level free: fix it at the first cell.
sed -i 's/^    nNonOrthogonalCorrectors 0;/    nNonOrthogonalCorrectors 0;\n    pRefCell        0;\n    pRefValue       0;/' "$dir/system/fvSolution"
